"""The summary of a sweep: per setting, over its seeds, the median and range of lesson entry steps,
arrivals (episodes that reached the goal), final fitness, the mean lesson over the run's steps and the
mean episode return over its last 20 % of steps; each seed's lesson entries; one figure of the curves
per setting.  It is how settings are compared for sample efficiency: a sweep file with a setting each.

``write_summary(DIR)`` writes ``summary.md``, ``summary.json`` and ``curves-<setting>.png``.
A seed that never entered a lesson counts as later than every seed that did (the median is
"not reached" when fewer than half did).
"""

from __future__ import annotations

import json
import math
import statistics
from pathlib import Path
from typing import Any

from ..errors import UserError
from .store import SweepDir


def mean_lesson(rows: list[dict[str, float]]) -> float:
    """The lesson averaged over a run's steps: each generation's lesson weighted by the steps it trained
    (higher: further, sooner)."""
    done, acc = 0.0, 0.0
    for r in rows:
        acc += float(r["lesson"]) * (float(r["steps"]) - done)
        done = float(r["steps"])
    return acc / done if done else float(rows[0]["lesson"])


def late_return(rows: list[dict[str, float]], share: float = 0.2) -> float | None:
    """The mean of the generations' mean episode return over the last ``share`` of the run's steps (None if
    none has episodes)."""
    if not rows:
        return None
    total = float(rows[-1]["steps"])
    xs = [float(r["episode_return_mean"]) for r in rows
          if float(r["steps"]) > (1 - share) * total and math.isfinite(float(r["episode_return_mean"]))]
    return statistics.fmean(xs) if xs else None


def _run_facts(run_dir: Path) -> dict[str, Any] | None:
    """One run's numbers (None if it has no generation yet); UserError if it is unreadable."""
    from ..run.store import RunDir, RunDirError

    if not (run_dir / "run.json").is_file():
        return None
    try:
        run = RunDir.open(run_dir)
        rows = run.metrics()
        lessons = run.lessons()
        pop = run.population()
        meta = run.meta()
    except RunDirError as e:
        raise UserError(str(e)) from None
    if not rows:
        return None
    entered: dict[int, int] = {}
    for x in lessons:
        entered.setdefault(int(x["lesson"]), int(x["step"]))
    last = rows[-1]
    return {
        "status": meta.get("status"), "steps": int(last["steps"]), "generations": len(rows),
        "lesson_entered": entered, "final_lesson": int(last["lesson"]),
        "arrivals": int(sum(int(r.get("reached_goal", 0)) for r in pop)),
        "episodes": int(sum(int(r["episodes"]) for r in rows)),
        "final_fitness_max": float(last["fitness_max"]), "final_fitness_mean": float(last["fitness_mean"]),
        "mean_lesson": mean_lesson(rows), "late_return": late_return(rows),
        "curve": [[int(r["steps"]), float(r["fitness_mean"]), float(r["fitness_max"]), int(r["lesson"])]
                  for r in rows],
    }


def _stats(xs: list[float]) -> dict[str, Any]:
    """Median and range; +inf (not reached) allowed: the median is None when it falls there."""
    if not xs:
        return {"n": 0, "median": None, "min": None, "max": None}
    med = statistics.median(sorted(xs))
    fin = [x for x in xs if math.isfinite(x)]
    return {"n": len(fin), "median": med if math.isfinite(med) else None,
            "min": min(fin) if fin else None, "max": max(fin) if fin else None}


def summarize(sweep: SweepDir) -> dict[str, Any]:
    """Every setting's runs read and summarised (a dict: JSON-able)."""
    meta = sweep.meta()
    names = meta.get("runs", [])
    spec = meta["spec"]
    settings: dict[str, dict[str, Any]] = {}
    for r in names:
        facts = _run_facts(sweep.run_path(r["name"]))
        settings.setdefault(r["setting"], {"runs": {}})["runs"][str(r["seed"])] = facts
    for s in settings.values():
        done = [f for f in s["runs"].values() if f is not None]
        lessons = sorted({le for f in done for le in f["lesson_entered"]})
        start = min(lessons, default=1)
        s["lessons"] = {str(le): _stats([float(f["lesson_entered"].get(le, math.inf)) for f in done])
                        for le in lessons if le != start}
        for key in ("arrivals", "final_fitness_max", "final_fitness_mean", "final_lesson", "steps", "mean_lesson",
                    "late_return"):
            s[key] = _stats([float(f[key]) for f in done if f[key] is not None])
        s["seeds_with_data"] = len(done)
        s["finished"] = sum(f["status"] == "finished" for f in done)
    return {"sweep": str(sweep.path), "preset": spec.get("preset"), "seeds": spec.get("seeds"),
            "settings": settings}


