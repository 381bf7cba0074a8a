#!/usr/bin/env bash
# After training in a world: copy each run's small files into results/worlds/ and evaluate its final policy
# (gaitforge eval: 30 deterministic goals 15 m away within +-30 deg, in the run's world).
# The --best run's policy files are kept too (the page's video uses them).
# Usage: bash scripts/collect_worlds.sh [--dest DIR] [--best NAME] RUN_DIR [RUN_DIR ...]
set -euo pipefail
cd "$(dirname "$0")/.."
dest=results/worlds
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
  cp "$run"/run.json "$run"/config.yaml "$run"/metrics.csv "$run"/lessons.json "$run"/population.jsonl "$out/"
  cp "$run"/best/genome.json "$run"/best/history.jsonl "$out/best/"
  "$gf" eval "$run" --episodes 30 --json "$out/eval-near.json" >/dev/null
  if [ "$name" = "$best" ]; then
    cp "$run"/best/policy.zip "$run"/best/vecnormalize.pkl "$out/best/"
  fi
  echo "collected $name"
done
