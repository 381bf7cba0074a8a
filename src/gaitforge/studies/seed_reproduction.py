"""``gaitforge results DIR``: the seed's experiments (SPEC 6) reproduced side by side, as a Markdown page.

DIR holds one folder per run in the run-directory format, but only its small files
(``gaitforge collect --gait`` copies them: run.json, config.yaml, metrics.csv,
lessons.json, population.jsonl, best/genome.json, best/body.xml, best/history.jsonl).
The page (default ``docs/RESULTS.md``) and its figures (``docs/results/``, named after
the page) are rebuilt from those files alone, every time, so every number on it is a
measurement of those files; the seed's own numbers (its Table 2) are quoted beside them
and labelled as the seed's.

Runs are grouped into cells by model (the run's preset, ``seed-model1`` ... ``seed-model4``;
any other preset gets its own group) and actuation mode (``body.actuation``); the seeds
of a cell are averaged, with their spread (min–max).  Unfinished runs (run.json status
other than ``finished``) are included and marked.  Gaits (stepping, spinning, slithering)
come from each run's ``gait.json`` (``gaitforge gait RUN``: the final policy replayed on the
best body, written by ``gaitforge collect --gait`` for finished runs); a person's notes on the
videos go in a marked block that a rebuild keeps.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..body.plans import quadruped
from ..body.genome import Genome
from ..errors import UserError
from . import add_study_command, fill, md_table, paragraphs, share_word

if TYPE_CHECKING:  # run.config and report.runs import mujoco: imported where used, so `gaitforge` starts fast
    from ..run.store import Body, RunData

MODELS = ("seed-model1", "seed-model2", "seed-model3", "seed-model4")
MODES = ("joint_motor", "limb_torque")
#: Generations at the end of a run whose population the body and fitness summaries average over.
LAST_GENERATIONS = 50
#: Generations in the trailing mean that smooths each run's learning curve before seeds are averaged.
SMOOTH = 10
MODEL_COLORS = {"seed-model1": "#1f77b4", "seed-model2": "#ff7f0e", "seed-model3": "#2ca02c",
                "seed-model4": "#d62728"}
OTHER_COLORS = ("#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")
VERDICT_START = "<!-- human verdict: start (kept when gaitforge results rebuilds this page) -->"
VERDICT_END = "<!-- human verdict: end -->"
VERDICT_PLACEHOLDER = ("_No notes yet from a person who has watched the videos "
                       "(`gaitforge play RUN --video FILE` on the full run directories); "
                       "`gaitforge results` never writes this block._")
GAIT_FILE = "gait.json"
#: The order the page counts gait labels in; analysis/gait.py's other labels (LABELS) come after these.
GAIT_ORDER = ("steps", "spins", "slithers", "topples", "still", "fell", "unstable", "other")
GAIT_METRICS = ("speed_mps", "yaw_rate_dps", "turns_per_metre", "torso_height_rel", "duty_factor", "touchdown_hz",
                "fall_rate")
DISCUSSION_START = "<!-- discussion: start (kept when gaitforge results rebuilds this page) -->"
DISCUSSION_END = "<!-- discussion: end -->"
DISCUSSION_PLACEHOLDER = "_No discussion written yet; `gaitforge results` never writes this block._"
DASH = "–"


# --------------------------------------------------------------------------- reading

@dataclass
class Run:
    """One run directory's data with the facts the page groups and labels it by."""

    data: RunData
    model: str  #: preset
    mode: str  #: body.actuation
    seed: int
    finished: bool
    entered: dict[int, int] = field(default_factory=dict)  #: lesson -> step first entered

    @property
    def name(self) -> str:
        return self.data.name

    @property
    def steps(self) -> int:
        return self.data.steps

    @property
    def total_steps(self) -> int:
        return int(self.data.cfg.total_steps)

    @property
    def torque(self) -> float:
        return float(self.data.cfg.body.torque_multiplier)

    @property
    def mutate(self) -> bool:
        return bool(self.data.cfg.search.ga.mutate)

    def mark(self) -> str:
        """' (unfinished)' for a run still training or stopped early."""
        return "" if self.finished else " (unfinished)"

    def final_body(self) -> Body | None:
        """The last generation's fittest body, from best/history.jsonl."""
        from ..run.store import Body

        h = self.data.history
        if not h:
            return None
        rec = max(h, key=lambda r: r["generation"])
        return Body(rec["_genome"], f"{self.name}: fittest of generation {rec['generation']}", rec["generation"],
                    rec["fitness"], rec.get("id"))

    def gait(self) -> dict | None:
        """The run's gait.json (``gaitforge gait``), or None when it has none; UserError if it is unreadable."""
        import json

        from ..analysis.gait import LABELS

        p = self.data.path / GAIT_FILE
        if not p.is_file():
            return None
        try:
            g = json.loads(p.read_text())
            ok = (g.get("version") == 1 and g.get("label") in LABELS and isinstance(g.get("labels"), dict)
                  and all(isinstance(g["metrics"].get(k), (int, float)) for k in GAIT_METRICS))
        except (OSError, ValueError, AttributeError, TypeError) as e:
            raise UserError(f"{p} is unreadable ({type(e).__name__}: {e})") from None
        if not ok:
            raise UserError(f"{p} is not a gait.json of version 1 with a label and the metrics "
                            f"{', '.join(GAIT_METRICS)}")
        return g

    def last_generations(self) -> list[int]:
        gens = sorted({r["generation"] for r in self.data.population})
        return gens[-LAST_GENERATIONS:]

    def last_fitness(self, column: str = "fitness_mean") -> float | None:
        """Mean of a metrics column over the last LAST_GENERATIONS generations."""
        m = self.data.metrics[-LAST_GENERATIONS:]
        return float(np.mean([r[column] for r in m])) if m else None


