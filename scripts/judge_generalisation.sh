#!/usr/bin/env bash
# Judge runs on goals and bodies they never trained on, deterministically, into RUN/eval/ (the figures of
# docs/GENERALISATION.md): the best body near and 100 m away, 10-goal courses, the default body, the default body
# changing into the best over 10 s, 100 random valid
# bodies (drawn with seed 1000) and the same with the genome columns held at the trained mean (the ablation).
# Usage: [JOBS=N] bash scripts/judge_generalisation.sh RUN [RUN ...]   (N worker processes for the body sets)
set -euo pipefail
gf=${GAITFORGE:-$(dirname "$0")/../.venv/bin/gaitforge}
for run in "$@"; do
  e="$run/eval"
  mkdir -p "$e"
  "$gf" eval "$run" --episodes 30 --seed 101 --json "$e/best.json"
  "$gf" eval "$run" --body default --episodes 20 --seed 102 --json "$e/default.json"
  "$gf" eval "$run" --goal-distance 100 --goal-angle 180 --episodes 10 --seed 103 --json "$e/far100.json"
  "$gf" eval "$run" --course 10 --episodes 10 --seed 104 --json "$e/course10.json"
  "$gf" eval "$run" --morph default:best --episodes 20 --seed 105 --json "$e/morph.json"
  "$gf" eval "$run" --bodies random:100 --seed 1000 --episodes 10 --jobs "${JOBS:-1}" --no-progress --json "$e/bodies.json" | tail -1
  "$gf" eval "$run" --bodies random:100 --seed 1000 --episodes 10 --jobs "${JOBS:-1}" --no-progress --genome-obs mean \
    --json "$e/bodies-blind.json" | tail -1
done
