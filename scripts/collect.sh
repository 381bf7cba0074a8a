#!/usr/bin/env bash
# After training: copy each run's small files and final policy into a study folder (`gaitforge collect`,
# src/gaitforge/run/collect.py: one list of a run's files) and evaluate the copy's final policy (gaitforge eval,
# 30 deterministic episodes on goals 15 m away within +-30 deg, in the run's world and plan; with --far also 30 at
# the last lesson's distance at any bearing).  Every copy keeps its policy (best/policy.zip without the
# optimiser's state, best/vecnormalize.pkl), so eval, gait and play work on it; --best is accepted and changes
# nothing (it once named the one run whose policy was kept).
# Usage: bash scripts/collect.sh --dest results/walking|results/worlds [--far] [--best NAME] RUN_DIR [RUN_DIR ...]
#   the walking study: --dest results/walking --far, then gaitforge walking-results
#   the worlds page:   --dest results/worlds, then gaitforge worlds-results
set -euo pipefail
cd "$(dirname "$0")/.."
dest=
far=0
while [ $# -gt 0 ]; do
  case "$1" in
    --dest) dest=$2; shift 2 ;;
    --best) shift 2 ;;
    --far) far=1; shift ;;
    *) break ;;
  esac
done
[ -n "$dest" ] && [ $# -gt 0 ] || { echo "usage: $0 --dest DIR [--far] [--best NAME] RUN_DIR [RUN_DIR ...]" >&2; exit 2; }
gf=${GAITFORGE:-.venv/bin/gaitforge}
"$gf" collect "$@" --out "$dest" >/dev/null  # checks every RUN_DIR before it writes anything (one line, exit 2)
for run in "$@"; do
  name=$(basename "$(cd "$run" && pwd -P)")
  out="$dest/$name"
  "$gf" eval "$out" --goal-distance 15 --goal-angle 30 --episodes 30 --json "$out/eval-near.json" >/dev/null
  if [ "$far" = 1 ]; then
    dist=$(.venv/bin/python -c "import yaml,sys; c=yaml.safe_load(open(sys.argv[1])); print(c['curriculum']['lessons'][-1]['distance'])" "$out/config.yaml")
    "$gf" eval "$out" --goal-distance "$dist" --goal-angle 180 --episodes 30 --json "$out/eval-far.json" >/dev/null
  fi
  echo "collected $name"
done