def load_runs(path: str | Path) -> list[Run]:
    """Every run folder in `path`, read and checked; UserError (one line) if `path` is not such a folder."""
    from ..run.store import RunData

    p = Path(path)
    if not p.exists():
        raise UserError(f"{p} does not exist")
    if not p.is_dir():
        raise UserError(f"{p} is not a directory")
    if (p / "run.json").is_file():
        raise UserError(f"{p} is a single run; give the folder that holds the run folders "
                        "(e.g. results/seed-reproduction)")
    subs = sorted(d for d in p.iterdir() if d.is_dir() and not d.name.startswith("."))
    if not subs:
        raise UserError(f"{p} holds no run folders (collect them with: gaitforge collect --population --gait RUN... --out DIR)")
    runs = []
    for d in subs:
        if not (d / "run.json").is_file():
            raise UserError(f"{d} is not a gaitforge run (no run.json); {p} must hold only run folders")
        data = RunData(d)  # raises UserError naming what is wrong
        entered: dict[int, int] = {}
        for x in data.lessons:
            entered.setdefault(int(x["lesson"]), int(x["step"]))
        runs.append(Run(data, data.preset, str(data.cfg.body.actuation), int(data.cfg.seed),
                        data.status == "finished", entered))
    return runs


def _model_order(runs: list[Run]) -> list[str]:
    others = sorted({r.model for r in runs} - set(MODELS))
    return list(MODELS) + others


def model_title(model: str) -> str:
    from ..report.runs import SEED_MODEL_TITLE

    t = SEED_MODEL_TITLE.get(model)
    return t[len("seed "):] if t else f"preset {model}"


def model_torque(model: str, runs: list[Run]) -> float | None:
    """T of a model: the preset's (seed models), else the runs' if they agree."""
    from ..run.config import PRESETS

    pre = (PRESETS[model].overrides if model in PRESETS else {}).get("body", {}).get("torque_multiplier")
    if pre is not None and model in MODELS:
        return float(pre)
    ts = {r.torque for r in runs if r.model == model}
    return ts.pop() if len(ts) == 1 else None


def seed_entered(model: str, start: int = 1) -> dict[int, int]:
    """The step at which the seed's model entered each lesson it reached (running total of its Table 2).

    Lesson start + j (j >= 1) was entered after the steps of the j lessons before it, whenever the
    seed gives numbers for all of those (SPEC 6 reads Table 2 as steps spent in each lesson: model 3
    entered lesson 5 after 35k + 80k + 40k + 380k = 535k).  By the same reading models 1 and 4,
    with 725k and 760k steps in lesson 4, entered lesson 5 at 1.1 M and 1.055 M steps; their
    'not reached' in the lesson-5 row says they never finished it.  This matches the learning-curve
    overlay of ``gaitforge report``.
    """
    from ..report.runs import SEED_TABLE2

    col = SEED_TABLE2.get(model)
    if col is None:
        return {}
    out = {start: 0}
    for j in range(1, len(col)):
        if any(v is None for v in col[:j]):
            break
        out[start + j] = sum(col[:j])
    return out


# --------------------------------------------------------------------------- number formatting

def _int(x: float) -> str:
    return f"{round(x):,}"


def _f(x: float | None, nd: int = 2) -> str:
    if x is None or not math.isfinite(x):
        return DASH
    return f"{x:,.{nd}f}"


def spread(values: list[float], fmt: Callable[[float], str] = _int) -> str:
    """'mean (min–max)' of the values, or the value alone for one; '–' for none."""
    if not values:
        return DASH
    if len(values) == 1:
        return fmt(values[0])
    lo, hi = min(values), max(values)
    if fmt(lo) == fmt(hi):
        return f"{fmt(float(np.mean(values)))} (all {len(values)} equal)"
    return f"{fmt(float(np.mean(values)))} ({fmt(lo)}–{fmt(hi)})"


