#!/usr/bin/env bash
# After training the walking study: copy each run's small files into results/walking/ and evaluate its
# final policy on held-out goals (gaitforge eval: 30 deterministic episodes near, 30 far).
# The --best run's policy files are kept too (the page's video and the exploit tests use them).
# Usage: bash scripts/collect_walking.sh [--dest DIR] [--best NAME] RUN_DIR [RUN_DIR ...]
set -euo pipefail
cd "$(dirname "$0")/.."
dest=results/walking
best=
while [ $# -gt 0 ]; do
  case "$1" in
    --dest) dest=$2; shift 2 ;;
    --best) best=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "usage: $0 [--dest DIR] [--best NAME] RUN_DIR [RUN_DIR ...]" >&2; exit 2; }
gf=${GAITFORGE:-.venv/bin/gaitforge}
for run in "$@"; do
  run=${run%/}
  [ -f "$run/run.json" ] || { echo "$run is not a run directory" >&2; exit 2; }
  name=$(basename "$run")
  out="$dest/$name"
  mkdir -p "$out/best"
  cp "$run"/run.json "$run"/config.yaml "$run"/metrics.csv "$run"/lessons.json "$out/"
  cp "$run"/best/genome.json "$run"/best/history.jsonl "$out/best/"
  far=$(.venv/bin/python -c "import yaml,sys; c=yaml.safe_load(open(sys.argv[1])); print(c['curriculum']['lessons'][-1]['distance'])" "$run/config.yaml")
  "$gf" eval "$run" --goal-distance 15 --goal-angle 30 --episodes 30 --json "$out/eval-near.json" >/dev/null
  "$gf" eval "$run" --goal-distance "$far" --goal-angle 180 --episodes 30 --json "$out/eval-far.json" >/dev/null
  if [ "$name" = "$best" ]; then
    cp "$run"/best/policy.zip "$run"/best/vecnormalize.pkl "$out/best/"
  fi
  echo "collected $name"
done
