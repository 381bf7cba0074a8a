#!/usr/bin/env bash
# After training the walking study: copy each run's small files from runs/walking/ into results/walking/
# and evaluate its final policy on held-out goals (gaitforge eval, deterministic, 30 episodes each).
# The best run's policy files are kept too (its video and the exploit tests use them).
# Usage: bash scripts/collect_walking.sh [SRC] [DEST] [BEST_RUN]
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-runs/walking}
dest=${2:-results/walking}
best=${3:-}
gf=${GAITFORGE:-.venv/bin/gaitforge}
mkdir -p "$dest"
for run in "$src"/*/; do
  [ -f "$run/run.json" ] || continue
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