def stat_cell(runs: list[Run], value: Callable[[Run], float | None], fmt: Callable[[float], str] = _int,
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


# --------------------------------------------------------------------------- body measurements

@dataclass
class BodyFacts:
    """Proportions of one genome (m unless a ratio)."""

    front_r: float
    back_r: float
    front_len: float  #: 2 (h_upper + h_lower): hip to foot, sphere centre to sphere centre
    back_len: float
    tail_r: float  #: relative to the default tail: sqrt(sx sz)
    tail_len: float  #: relative to the default tail: sy
    torso_height: float
    mass: float

    @property
    def radius_ratio(self) -> float:
        """Front leg radius / back leg radius."""
        return self.front_r / self.back_r

    @property
    def length_ratio(self) -> float:
        return self.front_len / self.back_len

    @classmethod
    def of(cls, g: Genome) -> BodyFacts:
        caps = quadruped.capsules(g.scales)
        tail = g.section("tail")
        mass = sum(caps[sec].volume for sec in quadruped.PART_SECTION.values()) * quadruped.DENSITY
        return cls(caps["front_upper_leg"].r, caps["back_upper_leg"].r,
                   2.0 * (caps["front_upper_leg"].h + caps["front_lower_leg"].h),
                   2.0 * (caps["back_upper_leg"].h + caps["back_lower_leg"].h),
                   math.sqrt(float(tail[0]) * float(tail[2])), float(tail[1]),
                   quadruped.placement(g.scales).torso_height, mass)

    @classmethod
    def mean(cls, facts: list[BodyFacts]) -> MeanFacts:
        return MeanFacts(facts)


class MeanFacts:
    """Means of BodyFacts fields (and of the per-body ratios) over many bodies."""

    def __init__(self, facts: list[BodyFacts]):
        self.n = len(facts)

        def m(f):
            return float(np.mean([f(x) for x in facts])) if facts else float("nan")

        self.front_r, self.back_r = m(lambda x: x.front_r), m(lambda x: x.back_r)
        self.front_len, self.back_len = m(lambda x: x.front_len), m(lambda x: x.back_len)
        self.tail_r, self.tail_len = m(lambda x: x.tail_r), m(lambda x: x.tail_len)
        self.torso_height, self.mass = m(lambda x: x.torso_height), m(lambda x: x.mass)
        self.radius_ratio, self.length_ratio = m(lambda x: x.radius_ratio), m(lambda x: x.length_ratio)


def population_facts(run: Run) -> MeanFacts | None:
    gens = set(run.last_generations())
    facts = [BodyFacts.of(r["_genome"]) for r in run.data.population if r["generation"] in gens]
    return MeanFacts(facts) if facts else None


# --------------------------------------------------------------------------- figures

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

    from ..report.plots import _plt, _steps_fmt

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


# --------------------------------------------------------------------------- markdown pieces


def _cell_runs(runs: list[Run], model: str, mode: str) -> list[Run]:
    return sorted((r for r in runs if r.model == model and r.mode == mode), key=lambda r: (r.seed, r.name))


def _count_range(ns: list[int]) -> str:
    if not ns:
        return "0"
    return str(ns[0]) if min(ns) == max(ns) else f"{min(ns)}–{max(ns)}"


def _lesson_fmt(x: float) -> str:
    return f"{x:.1f}".rstrip("0").rstrip(".")


def _seed_step(v: int | None) -> str:
    return "not reached" if v is None else f"{v:,}"


def runs_section(runs: list[Run], models: list[str], modes: list[str]) -> str:
    head = ["model"] + modes
    rows = []
    for m in models:
        cells = []
        for mode in modes:
            rs = _cell_runs(runs, m, mode)
            if not rs:
                cells.append(DASH)
                continue
            unf = [r for r in rs if not r.finished]
            s = f"{len(rs)} run{'s' if len(rs) != 1 else ''} (seed{'s' if len(rs) != 1 else ''} " \
                f"{', '.join(str(r.seed) for r in rs)})"
            s += f", {len(unf)} unfinished" if unf else ", all finished"
            cells.append(s)
        rows.append([model_title(m)] + cells)
    unf = [r for r in runs if not r.finished]
    if unf:
        note = fill("results", "unfinished", table=md_table(
            ["run", "status", "steps done", "of", "generations"],
            [[f"`{r.name}`", r.data.status, f"{r.steps:,}", f"{r.total_steps:,}", f"{len(r.data.metrics):,}"]
             for r in unf]))
    else:
        note = fill("results", "all_finished")
    return paragraphs([md_table(head, rows) + "\n", note])


def table2_section(runs: list[Run], models: list[str], mode: str) -> str:
    """Our Table 2 for one actuation mode, the seed's column beside each model's."""
    from ..report.runs import SEED_TABLE2

    shown = [m for m in models if m in MODELS or _cell_runs(runs, m, mode)]
    head = ["lesson"]
    for m in shown:
        if m in SEED_TABLE2:
            head += [f"{model_title(m)}: seed", "ours"]
        else:
            head += [f"{model_title(m)}: ours"]
    any_run = next((r for r in runs), None)
    start = int(any_run.data.cfg.curriculum.start_lesson) if any_run else 1
    nles = len(any_run.data.cfg.lesson_list()) if any_run else 6
    last = nles - 1
    rows = []
    for i in range(start, nles):
        row = [f"{i}"]
        for m in shown:
            rs = _cell_runs(runs, m, mode)
            if i < last:
                ours = stat_cell(rs, lambda r, i=i: (r.entered[i + 1] - r.entered[i])
                                 if (i in r.entered and i + 1 in r.entered) else None, what="passed")
            else:
                ours = stat_cell(rs, lambda r, i=i: (r.steps - r.entered[i]) if i in r.entered else None)
                if ours != DASH and not ours.startswith("not "):
                    ours = "≥ " + ours + " (to the last step recorded)"
            if m in SEED_TABLE2:
                col = SEED_TABLE2[m]
                row += [_seed_step(col[i - start]) if i - start < len(col) else DASH, ours]
            else:
                row.append(ours)
        rows.append(row)
    row = [f"**lesson {last} entered at step**"]
    for m in shown:
        rs = _cell_runs(runs, m, mode)
        ours = stat_cell(rs, lambda r: r.entered.get(last))
        if m in SEED_TABLE2:
            row += [_seed_step(seed_entered(m, start).get(last)), ours]
        else:
            row.append(ours)
    rows.append(row)
    return md_table(head, rows)


def _mode_lessons(runs: list[Run], mode: str) -> tuple[int, int] | None:
    """(start lesson, number of lessons) of the runs in one actuation mode, or None if it has none."""
    rs = [r for r in runs if r.mode == mode]
    if not rs:
        return None
    cfg = rs[0].data.cfg
    return int(cfg.curriculum.start_lesson), len(cfg.lesson_list())


def _per_mode_tables(runs: list[Run], modes: list[str], table: Callable[[str, int, int], str]) -> str:
    """Per actuation mode, '**mode**' over ``table(mode, start lesson, number of lessons)``; 'no runs' if none."""
    out = []
    for mode in modes:
        lessons = _mode_lessons(runs, mode)
        if lessons is None:
            out.append(fill("results", "mode_no_runs", mode=mode))
            continue
        out.append(fill("results", "mode_table", mode=mode, table=table(mode, *lessons)))
    return paragraphs(out)


def _lesson_cells(runs: list[Run], model: str, mode: str, start: int, lesson: int) -> list[str]:
    """[the seed's step into `lesson`, ours (mean and spread over the cell's runs)] for one model and mode."""
    return [_seed_step(seed_entered(model, start).get(lesson)),
            stat_cell(_cell_runs(runs, model, mode), lambda r: r.entered.get(lesson))]


def claim_a(runs: list[Run], models: list[str], modes: list[str]) -> str:
    """Steps to reach each lesson (cumulative) vs T, the mutated models only (1-3)."""
    mutated = [m for m in MODELS[:3]]

    def table(mode: str, start: int, nles: int) -> str:
        head = ["reached lesson"]
        for m in mutated:
            t = model_torque(m, runs)
            head += [f"T = {t:g}: seed", "ours"]
        head.append("ours, fastest first (mean over the runs that reached it)")
        rows = []
        for i in range(start + 1, nles):
            row = [str(i)]
            means = []
            for m in mutated:
                rs = _cell_runs(runs, m, mode)
                row += _lesson_cells(runs, m, mode, start, i)
                have = [r.entered[i] for r in rs if i in r.entered]
                if have:
                    means.append((float(np.mean(have)), f"T = {model_torque(m, runs):g}", len(have), len(rs)))
            means.sort()
            row.append(" < ".join(f"{name} ({n}/{N})" for _, name, n, N in means) or DASH)
            rows.append(row)
        fin = ["final lesson"]
        fit = [f"mean fitness, last {LAST_GENERATIONS} generations"]
        for m in mutated:
            rs = _cell_runs(runs, m, mode)
            fin += [str(max(seed_entered(m, start))),
                    stat_cell(rs, lambda r: float(r.data.final_lesson), fmt=_lesson_fmt)]
            fit += [DASH, stat_cell(rs, lambda r: r.last_fitness(), fmt=lambda x: f"{x:.1f}")]
        rows += [fin + [""], fit + [""]]
        return md_table(head, rows)

    return _per_mode_tables(runs, modes, table)


def claim_b(runs: list[Run], modes: list[str]) -> str:
    """Model 3 (mutation) vs model 4 (no mutation) at T = 500, with model 1 beside (the seed: 4 ends near 1)."""
    ms = ["seed-model3", "seed-model4", "seed-model1"]

    def table(mode: str, start: int, nles: int) -> str:
        head = ["measurement"] + [f"{model_title(m)}: {w}" for m in ms for w in ("seed", "ours")]
        rows = []
        for i in range(start + 1, nles):
            row = [f"steps to reach lesson {i}"]
            for m in ms:
                row += _lesson_cells(runs, m, mode, start, i)
            rows.append(row)
        specs = [
            ("final lesson", lambda r: float(r.data.final_lesson), _lesson_fmt),
            (f"mean fitness, last {LAST_GENERATIONS} generations", lambda r: r.last_fitness(), lambda x: f"{x:.1f}"),
            (f"best fitness (generation max), mean of last {LAST_GENERATIONS} generations",
             lambda r: r.last_fitness("fitness_max"), lambda x: f"{x:.1f}"),
            (f"goal-reach rate, mean of last {LAST_GENERATIONS} generations", lambda r: r.last_fitness("goal_rate"),
             lambda x: f"{x:.0%}"),
            (f"fall rate, mean of last {LAST_GENERATIONS} generations", lambda r: r.last_fitness("fall_rate"),
             lambda x: f"{x:.0%}"),
            ("steps trained", lambda r: float(r.steps), _int),
        ]
        for label, fn, fmt in specs:
            row = [label]
            for m in ms:
                seed = str(max(seed_entered(m, start))) if label == "final lesson" else DASH
                row += [seed, stat_cell(_cell_runs(runs, m, mode), fn, fmt=fmt, what="with data")]
            rows.append(row)
        return md_table(head, rows)

    return _per_mode_tables(runs, modes, table)


def _facts_row(f) -> list[str]:
    larger = "front" if f.radius_ratio > 1 else ("back" if f.radius_ratio < 1 else "equal")
    return [_f(f.front_r, 3), _f(f.back_r, 3), f"{_f(f.radius_ratio)} ({larger})", _f(f.front_len), _f(f.back_len),
            _f(f.length_ratio), _f(f.tail_r), _f(f.tail_len), _f(f.torso_height), _f(f.mass, 0)]


FACT_HEAD = ["front leg r (m)", "back leg r (m)", "front/back r (thicker)", "front leg length (m)",
             "back leg length (m)", "front/back length", "tail r / default", "tail length / default",
             "torso height (m)", "mass (kg)"]


def claim_c(runs: list[Run], models: list[str], modes: list[str]) -> str:
    order = [r for m in models for mode in modes for r in _cell_runs(runs, m, mode)]
    default = BodyFacts.of(Genome.default())
    rows = [["default body", DASH, DASH, DASH, DASH] + _facts_row(default)]
    for r in order:
        b = r.final_body()
        if b is None:
            rows.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), "no generation yet"]
                        + [DASH] * len(FACT_HEAD))
            continue
        rows.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), str(b.generation)]
                    + _facts_row(BodyFacts.of(b.genome)))
    best = md_table(["run", "T", "mode", "seed", "generation"] + FACT_HEAD, rows)
    prow = []
    for r in order:
        pf = population_facts(r)
        gens = r.last_generations()
        span = f"{gens[0]}–{gens[-1]} ({pf.n} bodies)" if pf else "no generation yet"
        prow.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), span]
                    + (_facts_row(pf) if pf else [DASH] * len(FACT_HEAD)))
    pop = md_table(["run", "T", "mode", "seed", "generations"] + FACT_HEAD, prow)
    # torso height vs T, mutated models, per mode: mean over seeds
    trow = []
    for mode in modes:
        row = [mode]
        for m in MODELS[:3]:
            rs = [r for r in _cell_runs(runs, m, mode)]
            row.append(stat_cell(rs, lambda r: (BodyFacts.of(r.final_body().genome).torso_height
                                                if r.final_body() else None), fmt=lambda x: f"{x:.2f}",
                                 what="with a body"))
            row.append(stat_cell(rs, lambda r: (population_facts(r).torso_height if population_facts(r) else None),
                                 fmt=lambda x: f"{x:.2f}", what="with a body"))
        trow.append(row)
    thead = ["mode"] + [f"T = {model_torque(m, runs):g} {w}" for m in MODELS[:3]
                        for w in ("final best", f"population, last {LAST_GENERATIONS}")]
    return fill("results", "claim_c", best=best, population=pop, heights=md_table(thead, trow),
                last_generations=LAST_GENERATIONS, default_height=f"{default.torso_height:.2f}")[:-1]


