#!/usr/bin/env bash
# Run (or resume) the seed's four experiments, both actuation modes, N seeds, one after another
# (two at once only fight over the 2 cores).  Safe to re-run after a kill or a new session:
# finished runs are skipped, unfinished ones resume from their last checkpoint.
#   usage: bash scripts/reproduce_seed.sh [SEEDS (default "0 1")] [OUT (default runs/seed-reproduction)]
set -uo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-"0 1"}
out=${2:-runs/seed-reproduction}
mkdir -p "$out"
for seed in $seeds; do
  for mode in joint_motor limb_torque; do
    for m in 3 4 2 1; do
      dir="$out/seed-model$m-$mode-s$seed"
      if [ -f "$dir/run.json" ]; then
        .venv/bin/gaitforge train --resume "$dir" --no-progress || echo "run $dir failed ($?)" >&2
      else
        .venv/bin/gaitforge train --preset "seed-model$m" --set "body.actuation=$mode" --seed "$seed" \
          --out "$dir" --no-progress || echo "run $dir failed ($?)" >&2
      fi
    done
  done
done
