#!/usr/bin/env bash
# Run (or resume) the seed's four experiments, both actuation modes, N seeds, JOBS at a time.
# Safe to re-run after a kill or a new session: finished runs are skipped, unfinished ones resume
# from their last checkpoint.  Results do not depend on JOBS (each run gets --threads cores/JOBS,
# and thread counts do not change results): on 2 cores, 2 jobs of 1 thread each train ~25 % more
# steps per second in all than 1 job of 2 threads.  Do not start two copies on one OUT.
#   usage: bash scripts/reproduce_seed.sh [SEEDS (default "0 1")] [OUT (default runs/seed-reproduction)] [JOBS (default 2)]
set -uo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-"0 1"}
out=${2:-runs/seed-reproduction}
jobs=${3:-2}
case $jobs in ''|*[!0-9]*|0) echo "reproduce_seed: JOBS must be a whole number >= 1, got '$jobs'" >&2; exit 2 ;; esac
threads=$(( $(nproc) / jobs ))
[ "$threads" -lt 1 ] && threads=1
mkdir -p "$out"
claims="$out/.claims"
rm -rf "$claims" && mkdir -p "$claims"  # stale claims of a killed earlier invocation

runs=()  # "model mode seed", in the order they should start
for seed in $seeds; do
  for mode in joint_motor limb_torque; do
    for m in 3 4 2 1; do
      runs+=("$m $mode $seed")
    done
  done
done

worker() {
  local spec m mode seed dir
  for spec in "${runs[@]}"; do
    read -r m mode seed <<< "$spec"
    dir="$out/seed-model$m-$mode-s$seed"
    mkdir "$claims/$(basename "$dir")" 2>/dev/null || continue  # atomic: another job took it
    if [ -f "$dir/run.json" ]; then
      .venv/bin/gaitforge train --resume "$dir" --threads "$threads" --no-progress || echo "run $dir failed ($?)" >&2
    else
      .venv/bin/gaitforge train --preset "seed-model$m" --set "body.actuation=$mode" --seed "$seed" \
        --out "$dir" --threads "$threads" --no-progress || echo "run $dir failed ($?)" >&2
    fi
  done
}

for _ in $(seq "$jobs"); do
  worker &
done
wait
rm -rf "$claims"