def genome_table(bodies: list[tuple[str, Genome]]) -> str:
    head = ["section (x / y / z)"] + [name for name, _ in bodies]
    rows = []
    for i, sec in enumerate(quadruped.SECTIONS):
        rows.append([sec.replace("_", " ")] + [" / ".join(f"{v:.2f}" for v in g.scales[i]) for _, g in bodies])
    return md_table(head, rows)


# --------------------------------------------------------------------------- verdicts

#: A pair of legs is "large" against the other when its radius is at least this many times the other's.
LARGE_PAIR_RATIO = 1.5
#: The tail "shrinks" when its length is below this fraction of the default tail's.
SHRUNK_TAIL = 0.8


def _finished(runs: list[Run]) -> list[Run]:
    """Verdicts count finished runs only: an unfinished one is still moving."""
    return [r for r in runs if r.finished]


def _unfinished_note(runs: list[Run], mode: str) -> str:
    n = sum(1 for r in runs if r.mode == mode and not r.finished)
    return f" ({n} unfinished run{'s' if n != 1 else ''} of this mode not counted)" if n else ""


def _verdict(n_yes: int, n: int) -> str:
    return "holds" if n_yes > n / 2 else "does not hold" if n_yes == 0 else "holds for some runs"


def _reach(runs: list[Run], lesson: int) -> tuple[float | None, int, int]:
    """(mean step lesson was entered over the runs that entered it, how many did, how many runs)."""
    have = [r.entered[lesson] for r in runs if lesson in r.entered]
    return (float(np.mean(have)) if have else None), len(have), len(runs)


