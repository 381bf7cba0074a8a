#!/usr/bin/env bash
# Copy every run directory under SRC into DEST/<run name>/, for committing (`gaitforge collect --population`,
# src/gaitforge/run/collect.py: one list of a run's small files, with population.jsonl and the final policy without
# the optimiser's state; never the checkpoints or TensorBoard logs), and for a finished run write gait.json
# (`gaitforge gait` on the copy: its final policy replayed).  Idempotent: run it again at any time (also while runs
# are still training) and DEST holds the newest copy; a file that vanished from a run is removed from its copy.
# `gaitforge results DEST` then rebuilds docs/RESULTS.md from DEST alone.
#   usage: bash scripts/collect_results.sh [SRC (default runs/seed-reproduction)] [DEST (default results/seed-reproduction)]
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-runs/seed-reproduction}
dest=${2:-results/seed-reproduction}
gf=${GAITFORGE:-.venv/bin/gaitforge}

if [ ! -d "$src" ]; then
  echo "collect_results: $src is not a directory" >&2
  exit 2
fi
mkdir -p "$dest"
runs=()
for run in "$src"/*/; do
  [ -f "$run/run.json" ] && runs+=("${run%/}")  # else not a run directory
done
[ ${#runs[@]} -eq 0 ] || "$gf" collect --population "${runs[@]}" --out "$dest" >/dev/null
for run in "${runs[@]}"; do
  out="$dest/$(basename "$run")"
  # A finished run's gait: computed once, again only if the policy is newer than the gait file (a copy keeps
  # its source's modification time).
  if grep -q '"status": *"finished"' "$out/run.json" && [ -f "$out/best/policy.zip" ]; then
    if [ ! -f "$out/gait.json" ] || [ "$out/best/policy.zip" -nt "$out/gait.json" ]; then
      "$gf" gait "$out" --out "$out/gait.json" > /dev/null || echo "collect_results: gait of $run failed" >&2
    fi
  fi
done
echo "collected the small files of ${#runs[@]} run(s) from $src into $dest ($(du -sh "$dest" | cut -f1))"
