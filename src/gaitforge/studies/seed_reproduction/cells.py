"""Table cells: numbers formatted for the page, a cell's mean and spread over its runs."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from .runs import Run


DASH = "–"


def fmt_int(x: float) -> str:
    return f"{round(x):,}"


def fmt_float(x: float | None, nd: int = 2) -> str:
    if x is None or not math.isfinite(x):
        return DASH
    return f"{x:,.{nd}f}"


def spread(values: list[float], fmt: Callable[[float], str] = fmt_int) -> str:
    """'mean (min–max)' of the values, or the value alone for one; '–' for none."""
    if not values:
        return DASH
    if len(values) == 1:
        return fmt(values[0])
    lo, hi = min(values), max(values)
    if fmt(lo) == fmt(hi):
        return f"{fmt(float(np.mean(values)))} (all {len(values)} equal)"
    return f"{fmt(float(np.mean(values)))} ({fmt(lo)}–{fmt(hi)})"


def stat_cell(runs: list[Run], value: Callable[[Run], float | None], fmt: Callable[[float], str] = fmt_int,
              what: str = "reached") -> str:
    """A table cell over a cell's runs: mean (min–max) of the runs with a value, 'n/N reached' if not all.

    '*' marks a count that an unfinished run may still change (it has no value yet).
    """
    if not runs:
        return DASH
    vals = [(r, value(r)) for r in runs]
    have = [v for _, v in vals if v is not None]
    pending = any(v is None and not r.finished for r, v in vals)
    star = "*" if pending else ""
    n, N = len(have), len(runs)
    if n == 0:
        return f"not {what} (0/{N}){star}"
    s = spread(have, fmt)
    return s + (f", {n}/{N} {what}{star}" if n < N else "")
