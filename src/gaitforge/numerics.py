"""Which floating-point kernels the numerical libraries use, and so which machines give the same run.

A run repeats bit for bit on one machine.  Across machines it need not: numpy's OpenBLAS picks its
kernels by CPU model (``OPENBLAS_CORETYPE``), and torch's MKL takes other code paths on Intel and on
other CPUs (its ``MKL_CBWR`` branch).  Either changes the last bits of a matrix product, and the
physics turns that into another run from the first generation (docs/DECISIONS.md, "Same seed, other
machine").

``GAITFORGE_NUMERICS`` chooses, before numpy and torch load (so set it in the environment):

- ``native`` (default): each library's fastest kernels for this CPU; the committed results are of this.
- ``portable``: kernels that do not depend on the CPU model or vendor: OpenBLAS's Haswell kernels, MKL's
  COMPATIBLE branch, torch's AVX2 kernels and numpy's dispatch without AVX-512, for any x86-64 CPU with AVX2.  Other numbers than
  ``native``, the same on such machines (checked with MKL made to take its Intel paths on an AMD CPU).

Each run records its mode and CPU in run.json (``numerics``); a resume on another warns.
"""

from __future__ import annotations

import os
import platform
import sys

MODES = ("native", "portable")
#: Environment of the portable mode; each library reads its variable when it loads (numpy, torch) or first
#: computes (MKL).
PORTABLE_ENV = {"OPENBLAS_CORETYPE": "Haswell", "MKL_CBWR": "COMPATIBLE,STRICT", "ATEN_CPU_CAPABILITY": "avx2",
                # numpy's own dispatch (exp, log, ...) takes no AVX-512 path where the CPU has one
                "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR"}
#: Native mode's MKL setting: its strict mode fixes how a product's sum is split across threads, so a thread
#: count never changes a result (docs/DECISIONS.md).
NATIVE_ENV = {"MKL_CBWR": "AUTO,STRICT"}
_LIBRARIES = ("numpy", "torch")


def requested() -> str:
    """The mode ``GAITFORGE_NUMERICS`` asks for ('native' when unset); a value outside MODES is returned as is."""
    return os.environ.get("GAITFORGE_NUMERICS", "native").strip().lower() or "native"


_late: list[str] = []  #: the libraries that had loaded when ``apply`` ran


def apply() -> None:
    """Set the chosen mode's environment (a variable the user set stays); note which libraries loaded first."""
    mode = requested()
    if mode not in MODES:
        return  # refused by ``check`` with a one-line error
    _late[:] = loaded_too_early() if mode == "portable" else []
    for key, value in (PORTABLE_ENV if mode == "portable" else NATIVE_ENV).items():
        os.environ.setdefault(key, value)


def check() -> None:
    """Raise ValueError if the requested mode is unknown, or portable but not in effect: a library loaded before
    ``apply``, or a variable of the mode set otherwise by the user."""
    mode = requested()
    if mode not in MODES:
        raise ValueError(f"GAITFORGE_NUMERICS={os.environ.get('GAITFORGE_NUMERICS')!r}: must be one of {list(MODES)}")
    if mode != "portable":
        return
    if _late:
        raise ValueError(f"GAITFORGE_NUMERICS=portable: {' and '.join(_late)} loaded before gaitforge could set "
                         "its kernels; import gaitforge first")
    other = {k: os.environ.get(k) for k, v in PORTABLE_ENV.items() if os.environ.get(k) != v}
    if other:
        raise ValueError(f"GAITFORGE_NUMERICS=portable needs {PORTABLE_ENV}, but the environment sets {other}")


def cpu_name() -> str:
    """This machine's CPU model ('AMD EPYC', 'Intel(R) Xeon(R) ...'), or the platform's processor string."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def describe() -> dict[str, str]:
    """What run.json records: the mode, the CPU and the variables that choose the kernels."""
    keys = sorted(set(PORTABLE_ENV) | set(NATIVE_ENV))
    return {"mode": requested(), "cpu": cpu_name(), "machine": platform.machine(),
            **{k: os.environ.get(k, "") for k in keys}}


def loaded_too_early() -> list[str]:
    """The libraries (numpy, torch) already imported: the environment set now comes too late for them."""
    return [name for name in _LIBRARIES if name in sys.modules]


def resume_warning(saved: dict | None) -> str | None:
    """Why resuming a run whose run.json recorded ``saved`` (``describe()``) here breaks its bit-for-bit
    history (another mode or CPU), or None (the same, or a run from before the record)."""
    if not isinstance(saved, dict):
        return None
    now = describe()
    changed = [k for k in ("mode", "cpu", *PORTABLE_ENV) if k in saved and saved[k] != now[k]]
    if not changed or (changed == ["cpu"] and now["mode"] == saved.get("mode") == "portable"):
        return None  # portable: the CPU model does not matter
    was = ", ".join(f"{k} {saved[k]!r}" for k in changed)
    return (f"the run was trained with {was}, this process has "
            f"{', '.join(f'{k} {now[k]!r}' for k in changed)}: what it trains from here will not equal an "
            "uninterrupted run (GAITFORGE_NUMERICS, docs/DECISIONS.md)")
