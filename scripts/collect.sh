#!/usr/bin/env bash
# After training: copy each run's small files into a study folder and evaluate its final policy
# (gaitforge eval, 30 deterministic episodes on goals 15 m away within +-30 deg, in the run's world and plan;
# with --far also 30 at the last lesson's distance at any bearing).  The --best run's policy files are kept too
# (the page's video, and for results/walking the exploit tests, use them).
# Usage: bash scripts/collect.sh --dest results/walking|results/worlds [--far] [--best NAME] RUN_DIR [RUN_DIR ...]
#   the walking study: --dest results/walking --far, then gaitforge walking-results
#   the worlds page:   --dest results/worlds, then gaitforge worlds-results
set -euo pipefail
cd "$(dirname "$0")/.."
dest=
best=
far=0
while [ $# -gt 0 ]; do
  case "$1" in
    --dest) dest=$2; shift 2 ;;
    --best) best=$2; shift 2 ;;
    --far) far=1; shift ;;
    *) break ;;
  esac
done
[ -n "$dest" ] && [ $# -gt 0 ] || { echo "usage: $0 --dest DIR [--far] [--best NAME] RUN_DIR [RUN_DIR ...]" >&2; exit 2; }
gf=${GAITFORGE:-.venv/bin/gaitforge}
for run in "$@"; do
  run=${run%/}
  [ -f "$run/run.json" ] || { echo "$run is not a run directory" >&2; exit 2; }
  name=$(basename "$run")
  out="$dest/$name"
  mkdir -p "$out/best"
  cp "$run"/run.json "$run"/config.yaml "$run"/metrics.csv "$run"/lessons.json "$out/"  # population.jsonl: MBs, no page reads it
  cp "$run"/best/genome.json "$run"/best/history.jsonl "$out/best/"
  rm -f "$out/best/champion.json"
  [ -f "$run/best/champion.json" ] && cp "$run/best/champion.json" "$out/best/"  # best/ is the champion (run/trainer.py)
  "$gf" eval "$run" --goal-distance 15 --goal-angle 30 --episodes 30 --json "$out/eval-near.json" >/dev/null
  if [ "$far" = 1 ]; then
    dist=$(.venv/bin/python -c "import yaml,sys; c=yaml.safe_load(open(sys.argv[1])); print(c['curriculum']['lessons'][-1]['distance'])" "$run/config.yaml")
    "$gf" eval "$run" --goal-distance "$dist" --goal-angle 180 --episodes 30 --json "$out/eval-far.json" >/dev/null
  fi
  if [ "$name" = "$best" ]; then
    cp "$run"/best/policy.zip "$run"/best/vecnormalize.pkl "$out/best/"
  fi
  echo "collected $name"
done
