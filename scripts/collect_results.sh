#!/usr/bin/env bash
# Copy the small files of every run directory under SRC into DEST/<run name>/, for committing:
#   run.json config.yaml metrics.csv lessons.json population.jsonl best/genome.json best/body.xml
#   best/history.jsonl, and for a finished run gait.json (`gaitforge gait`: its final policy replayed)
# Never the checkpoints, policies or TensorBoard logs.  Idempotent: run it again at any time (also
# while runs are still training) and DEST holds the newest copy; a file that vanished from a run
# is removed from its copy.  `gaitforge results DEST` then rebuilds docs/RESULTS.md from DEST alone.
#   usage: bash scripts/collect_results.sh [SRC (default runs/seed-reproduction)] [DEST (default results/seed-reproduction)]
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-runs/seed-reproduction}
dest=${2:-results/seed-reproduction}
files=(run.json config.yaml metrics.csv lessons.json population.jsonl best/genome.json best/body.xml best/history.jsonl)

if [ ! -d "$src" ]; then
  echo "collect_results: $src is not a directory" >&2
  exit 2
fi
mkdir -p "$dest"
n=0
for run in "$src"/*/; do
  run=${run%/}
  [ -f "$run/run.json" ] || continue  # not a run directory
  name=$(basename "$run")
  out="$dest/$name"
  mkdir -p "$out/best"
  for f in "${files[@]}"; do
    if [ -f "$run/$f" ]; then
      # Copy to a temporary name, then rename: a reader never sees half a file, and a run that is
      # appending right now gives a consistent prefix (at worst missing its newest generation).
      tmp="$out/$f.tmp.$$"
      cp -p "$run/$f" "$tmp"
      case $f in  # a table being appended to right now: drop a half-written last line
        *.csv|*.jsonl) if [ -n "$(tail -c1 "$tmp")" ]; then sed -i '$d' "$tmp"; fi ;;
      esac
      mv -f "$tmp" "$out/$f"
    else
      rm -f "$out/$f"
    fi
  done
  rmdir "$out/best" 2>/dev/null || true  # only if empty (no generation finished yet)
  # A finished run's gait (its final policy replayed on its best body): computed once, again only if
  # the policy is newer than the gait file.  The policy itself (2.3 MB) is not copied.
  if grep -q '"status": *"finished"' "$run/run.json" && [ -f "$run/best/policy.zip" ]; then
    if [ ! -f "$out/gait.json" ] || [ "$run/best/policy.zip" -nt "$out/gait.json" ]; then
      .venv/bin/gaitforge gait "$run" --out "$out/gait.json" > /dev/null || echo "collect_results: gait of $run failed" >&2
    fi
  fi
  n=$((n + 1))
done
echo "collected the small files of $n run(s) from $src into $dest ($(du -sh "$dest" | cut -f1))"
