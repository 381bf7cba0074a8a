"""``gaitforge walking-results DIR``: the walking study (docs/WALKING.md), rebuilt from small files.

DIR (``results/walking``) holds one folder per run, with only its small files
(``scripts/collect.sh --dest results/walking --far`` copies them and evaluates each run): run.json, config.yaml,
metrics.csv, lessons.json, best/genome.json, best/history.jsonl, and two ``gaitforge eval``
documents on goals the policy was not trained on, ``eval-near.json`` (15 m within +-30 deg, the
default run's target) and ``eval-far.json`` (the last lesson's distance, at any bearing).  A run
that also keeps ``best/policy.zip`` and ``best/vecnormalize.pkl`` gets a video.

Runs are grouped into arms by ``ga.mutate``: *co-evolution* (mutation on: bodies evolve) and
*default body* (mutation off: every body the default, as the seed's model 4), under the same
budget.  Lessons also pass on deterministic exams (``curriculum.exam_episodes`` > 0, the default); a run
without them is in the arm of that name with *, no exams*.  Every figure on the page is computed from those files
by this module.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError
from . import add_study_command, md_table, pct, spread

ARMS = ("co-evolution", "default body", "co-evolution, no exams", "default body, no exams")
ARM_COLORS = {"co-evolution": "#2ca02c", "default body": "#d62728", "co-evolution, no exams": "#1f77b4",
              "default body, no exams": "#ff7f0e"}
EVALS = {"eval-near.json": "near", "eval-far.json": "far"}
#: Generations at a run's end over which its training arrival rate is averaged.
LAST_GENERATIONS = 10
#: The seed's running total to its lesson 5 (model 3, SPEC 6), quoted beside ours.
SEED_LESSON5_STEPS = 535_000


@dataclass
class StudyRun:
    """One run folder of the study."""

    path: Path
    config: dict[str, Any]
    meta: dict[str, Any]
    rows: list[dict[str, float]]
    lessons: list[dict[str, Any]]
    evals: dict[str, dict[str, Any]]

    @property
    def name(self) -> str:
        return self.path.name

    @property
    def arm(self) -> str:
        ga = self.config.get("search", {}).get("ga") or self.config.get("ga", {})  # (runs before 'search:')
        exams = 0 if self.config.get("curriculum", {}).get("exam_episodes", 0) > 0 else 2
        return ARMS[exams + (0 if ga.get("mutate", True) else 1)]

    @property
    def seed(self) -> int:
        return int(self.config.get("seed", 0))

    @property
    def steps(self) -> int:
        return int(self.rows[-1]["steps"]) if self.rows else 0

    @property
    def n_lessons(self) -> int:
        return len(self.config["curriculum"]["lessons"])

    def entered(self, lesson: int) -> tuple[int, float] | None:
        """(step, wall time in s) at which `lesson` was entered, or None."""
        for les in self.lessons:
            if les["lesson"] == lesson:
                step = int(les["step"])
                wall = next((r["wall_time"] for r in self.rows if r["steps"] >= step), 0.0) if step else 0.0
                return step, float(wall)
        return None

    def last_arrivals(self) -> float | None:
        """Mean goal-reach rate of the last LAST_GENERATIONS generations, if they are in the last lesson."""
        last = self.n_lessons - 1
        tail = [r for r in self.rows[-LAST_GENERATIONS:] if int(r["lesson"]) == last]
        return float(np.mean([r["goal_rate"] for r in tail])) if tail else None

    def genome(self):
        from ..body.genome import Genome

        p = self.path / "best" / "genome.json"
        return Genome.load(p) if p.is_file() else None

    def has_policy(self) -> bool:
        return (self.path / "best" / "policy.zip").is_file()


def _read_json(p: Path) -> Any:
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError) as e:
        raise UserError(f"{p} is unreadable: {e}") from None


def load_study(src: str | Path) -> list[StudyRun]:
    """The run folders in `src` (each with run.json and metrics.csv), sorted by arm, seed and name."""
    from ..run.config import yaml_load

    src = Path(src)
    if not src.is_dir():
        raise UserError(f"{src} is not a directory of run folders")
    runs = []
    for d in sorted(p for p in src.iterdir() if (p / "run.json").is_file()):
        try:
            config = yaml_load((d / "config.yaml").read_text())
            with open(d / "metrics.csv") as f:
                rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
        except (OSError, ValueError) as e:
            raise UserError(f"{d}: unreadable run files: {e}") from None
        lessons = _read_json(d / "lessons.json").get("lessons", []) if (d / "lessons.json").is_file() else []
        evals = {tag: _read_json(d / f) for f, tag in EVALS.items() if (d / f).is_file()}
        runs.append(StudyRun(d, config, _read_json(d / "run.json"), rows, lessons, evals))
    if not runs:
        raise UserError(f"{src} holds no run folders (each needs run.json and metrics.csv)")
    return sorted(runs, key=lambda r: (ARMS.index(r.arm), r.seed, r.name))


# --------------------------------------------------------------------------- formatting

def _k(step: int | float | None) -> str:
    return "–" if step is None else f"{step / 1000:,.0f} k"


def _min(seconds: float | None) -> str:
    return "–" if seconds is None else f"{seconds / 60:.1f} min"





def _eval_cells(ev: dict[str, Any] | None) -> list[str]:
    if not ev:
        return ["–"] * 4
    return [f"{pct(ev['arrivals'])} / {pct(ev['falls'])}",
            "–" if ev["median_time_to_goal_s"] is None else f"{ev['median_time_to_goal_s']:.1f} s",
            f"{ev['torso_height_rel']:.2f}", ev["label"]]


# --------------------------------------------------------------------------- figures

def curves_figure(runs: list[StudyRun], path: Path) -> None:
    """Lesson and goal-reach rate per generation, every run, coloured by arm."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_l, ax_r) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    seen = set()
    for r in runs:
        x = np.array([row["steps"] for row in r.rows]) / 1e6
        c = ARM_COLORS[r.arm]
        lab = r.arm if r.arm not in seen else None
        seen.add(r.arm)
        ax_l.step(x, [row["lesson"] for row in r.rows], where="post", color=c, alpha=0.8, label=lab)
        g = np.array([row["goal_rate"] for row in r.rows])
        k = min(5, len(g))
        smooth = np.convolve(g, np.ones(k) / k, mode="valid")
        ax_r.plot(x[k - 1:], smooth, color=c, alpha=0.8)
    ax_l.set_ylabel("lesson")
    ax_l.set_yticks(range(max(r.n_lessons for r in runs)))
    ax_l.legend(loc="lower right")
    ax_l.grid(alpha=0.3)
    ax_r.set_ylabel("goal-reach rate (5-generation mean)")
    ax_r.set_xlabel("env steps (M)")
    ax_r.set_ylim(-0.02, 1.02)
    ax_r.grid(alpha=0.3)
    fig.suptitle("Walking study: lesson and arrivals per generation, every run")
    fig.tight_layout()
    fig.savefig(path, dpi=100, metadata={"Software": None})
    plt.close(fig)


