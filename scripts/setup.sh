#!/usr/bin/env bash
# Set up gaitforge on a fresh Debian machine: system GL libraries for headless
# rendering (and Chromium for the report tests with --test), then .venv with the
# pinned CPU build of torch and the package, then web/'s node packages (three.js,
# bundled into the report's 3-D replay; the Khronos glTF validator).  Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

want_test=0
[ "${1:-}" = "--test" ] && want_test=1

pkgs="libegl1 libgl1-mesa-dri libosmesa6"
[ "$want_test" = 1 ] && pkgs="$pkgs chromium"
command -v npm >/dev/null || pkgs="$pkgs nodejs npm"  # web/: the replay's bundle, the glTF validator
missing=""
for p in $pkgs; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "setup: installing$missing" >&2
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing >/dev/null
  else
    echo "setup: please install$missing (Debian packages) for headless rendering" >&2
  fi
fi

PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null || PY=python3
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# torch first and pinned: this picks the CPU build kept on disk, not a multi-GB CUDA one.
# pip compiles the installed modules one at a time; compileall does the same on every core.  They must be
# compiled here: where PYTHONDONTWRITEBYTECODE is set, no process would cache what it compiles on import.
pip_install=(.venv/bin/python -m pip install -q --no-compile)
"${pip_install[@]}" torch==2.13.0
if [ "$want_test" = 1 ]; then
  "${pip_install[@]}" -e '.[test,sweep]'
else
  "${pip_install[@]}" -e '.[sweep]'  # [sweep]: ray, for gaitforge sweep
fi
.venv/bin/python -m compileall -q -j 0 .venv/lib/python3.11/site-packages src >/dev/null \
  || true  # as pip does, a file that does not compile (torch ships one for Python 3.12) is left for its importer
# numba compiles the physics and task kernels on first use (seconds of CPU) and caches them beside their
# sources: a one-generation training does it once here (beside npm's work), rather than the first run or every
# test process that starts before the cache.
warm=$(mktemp -d)
GAITFORGE_THREADS=1 .venv/bin/gaitforge train --preset tiny --steps 400 --out "$warm/run" --no-progress \
  >"$warm/log" 2>&1 &
warm_pid=$!
# web/package-lock.json pins three, esbuild and gltf-validator; the build bundles web/replay.js and three.js into
# the report's one offline player script, src/gaitforge/media/assets/replay.bundle.js (git-ignored).
if command -v npm >/dev/null; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error && npm run --silent build)
else
  echo "setup: npm is missing: the report will have no 3-D replay and the glTF validator tests fail" >&2
fi
wait "$warm_pid" || { cat "$warm/log" >&2; echo "setup: the package does not train (above)" >&2; exit 1; }
rm -rf "$warm"
echo "setup: ready (.venv, web/node_modules, compiled kernels)" >&2