def verdict_a(runs: list[Run], modes: list[str]) -> str:
    """Claim (a) per mode: is lesson 5 entered sooner as T rises (125 < 250 < 500)?"""
    out = []
    for mode in modes:
        lessons = _mode_lessons(runs, mode)
        if lessons is None:
            out.append(f"- **{mode}**: not measured yet (no runs).")
            continue
        last = lessons[1] - 1
        cells = [(model_torque(m, runs), _reach(_finished(_cell_runs(runs, m, mode)), last)) for m in MODELS[:3]]
        cells = [(t, c) for t, c in cells if c[2]]
        note = _unfinished_note(runs, mode)
        if len(cells) < 2:
            out.append(f"- **{mode}**: not measured yet (finished runs of {len(cells)} of the 3 mutated models)"
                       f"{note}.")
            continue
        # never entered counts as later than any step; order by T must give decreasing steps
        key = [(c[0] if c[0] is not None else math.inf) for _, c in cells]
        ok = all(a > b for a, b in zip(key, key[1:])) and not math.isinf(key[-1])
        txt = ", ".join(f"T = {t:g}: {_int(c[0]) if c[0] is not None else 'not entered'} ({c[1]}/{c[2]})"
                        for t, c in cells)
        out.append(f"- **{mode}: {'holds' if ok else 'does not hold'}**: lesson {last} "
                   f"entered at {txt}" + ("" if len(cells) == 3 else f" (only {len(cells)} of 3 models have runs)")
                   + f"{note}.")
    return "\n".join(out)


def verdict_b(runs: list[Run], modes: list[str]) -> str:
    """Claim (b) per mode: does model 3 (mutation) enter lesson 5 sooner than model 4 (none), and by how much?"""
    seed3, seed4 = seed_entered("seed-model3"), seed_entered("seed-model4")
    last_seed = max(seed3)
    out = []
    for mode in modes:
        lessons = _mode_lessons(runs, mode)
        r3, r4 = _finished(_cell_runs(runs, "seed-model3", mode)), _finished(_cell_runs(runs, "seed-model4", mode))
        if lessons is None or not r3 or not r4:
            out.append(f"- **{mode}**: not measured yet (needs finished runs of both model 3 and model 4)"
                       f"{_unfinished_note(runs, mode)}.")
            continue
        last = lessons[1] - 1
        (a, na, NA), (b, nb, NB) = _reach(r3, last), _reach(r4, last)
        if a is None:
            out.append(f"- **{mode}: does not hold** so far: model 3 has not entered lesson {last} (0/{NA}).")
            continue
        if b is None:
            out.append(f"- **{mode}: holds**: model 3 entered lesson {last} at {_int(a)} ({na}/{NA}); model 4 "
                       f"never did (0/{NB}).")
            continue
        ratio = b / a
        out.append(f"- **{mode}: {'holds' if a < b else 'does not hold'}**: lesson {last} entered at {_int(a)} "
                   f"with mutation ({na}/{NA}) against {_int(b)} without ({nb}/{NB}), {ratio:.1f}× the steps "
                   f"(the seed: {_int(seed3[last_seed])} against {_int(seed4[last_seed])}, "
                   f"{seed4[last_seed] / seed3[last_seed]:.1f}×).")
    return "\n".join(out)