def best_walker(runs: list[StudyRun]) -> StudyRun | None:
    """The run with a policy whose far-goal evaluation arrives most (then fastest)."""
    with_policy = [r for r in runs if r.has_policy() and r.genome() is not None]
    if not with_policy:
        return None

    def key(r):
        ev = r.evals.get("far") or r.evals.get("near") or {}
        t = ev.get("median_time_to_goal_s")
        return (ev.get("arrivals") or 0.0, -(t if t is not None else math.inf))

    return max(with_policy, key=key)


# --------------------------------------------------------------------------- page

def _verdict(runs: list[StudyRun]) -> str:
    """Does evolution help?  Compared on the last lesson reached and the far-goal arrivals, per seed."""
    by = {a: [r for r in runs if r.arm == a and r.steps == max(x.steps for x in runs if x.arm == a)]
          for a in ARMS[:2] if any(x.arm == a for x in runs)}
    if ARMS[0] not in by or ARMS[1] not in by:
        return "Only one arm has runs, so nothing can be said yet of whether evolution helps."
    if not by[ARMS[0]] or not by[ARMS[1]]:
        return "Only one arm has runs, so nothing can be said yet of whether evolution helps."
    def last(rs):
        return [max(int(r.rows[-1]["lesson"]), 0) for r in rs]
    def far(rs):
        return [r.evals["far"]["arrivals"] for r in rs if "far" in r.evals]
    lc, ld = last(by[ARMS[0]]), last(by[ARMS[1]])
    fc, fd = far(by[ARMS[0]]), far(by[ARMS[1]])
    mc, md = float(np.median(lc)), float(np.median(ld))
    parts = [f"At the end of the budget the co-evolving runs were in lesson {spread(lc, lambda x: f'{x:g}')} and the "
             f"default-body runs in lesson {spread(ld, lambda x: f'{x:g}')} (median (min–max) over "
             f"{len(lc)} and {len(ld)} seeds)"]
    if fc and fd:
        parts.append(f"; on far goals at any bearing they arrived in {spread(fc, pct)} and {spread(fd, pct)} "
                     "of the episodes")
    top = min(lc + ld)  # the furthest lesson every run entered: who entered it sooner?
    sc = [r.entered(top)[0] for r in by[ARMS[0]]]
    sd = [r.entered(top)[0] for r in by[ARMS[1]]]
    if top > 0:
        parts.append(f"; they entered lesson {top} at {spread(sc, _k)} and {spread(sd, _k)} steps")
    better = (mc > md) or (mc == md and fc and fd and np.median(fc) > np.median(fd) + 0.1)
    worse = (mc < md) or (mc == md and fc and fd and np.median(fc) + 0.1 < np.median(fd))
    if better and min(lc) >= max(ld):
        verdict = "**Evolution helped**: every co-evolving seed got at least as far as every default-body seed."
    elif top > 0 and not worse and max(sc) < min(sd):
        verdict = (f"**Evolution helped: it learned faster.** Every co-evolving seed entered lesson {top} before every "
                   f"default-body seed (at {np.median(sc) / np.median(sd):.2f} of the default body's median steps; "
                   f"with {len(sc)} and {len(sd)} seeds, a split this clean arises by chance once in "
                   f"{math.comb(len(sc) + len(sd), len(sc))})")
        if fc and fd and np.median(fd) + 0.1 < np.median(fc):
            verdict += ", and it arrives more often on far goals."
        else:
            verdict += "; once there, both arms' final policies arrive about as often on far goals."
    elif top > 0 and not better and max(sd) < min(sc):
        verdict = (f"**Evolution did not help here: the default body learned faster.** Every default-body seed entered "
                   f"lesson {top} before every co-evolving seed.")
    elif better:
        verdict = "**Evolution helped on the median**, but the seeds overlap."
    elif worse:
        verdict = "**Evolution did not help here**: the default body did better on the median."
    else:
        verdict = "**No difference shown**: the arms are level on these measures."
    return "".join(parts) + ". " + verdict