def _fmt(st: dict[str, Any], decimals: int = 0) -> str:
    def one(x):
        if x is None:
            return "-"
        return f"{x:,.{decimals}f}"

    if st["median"] is None and st["n"] == 0:
        return "-"
    if st["min"] == st["max"]:
        return one(st["median"])
    return f"{one(st['median'])} ({one(st['min'])}–{one(st['max'])})"


def _lessons_per_seed(sets: dict[str, Any], lessons: list[int]) -> list[str]:
    """A Markdown table of every run's lesson entry steps, a row per (setting, seed)."""
    head = ["setting", "seed"] + [f"lesson {le}" for le in lessons] + ["mean lesson", "return, last 20 %"]
    lines = ["", "Each seed: the step at which it entered each lesson ('-': not reached)", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, s in sets.items():
        for seed, f in s["runs"].items():
            if f is None:
                continue
            ret = "-" if f["late_return"] is None else f"{f['late_return']:.1f}"
            lines.append("| " + " | ".join([name, seed] + [f"{f['lesson_entered'][le]:,}" if le in f["lesson_entered"]
                                                             else "-" for le in lessons]
                                            + [f"{f['mean_lesson']:.2f}", ret]) + " |")
    return lines


def markdown(summary: dict[str, Any]) -> str:
    """The summary as Markdown: a row per setting, then a row per run."""
    sets = summary["settings"]
    lessons = sorted({int(le) for s in sets.values() for le in s["lessons"]})
    head = (["setting", "runs (finished)"] + [f"lesson {le} entered at" for le in lessons]
            + ["arrivals", "final best fitness", "final mean fitness", "final lesson", "mean lesson",
               "return, last 20 %"])
    lines = [f"Sweep {summary['sweep']}: per setting, median (min–max) over seeds; a lesson entry as "
             "'step, k/n seeds' ('not reached' when fewer than half did)", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, s in sets.items():
        n = s["seeds_with_data"]
        cells = [name, f"{n} ({s['finished']})"]
        for le in lessons:
            st = s["lessons"].get(str(le), {"n": 0, "median": None, "min": None, "max": None})
            step = "not reached" if st["median"] is None else _fmt(st)
            cells.append(f"{step}, {st['n']}/{n}")
        cells += [_fmt(s["arrivals"]), _fmt(s["final_fitness_max"], 1), _fmt(s["final_fitness_mean"], 1),
                  _fmt(s["final_lesson"]), _fmt(s["mean_lesson"], 2), _fmt(s["late_return"], 1)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines + _lessons_per_seed(sets, lessons)) + "\n"


def curves_figure(name: str, setting: dict[str, Any], path: Path) -> Path:
    """One figure of a setting: mean fitness per generation (each seed, and the median) and the lesson."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt
    import numpy as np

    fig, (ax, axl) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, height_ratios=[2, 1])
    curves = {seed: np.array(f["curve"], dtype=float) for seed, f in setting["runs"].items() if f}
    for seed, c in curves.items():
        ax.plot(c[:, 0], c[:, 1], lw=1, alpha=0.6, label=f"seed {seed}")
        axl.step(c[:, 0], c[:, 3], where="post", lw=1, alpha=0.7)
    if len(curves) > 1:
        n = min(len(c) for c in curves.values())
        stack = np.stack([c[:n] for c in curves.values()])
        ax.plot(stack[0, :, 0], np.median(stack[:, :, 1], axis=0), color="black", lw=2, label="median")
    ax.set_ylabel("mean fitness per generation")
    ax.set_title(f"{name}: {len(curves)} seed(s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    axl.set_ylabel("lesson")
    axl.set_xlabel("environment steps (summed over the population)")
    axl.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def write_summary(path: str | Path, out: str | Path | None = None, print_table: bool = False) -> list[Path]:
    """summary.md, summary.json and a curves figure per setting, into `out` (default: the sweep directory)."""
    from ..run.store import atomic_write

    sweep = SweepDir.open(path)
    summary = summarize(sweep)
    dest = Path(out) if out is not None else sweep.path
    try:
        dest.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UserError(f"cannot create {dest}: {e.strerror}") from None
    text = markdown(summary)
    if print_table:
        print(text)
    atomic_write(dest / "summary.md", text)
    atomic_write(dest / "summary.json", json.dumps(summary, indent=1) + "\n")
    paths = [dest / "summary.md", dest / "summary.json"]
    for name, s in summary["settings"].items():
        if any(s["runs"].values()):
            paths.append(curves_figure(name, s, dest / f"curves-{name}.png"))
    return paths
