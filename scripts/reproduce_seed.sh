#!/usr/bin/env bash
# Run (or resume) the seed's four experiments, both actuation modes, N seeds, JOBS at a time: the sweep
# sweeps/seed-reproduction.yaml (gaitforge sweep, on a local Ray).  Safe to re-run after a kill or a new
# session: finished runs are skipped, unfinished ones resume from their last checkpoint.  Results do not
# depend on JOBS (each run gets cores/JOBS threads, and thread counts do not change results; how many jobs
# train fastest: docs/PERFORMANCE.md).  A second copy on the same OUT is refused.  On a Ray cluster: gaitforge sweep sweeps/seed-reproduction.yaml --address HOST:PORT.
#   usage: bash scripts/reproduce_seed.sh [SEEDS (default "0 1")] [OUT (default runs/seed-reproduction)] [JOBS (default 2)]
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=${1:-"0 1"}
out=${2:-runs/seed-reproduction}
jobs=${3:-2}
case $jobs in ''|*[!0-9]*|0) echo "reproduce_seed: JOBS must be a whole number >= 1, got '$jobs'" >&2; exit 2 ;; esac
# shellcheck disable=SC2086  # SEEDS is a list
exec .venv/bin/gaitforge sweep sweeps/seed-reproduction.yaml --seeds $seeds --out "$out" --jobs "$jobs"
