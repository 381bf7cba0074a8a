"""The page's learning-curve figures: each run's curve smoothed, seeds averaged with their spread."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from .runs import Run, model_title, seed_entered


#: Generations in the trailing mean that smooths each run's learning curve before seeds are averaged.
SMOOTH = 10
MODEL_COLORS = {"seed-model1": "#1f77b4", "seed-model2": "#ff7f0e", "seed-model3": "#2ca02c",
                "seed-model4": "#d62728"}
OTHER_COLORS = ("#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")


def _curve_grid(runs: list[Run], column: str) -> tuple[np.ndarray, np.ndarray]:
    """(steps grid, values (runs x grid)): each run's column smoothed (trailing SMOOTH generations),
    interpolated onto the union of the runs' steps, NaN outside a run's range."""
    xs = [np.array([r2["steps"] for r2 in r.data.metrics], float) for r in runs]
    grid = np.unique(np.concatenate(xs)) if xs else np.zeros(0)
    out = np.full((len(runs), len(grid)), np.nan)
    for k, (r, x) in enumerate(zip(runs, xs)):
        if len(x) == 0:
            continue
        y = np.array([r2[column] for r2 in r.data.metrics], float)
        c = np.cumsum(np.insert(y, 0, 0.0))
        idx = np.arange(1, len(y) + 1)
        w = np.minimum(idx, SMOOTH)
        ys = (c[idx] - c[idx - w]) / w  # trailing mean of up to SMOOTH generations
        inside = (grid >= x[0]) & (grid <= x[-1])
        out[k, inside] = np.interp(grid[inside], x, ys)
    return grid, out


def _lesson_grid(runs: list[Run], grid: np.ndarray) -> np.ndarray:
    """Each run's lesson at each grid step (from lessons.json), NaN past the run's last step."""
    out = np.full((len(runs), len(grid)), np.nan)
    for k, r in enumerate(runs):
        if not r.entered:
            continue
        steps = sorted((s, les) for les, s in r.entered.items())
        vals = np.full(len(grid), float(steps[0][1]))
        for s, les in steps:
            vals[grid >= s] = les
        vals[grid > r.steps] = np.nan
        out[k] = vals
    return out


def learning_curves(runs: list[Run], mode: str, models: list[str], path: Path) -> bool:
    """Fitness mean vs steps per model in one actuation mode (mean over seeds, band: min–max), and lessons.

    Returns False (and writes nothing) when the mode has no run with a finished generation.
    """
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    from ...report.plots import _plt, _steps_fmt

    cells = [(m, [r for r in runs if r.model == m and r.mode == mode and r.data.metrics]) for m in models]
    cells = [(m, rs) for m, rs in cells if rs]
    if not cells:
        return False
    plt = _plt()
    fig, (ax_f, ax_l) = plt.subplots(2, 1, figsize=(12, 7), sharex=True, gridspec_kw={"height_ratios": [3, 1.4]})
    others = iter(OTHER_COLORS * 4)
    x_max = 0.0
    for m, rs in cells:
        c = MODEL_COLORS.get(m) or next(others)
        grid, vals = _curve_grid(rs, "fitness_mean")
        x_max = max(x_max, float(grid[-1]))
        with warnings.catch_warnings():  # all-NaN columns (no run covers a step) stay NaN
            warnings.simplefilter("ignore", RuntimeWarning)
            mean, lo, hi = np.nanmean(vals, 0), np.nanmin(vals, 0), np.nanmax(vals, 0)
            les = np.nanmean(_lesson_grid(rs, grid), 0)
        count = np.sum(~np.isnan(vals), 0)
        unf = sum(not r.finished for r in rs)
        label = f"{model_title(m)}: {len(rs)} seed{'s' if len(rs) != 1 else ''}"
        label += f", {unf} unfinished" if unf else ""
        ax_f.plot(grid, mean, color=c, lw=1.8, label=label)
        band = count >= 2
        if band.any():
            ax_f.fill_between(grid, lo, hi, where=band, color=c, alpha=0.18, lw=0)
        ax_l.plot(grid, les, color=c, lw=1.8, drawstyle="steps-post")
        seed = seed_entered(m, rs[0].data.cfg.curriculum.start_lesson)
        if seed:
            pts = sorted((s, le) for le, s in seed.items())
            sx = [s for s, _ in pts if s <= grid[-1]] + [grid[-1]]
            sl = [le for s, le in pts if s <= grid[-1]]
            sl.append(sl[-1])
            ax_l.plot(sx, sl, color=c, lw=1.1, ls=":", drawstyle="steps-post")
    ax_f.axhline(0, color="0.6", lw=0.8)
    ax_f.set_ylabel("population mean fitness")
    ax_f.set_title(f"{mode}: mean fitness per generation (trailing mean of {SMOOTH} generations), "
                   "mean over seeds; band: min–max over seeds")
    ax_f.legend(fontsize=9, loc="best")
    ax_l.set_ylabel("lesson")
    ax_l.set_title("lesson (mean over seeds; dotted: the seed's model, its Table 2)", fontsize=9)
    ax_l.yaxis.set_major_locator(MaxNLocator(integer=True))
    c0 = cells[0][1][0].data.cfg
    ax_l.set_ylim(c0.curriculum.start_lesson - 0.3, len(c0.lesson_list()) - 0.7)
    ax_l.set_xlabel("environment steps (summed over the population)")
    ax_l.xaxis.set_major_formatter(FuncFormatter(_steps_fmt))
    ax_l.set_xlim(0, max(x_max, 1.0))
    for ax in (ax_f, ax_l):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True