def build_walking(src: str | Path, out: str | Path = "docs/WALKING.md", *, video: bool = True, log=print) -> Path:
    """Write the walking study's page `out` and its figures (a folder named after it) from `src`."""
    runs = load_study(src)
    out = Path(out)
    if out.suffix.lower() != ".md":
        raise UserError(f"--out must name a Markdown file (.md), got {out}")
    figs = out.parent / out.stem.lower()
    try:
        figs.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UserError(f"cannot write {figs}: {e.strerror or e}") from None
    src = Path(src)
    study = [r for r in runs if r.config.get("total_steps") == max(x.config.get("total_steps") for x in runs)]
    default_runs = [r for r in runs if r not in study]
    n_lessons = max(r.n_lessons for r in runs)

    L = ["# Walking to the goal: co-evolution against the default body\n",
         f"_Generated by `gaitforge walking-results {src.as_posix()} --out {out.as_posix()}` from the small files "
         "of each run (collected and evaluated by `scripts/collect.sh --far`); every figure here is computed "
         "from them. Do not edit by hand._\n"]
    cfg0 = study[0].config if study else runs[0].config
    lessons = cfg0["curriculum"]["lessons"]
    L.append("## The task\n")
    L.append(f"Task `{cfg0['task']['kind']}` (`src/gaitforge/task/walk.py`), actuation `{cfg0['body']['actuation']}` "
             f"(T = {cfg0['body']['torque_multiplier']:g}), population {cfg0['population']}, "
             f"{cfg0['round_steps']:,} steps a generation, GA fitness `{cfg0['fitness']}`. The curriculum moves on "
             f"when {pct(lessons[0]['threshold'])} of the last {cfg0['curriculum']['window']} episodes arrived:\n")
    weights = ", ".join(f"{k} {w:g}" for k, w in cfg0["task"].get("rewards", {}).items())
    if weights:
        L.append(f"Reward weights (`task.rewards`, each term's sign its own): {weights}.\n")
    exam = next((r.config["curriculum"] for r in study if r.config["curriculum"].get("exam_episodes", 0) > 0), None)
    if exam:
        L.append(f"Unless its arm says *no exams*, a lesson also passes when {pct(lessons[0]['threshold'])} of "
                 f"{exam['exam_episodes']} deterministic episodes of the policy arrive (the population's bodies, "
                 f"fresh goals of the lesson: `curriculum.exam_episodes`), taken every {exam['exam_every']} "
                 f"generations once {pct(exam['exam_from'])} of the window arrived: training episodes carry the "
                 "policy's exploration noise.\n")
    L.append(md_table(["lesson", "goal distance", "bearing within", "radius", "time limit"],
                    [[str(i), f"{x['distance']:g} m", f"±{x['angle']:g}°", f"{x['radius']:g} m",
                      f"{x.get('time_limit', 0):g} s"] for i, x in enumerate(lessons)]) + "\n")
    L.append("Evaluations are deterministic episodes of the final policy on the run's best body, on goals drawn "
             "apart from training's (`gaitforge eval`, 30 episodes, seed 0): **near** = 15 m within ±30°, "
             f"**far** = {lessons[-1]['distance']:g} m at any bearing (±180°). *arrive / fall* are shares of "
             "those episodes; *height* is the torso's mean height over its height at reset.\n")

    if default_runs:
        L.append("## The default run (`gaitforge train`)\n")
        rows = []
        for r in default_runs:
            rows.append([f"`{r.name}`", f"{r.steps:,}", _min(r.rows[-1]["wall_time"]), str(int(r.rows[-1]["lesson"])),
                         *_eval_cells(r.evals.get("near"))])
        L.append(md_table(["run", "steps", "training time", "last lesson", "near: arrive / fall", "time to goal",
                         "height", "gait"], rows) + "\n")

    L.append("## Steps and training time to each lesson, per run\n")
    head = ["run", "arm", "seed"] + [f"lesson {i}" for i in range(1, n_lessons)] + \
        ["arrivals, last lesson (training)", "near: arrive / fall", "far: arrive / fall", "far: gait"]
    rows = []
    for r in study:
        cells = [f"`{r.name}`", r.arm, str(r.seed)]
        for i in range(1, n_lessons):
            e = r.entered(i)
            cells.append("–" if e is None else f"{_k(e[0])} ({_min(e[1])})")
        near, far = r.evals.get("near"), r.evals.get("far")
        cells += [pct(r.last_arrivals()), _eval_cells(near)[0], _eval_cells(far)[0], _eval_cells(far)[3]]
        rows.append(cells)
    L.append(md_table(head, rows) + "\n")
    L.append("Each cell: the step at which the lesson was entered (the running total) and the run's own training "
             "time to it (metrics.csv `wall_time`: it depends on the machine and on what else ran beside it). "
             "'–': not reached within the budget.\n")

    L.append("## Median over seeds\n")
    head = ["arm", "seeds"] + [f"lesson {i}" for i in range(1, n_lessons)] + ["far: arrivals"]
    rows = []
    for arm in ARMS:
        rs = [r for r in study if r.arm == arm]
        if not rs:
            continue
        cells = [arm, str(len(rs))]
        for i in range(1, n_lessons):
            e = [r.entered(i) for r in rs]
            got = [x for x in e if x is not None]
            cell = spread([x[0] for x in got], _k)
            if got:
                cell += f", {spread([x[1] for x in got], _min)}"
            cells.append(cell if len(got) == len(rs) else f"{cell} ({len(got)}/{len(rs)} reached)")
        cells.append(spread([r.evals["far"]["arrivals"] for r in rs if "far" in r.evals], pct))
        rows.append(cells)
    L.append(md_table(head, rows) + "\n")
    L.append(f"`median (min–max)` of the entry step, then of the wall time. For scale: the seed's model 3 "
             f"entered its lesson 5 (55 m, ±30°) after {SEED_LESSON5_STEPS:,} steps, with no arrival "
             "measured; its lessons passed on a mean return that a lunge could meet.\n")

    L.append("## Does evolution help?\n")
    L.append(_verdict(study) + "\n")

    curves = figs / "curves.png"
    curves_figure(study, curves)
    L.append(f"![lesson and arrivals per generation]({figs.name}/{curves.name})\n")

    L.append("## What the evolved walkers look like\n")
    from ..body.genome import Genome
    from ..report.build import render_stills
    from ..report.runs import Body
    from ..run.config import RunConfig

    body_cfg = RunConfig.from_dict(cfg0).body_config()
    todo = [(Body(Genome.default(), "default body"), "body_default.png")]
    for r in study:
        g = r.genome()
        if g is not None and r.arm in (ARMS[0], ARMS[2]):
            todo.append((Body(g, r.name), f"body_{r.name}.png"))
    log(f"rendering {len(todo)} bodies ...")
    render_stills(todo, body_cfg, figs, progress=False)
    L.append("All at one camera distance, so sizes compare. Genome scales (x, y = length, z) of the leg sections:\n")
    rows = []
    for body, name in todo:
        s = body.genome.scales
        rows.append([f"![{body.title}]({figs.name}/{name})", body.title] +
                    [" × ".join(f"{v:.2f}" for v in s[k]) for k in (4, 5, 6, 7)])
    L.append(md_table(["render", "body", "front upper leg", "front lower leg", "back upper leg", "back lower leg"],
                    rows) + "\n")

    best = best_walker(runs)
    if best is not None and video:
        L.append("## The best walker\n")
        L.append(_video(best, figs, log) + "\n")
    out.write_text("\n".join(L))
    return out