def verdict_c(runs: list[Run], modes: list[str]) -> str:
    """Claim (c) per mode, from the population means of the last generations of the mutated models."""
    out = []
    for mode in modes:
        rs = [(r, population_facts(r)) for m in MODELS[:3] for r in _finished(_cell_runs(runs, m, mode))]
        rs = [(r, f) for r, f in rs if f is not None]
        if not rs:
            out.append(f"- **{mode}**: not measured yet (no finished mutated run){_unfinished_note(runs, mode)}.")
            continue
        big = [r for r, f in rs if max(f.radius_ratio, 1 / f.radius_ratio) >= LARGE_PAIR_RATIO]
        short = [r for r, f in rs if f.tail_len < SHRUNK_TAIL]
        out.append(f"- **{mode}, one large pair of legs: {_verdict(len(big), len(rs))}**: in {len(big)} of "
                   f"{len(rs)} mutated runs one pair's radius is ≥ {LARGE_PAIR_RATIO:g}× the other's "
                   f"({', '.join(f'`{r.name}`' for r in big) or 'none'}).")
        out.append(f"- **{mode}, the tail shrinks: {_verdict(len(short), len(rs))}**: in {len(short)} of {len(rs)} "
                   f"the tail is shorter than {SHRUNK_TAIL:g} of the default "
                   f"(lengths / default: {', '.join(f'{f.tail_len:.2f}' for _, f in rs)}).")
        hs = []
        for m in MODELS[:3]:
            fs = [f.torso_height for r, f in rs if r.model == m]
            if fs:
                hs.append((model_torque(m, runs), float(np.mean(fs))))
        if len(hs) < 2:
            out.append(f"- **{mode}, taller as T grows**: not measured yet (one T only).")
        else:
            up = all(a[1] < b[1] for a, b in zip(hs, hs[1:]))
            rest = BodyFacts.of(Genome.default()).torso_height
            taller = all(h > rest for _, h in hs)
            word = "holds" if up else ("partly: all taller than the default body, but not in order of T" if taller
                                       else "does not hold")
            heights = ", ".join(f"T = {t:g}: {h:.2f} m" for t, h in hs)
            out.append(f"- **{mode}, taller as T grows: {word}**: torso height {heights} (default body {rest:.2f} m).")
    return "\n".join(out)


def _label_counts(gaits: list[dict]) -> str:
    from ..analysis.gait import LABELS

    order = GAIT_ORDER + tuple(k for k in LABELS if k not in GAIT_ORDER)
    c = {k: sum(1 for g in gaits if g["label"] == k) for k in order}
    return ", ".join(f"{k} {n}" for k, n in c.items() if n) or DASH


def gait_section(runs: list[Run], models: list[str], modes: list[str]) -> str:
    """Claim (d): each run's gait label and descriptors, then what they say about spinning and slithering."""
    gait = {r.name: r.gait() for r in runs}  # folder names are unique
    have = [(r, gait[r.name]) for r in runs if gait[r.name] is not None]
    if not have:
        return fill("results", "gaits_not_measured")[:-1]
    head = ["run", "label (episodes)", "speed m/s", "yaw rate °/s", "turns per m", "torso height / rest",
            "foot duty factor", "landings per foot, Hz", "falls"]
    rows = []
    for m in models:
        for mode in modes:
            for r in _cell_runs(runs, m, mode):
                g = gait[r.name]
                if g is None:
                    rows.append([f"`{r.name}`{r.mark()}", "no gait.json"] + [DASH] * 7)
                    continue
                x = g["metrics"]
                eps = ", ".join(f"{k} {n}" for k, n in g["labels"].items() if n)
                rows.append([f"`{r.name}`{r.mark()}", f"**{g['label']}** ({eps})", f"{x['speed_mps']:.2f}",
                             f"{x['yaw_rate_dps']:.0f}", f"{x['turns_per_metre']:.2f}", f"{x['torso_height_rel']:.2f}",
                             f"{x['duty_factor']:.2f}", f"{x['touchdown_hz']:.2f}", f"{x['fall_rate']:.0%}"])
    out = [md_table(head, rows) + "\n"]
    lines = []
    lt = [g for r, g in have if r.mode == "limb_torque"]
    jm = [g for r, g in have if r.mode == "joint_motor"]
    if lt:
        spin = sum(g["label"] == "spins" for g in lt)
        step = sum(g["label"] == "steps" for g in lt)
        verdict = _verdict(spin, len(lt))
        yaw = np.mean([g["metrics"]["yaw_rate_dps"] for g in lt])
        jm_txt = (f"; joint_motor: {_label_counts(jm)} (mean yaw rate "
                  f"{np.mean([g['metrics']['yaw_rate_dps'] for g in jm]):.0f} °/s)") if jm else ""
        lines.append(f"- **\"Limb-torque gaits spin rather than step\": {verdict}** in our runs: of {len(lt)} "
                     f"limb_torque run{'s' if len(lt) != 1 else ''}, {spin} spin{'s' if spin == 1 else ''} and {step} "
                     f"step{'s' if step == 1 else ''} (labels: {_label_counts(lt)}; mean yaw rate {yaw:.0f} °/s)"
                     f"{jm_txt}.")
    else:
        lines.append("- \"Limb-torque gaits spin rather than step\": **not measured yet** (no limb_torque run "
                     "with a gait.json).")
    m4 = [g for r, g in have if r.model == "seed-model4"]
    if m4:
        sl = sum(g["label"] == "slithers" for g in m4)
        verdict = _verdict(sl, len(m4))
        lines.append(f"- **\"The unmutated body slithers\": {verdict}** in our runs: of {len(m4)} model-4 "
                     f"run{'s' if len(m4) != 1 else ''} (the default body, no mutation), {sl} slither "
                     f"(labels: {_label_counts(m4)}; torso height / rest "
                     f"{np.mean([g['metrics']['torso_height_rel'] for g in m4]):.2f}, foot duty factor "
                     f"{np.mean([g['metrics']['duty_factor'] for g in m4]):.2f}, "
                     f"{np.mean([g['metrics']['touchdown_hz'] for g in m4]):.2f} landings per second per foot).")
    else:
        lines.append("- \"The unmutated body slithers\": **not measured yet** (no model-4 run with a gait.json).")
    out.append("\n".join(lines) + "\n")
    return paragraphs(out)


