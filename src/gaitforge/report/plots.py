"""Charts for the report (matplotlib, Agg backend, PNG): learning curves and the genome's evolution."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .runs import SEED_TABLE2, RunData

AXIS_COLORS = ("#d62728", "#2ca02c", "#1f77b4")  # x, y (long axis), z
RUN_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f")


def _plt():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _steps_fmt(x, _pos=None) -> str:
    if abs(x) >= 1e6:
        return f"{x / 1e6:g}M"
    if abs(x) >= 1e3:
        return f"{x / 1e3:g}k"
    return f"{x:g}"


def seed_lesson_steps(preset: str, start_lesson: int = 1) -> tuple[list[int], list[int]] | None:
    """(steps, lesson) where the seed's model entered each lesson (Table 2, cumulative), or None."""
    col = SEED_TABLE2.get(preset)
    if col is None:
        return None
    steps, lessons, s = [0], [start_lesson], 0
    for i, n in enumerate(col[:-1]):
        if n is None:
            break
        s += n
        steps.append(s)
        lessons.append(start_lesson + i + 1)
    return steps, lessons


def learning_curves(runs: list[RunData], path: Path) -> Path:
    """Fitness (mean, max), goal rate and lesson against steps; every run overlaid (seed Figure 4)."""
    plt = _plt()
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    fig, axes = plt.subplots(3, 1, figsize=(12, 7.2), sharex=True, gridspec_kw={"height_ratios": [3, 1.3, 1.3]})
    ax_f, ax_g, ax_l = axes
    x_max = max((r.metrics[-1]["steps"] for r in runs if r.metrics), default=1)
    for k, run in enumerate(runs):
        c = RUN_COLORS[k % len(RUN_COLORS)]
        m = run.metrics
        if not m:
            continue
        x = np.array([r["steps"] for r in m])
        marker = "o" if len(m) <= 30 else None
        ax_f.plot(x, [r["fitness_mean"] for r in m], color=c, lw=1.8, marker=marker, ms=3,
                  label=f"{run.name}: mean")
        ax_f.plot(x, [r["fitness_max"] for r in m], color=c, lw=1.2, ls="--", alpha=0.85,
                  label=f"{run.name}: max")
        ax_g.plot(x, [r["goal_rate"] for r in m], color=c, lw=1.5, marker=marker, ms=3, label=run.name)
        ax_g.plot(x, [r["fall_rate"] for r in m], color=c, lw=1.0, ls=":", alpha=0.8)
        # The lesson each generation trained in, then where the run ended.
        xs = np.concatenate([[0], x])
        ls = [m[0]["lesson"]] + [r["lesson"] for r in m]
        if run.final_lesson != ls[-1]:
            xs, ls = np.concatenate([xs, [x[-1]]]), ls + [run.final_lesson]
        ax_l.step(xs, ls, where="pre", color=c, lw=1.8, label=run.name)
        seed = seed_lesson_steps(run.preset, run.cfg.curriculum.start_lesson)
        if seed is not None:  # the seed's lesson changes, within the steps the runs cover
            keep = [(a, b) for a, b in zip(*seed) if a <= x_max]
            sx = [a for a, _ in keep] + [x_max]
            sl = [b for _, b in keep] + [keep[-1][1]]
            ax_l.step(sx, sl, where="post", color=c, lw=1.2, ls=":", alpha=0.9,
                      label=f"seed Table 2 ({run.preset})")
    ax_f.set_ylabel("fitness (episode return)")
    ax_f.axhline(0, color="0.6", lw=0.8)
    ax_f.set_title("Learning curves: population fitness per generation (solid: mean, dashed: max)")
    if any(r.metrics for r in runs):
        ax_f.legend(fontsize=8, ncol=2, loc="best")
    else:
        ax_f.text(0.5, 0.5, "no generation finished yet", transform=ax_f.transAxes, ha="center", color="0.4")
    ax_g.set_ylabel("rate")
    ax_g.set_ylim(-0.03, 1.03)
    ax_g.set_title("goal reached (solid) and fell (dotted), share of episodes", fontsize=9)
    ax_l.set_ylabel("lesson")
    ax_l.yaxis.set_major_locator(MaxNLocator(integer=True))
    nles = max((len(r.cfg.lesson_list()) for r in runs), default=6)
    ax_l.set_ylim(-0.3 + min((r.cfg.curriculum.start_lesson for r in runs), default=1), nles - 0.7)
    ax_l.set_xlabel("environment steps (summed over the population)")
    ax_l.xaxis.set_major_formatter(FuncFormatter(_steps_fmt))
    if any(seed_lesson_steps(r.preset) for r in runs):
        ax_l.legend(fontsize=8, loc="lower right")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def genome_evolution(run: RunData, path: Path) -> Path:
    """Per genome section: population mean (line) and range (band) of each scale, best individual dashed."""
    plt = _plt()

    pop = run.population
    gens = sorted({r["generation"] for r in pop})
    plan = run.cfg.body.body_plan()
    fig, axes = plt.subplots(-(-len(plan.sections) // 4), 4, figsize=(12, 5.6), sharex=True, sharey=True)
    if gens:
        arr = {g: np.stack([r["_genome"].scales for r in pop if r["generation"] == g]) for g in gens}
        mean = np.stack([arr[g].mean(axis=0) for g in gens])  # (G, 8, 3)
        lo = np.stack([arr[g].min(axis=0) for g in gens])
        hi = np.stack([arr[g].max(axis=0) for g in gens])
        best = {r["generation"]: r["_genome"].scales for r in run.history}
        bg = [g for g in gens if g in best]
        bs = np.stack([best[g] for g in bg]) if bg else None
    for s, sec in enumerate(plan.sections):
        ax = axes.flat[s]
        if gens:
            for a, (axis, c) in enumerate(zip("xyz", AXIS_COLORS)):
                ax.fill_between(gens, lo[:, s, a], hi[:, s, a], color=c, alpha=0.12, lw=0)
                ax.plot(gens, mean[:, s, a], color=c, lw=1.6, label=f"{axis} mean")
                if bs is not None:
                    ax.plot(bg, bs[:, s, a], color=c, lw=1.0, ls="--", label=f"{axis} best")
        ax.set_yscale("log")
        ax.set_ylim(plan.scale_bounds[0] * 0.9, plan.scale_bounds[1] * 1.1)
        ax.set_yticks([1 / 9, 1 / 3, 1, 3])
        ax.set_yticklabels(["1/9", "1/3", "1", "3"])
        ax.minorticks_off()
        ax.axhline(1, color="0.5", lw=0.7)
        ax.set_title(sec.replace("_", " "), fontsize=10)
        ax.grid(alpha=0.3)
        if s >= 4:
            ax.set_xlabel("generation")
        if s % 4 == 0:
            ax.set_ylabel("scale")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=6, fontsize=9, frameon=False)
    fig.suptitle(f"{run.name}: genome scales per section over generations "
                 "(x lateral, y along the capsule, z; band = population range)", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