def _video(run: StudyRun, figs: Path, log) -> str:
    """Record the best walker on one far goal; returns the page's paragraph."""
    from dataclasses import replace

    from ..learn.ppo import load_policy
    from ..report.video import record_episode
    from ..run.config import RunConfig

    cfg = RunConfig.from_dict(run.config)
    last = len(cfg.lesson_list()) - 1
    task = cfg.task_config(last)
    task = replace(task, max_goal_angle=180.0)
    act = load_policy(run.path / "best" / "policy.zip", run.path / "best" / "vecnormalize.pkl")
    path = figs / "best_walker.mp4"
    log(f"recording {run.name} ...")
    res = record_episode(run.genome(), cfg.body_config(), task, act, path, seed=1,
                         label=f"{run.name}: {task.goal_distance:g} m goal", progress=False)
    from ..report.build import _imwrite

    poster = figs / "best_walker.png"
    _imwrite(poster, res.poster)
    ev = run.evals.get("far", {})
    return (f"`{run.name}` ({run.arm}, seed {run.seed}) on a {task.goal_distance:g} m goal at a bearing drawn "
            f"within ±180° (seed 1): {res.describe()}. Its far evaluation: {pct(ev.get('arrivals'))} arrivals, "
            f"{pct(ev.get('falls'))} falls, gait *{ev.get('label', '–')}*.\n\n"
            f"[![the best walker]({figs.name}/{poster.name})]({figs.name}/{path.name}) (click for the video)")


def add_walking_commands(sub) -> None:
    """Add ``walking-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "walking-results", build_walking, default_dir="results/walking", default_out="docs/WALKING.md",
        help="rebuild docs/WALKING.md: co-evolution against the default body",
        description="Read the run folders in DIR (scripts/collect.sh --dest results/walking --far copies their small "
                    "files and evaluations) and write the walking study's Markdown page with its figures: steps and "
                    "time to each lesson, arrivals on held-out goals, renders of the evolved walkers and a video of "
                    "the best.", video="skip the best walker's video")