# --------------------------------------------------------------------------- the page

def _kept_block(out: Path, start: str = VERDICT_START, end: str = VERDICT_END,
                  placeholder: str = VERDICT_PLACEHOLDER) -> str:
    """The text between the markers start and end in the page out as it is now, else the placeholder."""
    if out.is_file():
        text = out.read_text()
        a, b = text.find(start), text.find(end)
        if a >= 0 and b > a:
            kept = text[a + len(start):b].strip("\n")
            if kept.strip():
                return kept
    return placeholder


def _prepare(out: Path) -> Path:
    if out.suffix.lower() != ".md":
        raise UserError(f"--out must name a Markdown file (.md), got {out}")
    if out.is_dir():
        raise UserError(f"--out {out} is a directory")
    figs = out.parent / out.stem.lower()
    if figs == out:
        figs = out.parent / (out.stem.lower() + "_files")
    try:
        figs.mkdir(parents=True, exist_ok=True)
        probe = figs / ".gaitforge_write_test"
        probe.write_text("")
        probe.unlink()
        if out.exists():
            with open(out, "a"):
                pass
    except OSError as e:
        raise UserError(f"cannot write {out} and its figures in {figs}: {e.strerror or e}") from None
    for old in list(figs.glob("curves_*.png")) + list(figs.glob("body_*.png")):
        old.unlink()
    return figs


def build_results(src: str | Path, out: str | Path = "docs/RESULTS.md", *, log=print) -> Path:
    """Write the results page `out` and its figures from the run folders in `src`; returns `out`."""
    runs = load_runs(src)
    out = Path(out)
    figs = _prepare(out)
    models = [m for m in _model_order(runs) if m in MODELS or any(r.model == m for r in runs)]
    present_modes = sorted({r.mode for r in runs}, key=lambda x: (MODES.index(x) if x in MODES else 9, x))
    modes = list(MODES) + [m for m in present_modes if m not in MODES]
    fields = {"src": Path(src).as_posix(), "figs": figs.name, "verdict_start": VERDICT_START,
              "verdict": _kept_block(out), "verdict_end": VERDICT_END, "discussion_start": DISCUSSION_START,
              "discussion": _kept_block(out, DISCUSSION_START, DISCUSSION_END, DISCUSSION_PLACEHOLDER),
              "discussion_end": DISCUSSION_END}
    fields.update(_found_fields(runs, models, modes))
    fields.update(_figure_fields(runs, models, modes, figs, log))
    fields.update(_claim_fields(runs, models, modes))
    fields.update(gait_rules(runs[0]))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(fill("results", "page", **fields))
    return out


def _found_fields(runs: list[Run], models: list[str], modes: list[str]) -> dict[str, str]:
    """The page's header counts, the runs table and Table 2."""
    from ..report.runs import SEED_TABLE2

    filled = [n for n in (len(_cell_runs(runs, m, mode)) for m in models for mode in modes) if n]
    cfg = runs[0].data.cfg
    start, last = int(cfg.curriculum.start_lesson), len(cfg.lesson_list()) - 1
    model3 = SEED_TABLE2["seed-model3"][:last - start]
    unfinished = sum(not r.finished for r in runs)
    return {
        "runs": f"{len(runs)} run{'s' if len(runs) != 1 else ''}", "finished": str(len(runs) - unfinished),
        "unfinished": str(unfinished), "filled": str(len(filled)), "cells": str(len(models) * len(modes)),
        "models": str(len(models)), "modes": str(len(modes)),
        "seeds": f"{_count_range(filled)} seed{'s' if max(filled, default=0) != 1 else ''}",
        "runs_section": runs_section(runs, models, modes), "last_lesson": str(last),
        "seed_model3_sum": " + ".join(f"{v:,}" for v in model3) + f" = {sum(model3):,}",
        "table2": paragraphs(fill("results", "table2_mode", mode=mode, table=table2_section(runs, models, mode),
                                  no_runs="" if any(r.mode == mode for r in runs)
                                  else fill("results", "table2_no_runs", mode=mode) + "\n")
                             for mode in modes),
    }


