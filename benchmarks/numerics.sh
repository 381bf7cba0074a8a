#!/bin/bash
# Which library's kernels change a run on this CPU (docs/DECISIONS.md, "Same seed, other machine").
# Trains one 2-generation default run per setting and prints the hash of its metrics (timing aside) and
# population, and generation 0's fitness_mean.  Equal hashes: the setting does not change this machine's run.
# Usage: bash benchmarks/numerics.sh [OUT_DIR]   (about a minute per setting; needs gcc for the MKL shim)
set -euo pipefail
out=${1:-$(mktemp -d)}
gf=${GAITFORGE:-.venv/bin/gaitforge}
py=${PYTHON:-.venv/bin/python}
mkdir -p "$out"
# MKL takes its Intel-only paths when it believes the CPU is Intel: a shim answering its vendor check.
printf 'int mkl_serv_intel_cpu_true(void) { return 1; }\nint mkl_serv_intel_cpu(void) { return 1; }\n' > "$out/shim.c"
gcc -shared -fPIC -o "$out/libmklintel.so" "$out/shim.c"
one() {  # one NAME VAR=VALUE...
  local name=$1; shift
  rm -rf "${out:?}/$name"
  env -u OPENBLAS_CORETYPE "$@" "$gf" train --steps 20000 --seed 0 --threads 1 --no-progress --out "$out/$name" \
    > "$out/$name.log" 2>&1
  "$py" - "$out/$name" "$name" <<'PY'
import csv, hashlib, sys
run, name = sys.argv[1:]
rows = list(csv.DictReader(open(f"{run}/metrics.csv")))
keep = [k for k in rows[0] if k not in ("steps_per_s", "wall_time")]
metrics = hashlib.sha256("\n".join(",".join(r[k] for k in keep) for r in rows).encode()).hexdigest()[:12]
population = hashlib.sha256(open(f"{run}/population.jsonl", "rb").read()).hexdigest()[:12]
print(f"{name:34s} metrics {metrics}  population {population}  gen-0 fitness_mean {float(rows[0]['fitness_mean']):.4f}")
PY
}
one native-openblas-auto
one native-openblas-haswell OPENBLAS_CORETYPE=Haswell
one native-openblas-skylakex OPENBLAS_CORETYPE=SkylakeX
one native-mkl-intel-paths LD_PRELOAD="$out/libmklintel.so"
one native-skylakex-mkl-intel OPENBLAS_CORETYPE=SkylakeX LD_PRELOAD="$out/libmklintel.so"
one native-aten-avx2 ATEN_CPU_CAPABILITY=avx2
one portable GAITFORGE_NUMERICS=portable
one portable-mkl-intel-paths GAITFORGE_NUMERICS=portable LD_PRELOAD="$out/libmklintel.so"
# the portable mode's variables by hand, with torch's AVX-512 kernels instead (the mode itself refuses a change)
one portable-kernels-aten-avx512 OPENBLAS_CORETYPE=Haswell MKL_CBWR=COMPATIBLE,STRICT ATEN_CPU_CAPABILITY=avx512 \
  LD_PRELOAD="$out/libmklintel.so"