def _figure_fields(runs: list[Run], models: list[str], modes: list[str], figs: Path, log) -> dict[str, str]:
    """Draw the learning curves and render the best bodies into `figs`; the page's figure sections."""
    from ..media.stills import render_stills
    from ..run.store import Body

    curves = []
    for mode in modes:
        f = figs / f"curves_{mode}.png"
        curves.append(fill("results", "curve", mode=mode, figs=figs.name, file=f.name)
                      if learning_curves(runs, mode, models, f) else fill("results", "no_curve", mode=mode))
    todo = [(Body(Genome.default(), "default body (every scale 1)"), "body_default.png")]
    todo += [(b, f"body_{r.data.slug}.png") for r in runs if (b := r.final_body()) is not None]
    log(f"rendering {len(todo)} bod{'y' if len(todo) == 1 else 'ies'} ...")
    stills = render_stills(todo, runs[0].data.cfg.body_config(), figs, progress=False)
    default = stills["body_default.png"]
    return {"smooth": str(SMOOTH), "curves": paragraphs(curves), "default_mass": f"{default.mass:.0f}",
            "default_height": f"{default.height:.2f}",
            "bodies": paragraphs(_model_bodies(runs, m, modes, stills, figs.name) for m in models)}


def _model_bodies(runs: list[Run], model: str, modes: list[str], stills: dict, rel: str) -> str:
    """One model's section of the best bodies: a still of each run's final best body and their genomes."""
    rs = [r for mode in modes for r in _cell_runs(runs, model, mode)]
    if not rs:
        return fill("results", "model_no_bodies", title=model_title(model))
    imgs, caps, bodies = [], [], []
    for r in rs:
        b = r.final_body()
        col = f"{r.mode}, seed {r.seed}{r.mark()}"
        if b is None:
            imgs.append("no generation yet")
            caps.append(col)
            continue
        s = stills[f"body_{r.data.slug}.png"]
        imgs.append(f'<img src="{rel}/{s.file}" width="240" alt="{r.name}">')
        caps.append(f"{col}: generation {b.generation}, fitness {b.fitness:.1f}, {s.mass:.0f} kg, "
                    f"torso {s.height:.2f} m up")
        bodies.append((f"{r.mode}, seed {r.seed}", b.genome))
    tables = md_table([f"`{r.name}`" for r in rs], [imgs, caps])
    if bodies:
        tables += "\n\n" + genome_table(bodies)
    return fill("results", "model_bodies", title=model_title(model), tables=tables)


def _claim_fields(runs: list[Run], models: list[str], modes: list[str]) -> dict[str, str]:
    """The measurements and verdicts of the seed's claims (a) to (d)."""
    return {"mutated_torques": ", ".join(f"{model_torque(m, runs):g}" for m in MODELS[:3]),
            "model3_torque": f"{model_torque('seed-model3', runs):g}", "last_generations": str(LAST_GENERATIONS),
            "claim_a": claim_a(runs, models, modes), "verdict_a": verdict_a(runs, modes),
            "claim_b": claim_b(runs, modes), "verdict_b": verdict_b(runs, modes),
            "claim_c": claim_c(runs, models, modes), "verdict_c": verdict_c(runs, modes),
            "gaits": gait_section(runs, models, modes)}


def gait_rules(run: Run) -> dict[str, str]:
    """The gait labels' thresholds as the page states them, read from the classifier (analysis/gait.py)."""
    from ..analysis import gait

    lo, hi = gait.STEP_DUTY_RANGE
    dt = control_dt(run)
    min_air = f"{gait.MIN_AIR_STEPS} control steps" if dt is None else f"{1000 * gait.MIN_AIR_STEPS * dt:.0f} ms"
    return {"early_fall": share_word(gait.EARLY_FALL_FRACTION), "early": share_word(gait.EARLY_FRACTION),
            "topple_path": f"{100 * gait.TOPPLE_PATH_FRACTION:.0f} %", "still_speed": f"{gait.STILL_SPEED:g} m/s",
            "topple_tilt": f"{gait.TOPPLE_TILT_DEG:g}°", "spin_yaw_rate": f"{gait.SPIN_YAW_RATE:g} °/s",
            "spin_turns": f"{gait.SPIN_TURNS_PER_METRE:g}", "slither_duty": f"{100 * gait.SLITHER_DUTY:.0f} %",
            "touchdown_hz": f"{gait.STEP_TOUCHDOWN_HZ:g}", "step_feet": str(gait.STEP_FEET),
            "step_duty": f"{100 * lo:.0f}–{100 * hi:.0f} %", "min_air": min_air}


def control_dt(run: Run) -> float | None:
    """The run's control step (s): its frame skip times the physics step of its scene (best/body.xml); None
    without a readable body.xml."""
    import xml.etree.ElementTree as ET

    try:
        option = ET.parse(run.data.path / "best" / "body.xml").getroot().find("option")
        return int(run.data.cfg.task.frame_skip) * float(option.get("timestep"))
    except (OSError, ET.ParseError, AttributeError, TypeError, ValueError):
        return None


# --------------------------------------------------------------------------- command

def add_results_commands(sub) -> None:
    """Add ``results`` to an argparse subparsers object."""
    add_study_command(
        sub, "results", build_results, default_dir=None, default_out="docs/RESULTS.md",
        help="rebuild docs/RESULTS.md: the seed's experiments reproduced, side by side",
        description="Read the run folders in DIR (the small files that gaitforge collect --population --gait copies) and "
                    "write a Markdown page with its PNG figures beside it: steps per lesson per model and "
                    "actuation mode beside the seed's Table 2, learning curves (mean and spread over seeds), the "
                    "best body of each run with its genome, and measurements for each of the seed's claims.")
