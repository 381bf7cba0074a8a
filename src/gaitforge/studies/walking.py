"""``gaitforge walking-results DIR``: the walking study (docs/WALKING.md), rebuilt from small files.

DIR (``results/walking``) holds one folder per run, with only its small files
(``gaitforge collect --far RUN... --out results/walking`` copies them and evaluates each run): run.json, config.yaml,
metrics.csv, lessons.json, best/genome.json, best/history.jsonl, and two ``gaitforge eval``
documents on goals the policy was not trained on, ``eval-near.json`` (15 m within +-30 deg, the
default run's target) and ``eval-far.json`` (the last lesson's distance, at any bearing).  A run
that also keeps ``best/policy.zip`` and ``best/vecnormalize.pkl`` gets a video.  ``eval-far100.json``,
``eval-course10.json`` and ``eval-default.json``, where a run has them (``BEYOND``), fill a table of its
judgements beyond the lessons: goals 100 m away, 10-goal courses, the default body.

Runs are grouped into arms by ``ga.mutate``: *co-evolution* (mutation on: bodies evolve) and
*default body* (mutation off: every body the default, as the seed's model 4), under the same
budget.  Lessons also pass on deterministic exams (``curriculum.exam_episodes`` > 0, the default); a run
without them is in the arm of that name with *, no exams*.  Every figure on the page is computed from those files
by this module.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError
from ..run.store import RunFiles, study_arm
from . import add_study_command, fill, md_table, num, pct, spread
from .configs import bodies_of, config_changes

ARMS = ("co-evolution", "default body", "co-evolution, no exams", "default body, no exams")
ARM_COLORS = {"co-evolution": "#2ca02c", "default body": "#d62728", "co-evolution, no exams": "#1f77b4",
              "default body, no exams": "#ff7f0e"}
EVALS = {"eval-near.json": "near", "eval-far.json": "far"}
#: Optional judgements beyond the lessons, a table of their own: file -> (tag, the ``gaitforge eval RUN`` arguments
#: that write it)
BEYOND = {"eval-far100.json": ("far100", "--goal-distance 100 --goal-angle 180 --episodes 10 --seed 103"),
          "eval-course10.json": ("course10", "--course 10 --episodes 10 --seed 104"),
          "eval-default.json": ("default", "--body default --episodes 20 --seed 102")}
#: The main command's marks (issue 32): near goals, 100 m goals, courses and the default body each arrive at
#: least MARK, and the near goals fall at most MAX_FALLS, stepping.
MARK, MAX_FALLS = 0.8, 0.1
#: Generations at a run's end over which its training arrival rate is averaged.
LAST_GENERATIONS = 10
#: The episode seed of the best walker's video.
VIDEO_SEED = 1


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


def load_study(src: str | Path) -> list[StudyRun]:
    """The run folders in `src` (each with run.json and metrics.csv), sorted by arm, seed and name."""
    src = Path(src)
    if not src.is_dir():
        raise UserError(f"{src} is not a directory of run folders")
    runs = []
    for d in sorted(p for p in src.iterdir() if (p / "run.json").is_file()):
        f = RunFiles.read(d)
        tags = {**EVALS, **{name: tag for name, (tag, _) in BEYOND.items()}}
        evals = {tag: f.doc(name) for name, tag in tags.items() if (d / name).is_file()}
        runs.append(StudyRun(d, f.config, f.meta, f.metrics, f.lessons, evals))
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
    study = [r for r in runs if r.config.get("total_steps") == max(x.config.get("total_steps") for x in runs)]
    default_runs = [r for r in runs if r not in study]
    cfg0 = study[0].config if study else runs[0].config
    blocks = _task_blocks(Path(src), out, cfg0, study)
    if default_runs:
        blocks.append(fill("walking", "default_run", table=_default_run_table(default_runs),
                           arms=_default_arms_table(default_runs)))
    curves = figs / "curves.png"
    curves_figure(study, curves)
    blocks.append(fill("walking", "study", per_run=_per_run_table(study, max(r.n_lessons for r in runs)),
                       medians=_median_table(study, max(r.n_lessons for r in runs)), verdict=_verdict(study),
                       figs=figs.name, curves=curves.name, walkers=_walkers(study, cfg0, figs, log),
                       **_seed_scale()))
    beyond = [r for r in runs if any(tag in r.evals for tag, _ in BEYOND.values())]
    if beyond:
        blocks.append(fill("walking", "beyond", table=_beyond_table(beyond), commands=md_table(
            ["file", "`gaitforge eval RUN ...`"], [[f"`{n}`", f"`{args} --json RUN/{n}`"]
                                                  for n, (_, args) in BEYOND.items()])))
    best = best_walker(runs)
    if best is not None and video:
        blocks.append(_video(best, figs, log))
    out.write_text("\n".join(blocks))
    return out


def _task_blocks(src: Path, out: Path, cfg0: dict[str, Any], study: list[StudyRun]) -> list[str]:
    """The page's opening: the task, its curriculum and how the runs were evaluated."""
    lessons = cfg0["curriculum"]["lessons"]
    threshold = pct(lessons[0]["threshold"])
    blocks = [fill("walking", "task", src=src.as_posix(), out=out.as_posix(), kind=cfg0["task"]["kind"],
                   actuation=cfg0["body"]["actuation"], torque=f"{cfg0['body']['torque_multiplier']:g}",
                   population=cfg0["population"], round_steps=f"{cfg0['round_steps']:,}", fitness=cfg0["fitness"],
                   threshold=threshold, window=cfg0["curriculum"]["window"])]
    weights = ", ".join(f"{k} {w:g}" for k, w in cfg0["task"].get("rewards", {}).items())
    if weights:
        blocks.append(fill("walking", "weights", weights=weights))
    exam = next((r.config["curriculum"] for r in study if r.config["curriculum"].get("exam_episodes", 0) > 0), None)
    if exam:
        blocks.append(fill("walking", "exams", threshold=threshold, exam_episodes=exam["exam_episodes"],
                           exam_every=exam["exam_every"], exam_from=pct(exam["exam_from"])))
    near, far = (next((r.evals[tag] for r in study if tag in r.evals), {}) for tag in ("near", "far"))
    table = md_table(["lesson", "goal distance", "bearing within", "radius", "time limit"],
                     [[str(i), f"{x['distance']:g} m", f"±{x['angle']:g}°", f"{x['radius']:g} m",
                       f"{x.get('time_limit', 0):g} s"] for i, x in enumerate(lessons)])
    blocks.append(fill("walking", "lessons", lessons=table, eval_episodes=near.get("episodes", "–"),
                       eval_seed=near.get("seed", "–"), near_distance=num(near.get("goal_distance_m")),
                       near_angle=num(near.get("goal_angle_deg")), far_distance=f"{lessons[-1]['distance']:g}",
                       far_angle=num(far.get("goal_angle_deg"))))
    return blocks


def _seed_scale() -> dict[str, str]:
    """The seed's model 3: its last lesson and the step it entered it (its Table 2), the study's yardstick."""
    from ..run.config import resolve
    from .seed_reproduction import seed_entered

    cfg = resolve("seed-model3")
    last = len(cfg.lesson_list()) - 1
    les = cfg.lesson_list()[last]
    return {"seed_lesson": str(last), "seed_distance": f"{les.distance:g}", "seed_angle": f"{les.angle:g}",
            "seed_steps": f"{seed_entered('seed-model3', int(cfg.curriculum.start_lesson))[last]:,}"}


def _default_run_table(default_runs: list[StudyRun]) -> str:
    from ..run.config import resolve

    base = [resolve("walk-v3").to_dict()]  # a preset kept bit for bit: one yardstick for every row
    rows = [[f"`{r.name}`", bodies_of(r.config), config_changes([r.config], base), f"{r.steps:,}",
             _min(r.rows[-1]["wall_time"]), str(int(r.rows[-1]["lesson"])), *_eval_cells(r.evals.get("near"))]
            for r in default_runs]
    return md_table(["run", "bodies a generation", "set otherwise than `walk-v3`", "steps", "training time",
                     "last lesson", "near: arrive / fall", "time to goal", "height", "gait"], rows)


def _default_arms_table(default_runs: list[StudyRun]) -> str:
    """Per arm of default runs (a run's name without its ``-sN``): median (min–max) over its seeds of what the
    main command must show: near arrivals, goals 100 m away, courses and the default body."""
    arms: dict[str, list[StudyRun]] = {}
    for r in default_runs:
        arms.setdefault(study_arm(r.name), []).append(r)

    def med(rs: list[StudyRun], tag: str, key: str) -> str:
        return spread([r.evals[tag][key] for r in rs if tag in r.evals])

    def marks(r: StudyRun) -> bool:
        e = r.evals
        return all(t in e for t in ("near", "far100", "course10", "default")) and e["near"]["arrivals"] >= MARK \
            and e["near"]["falls"] <= MAX_FALLS and e["near"].get("label") == "steps" \
            and min(e["far100"]["arrivals"], e["course10"]["courses_completed"], e["default"]["arrivals"]) >= MARK

    rows = [[f"`{arm}`", str(len(rs)), med(rs, "near", "arrivals"), med(rs, "far100", "arrivals"),
             med(rs, "course10", "courses_completed"), med(rs, "default", "arrivals"),
             f"{sum(r.evals['default']['arrivals'] >= MARK for r in rs if 'default' in r.evals)} of "
             f"{sum('default' in r.evals for r in rs)}", f"{sum(map(marks, rs))} of {len(rs)}"]
            for arm, rs in sorted(arms.items())]
    return md_table(["arm", "seeds", "near: arrivals", "100 m at any bearing", "10-goal courses completed",
                     "the default body: arrivals", f"seeds whose default body arrives >= {pct(MARK)}",
                     "seeds that meet every mark"], rows)


def _per_run_table(study: list[StudyRun], n_lessons: int) -> str:
    """Per run: the step and wall time it entered each lesson, its arrivals in training and in evaluation."""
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
    return md_table(head, rows)


def _beyond_table(runs: list[StudyRun]) -> str:
    """Per run judged beyond its lessons: goals 100 m away, 10-goal courses, the default body."""
    rows = []
    for r in runs:
        course = r.evals.get("course10")
        rows.append([f"`{r.name}`", r.arm, bodies_of(r.config), _eval_cells(r.evals.get("far100"))[0],
                     "–" if not course else f"{pct(course['courses_completed'])} "
                                            f"({course['waypoints_reached_mean']:.1f} goals)",
                     _eval_cells(r.evals.get("default"))[0]])
    return md_table(["run", "arm", "bodies a generation", "100 m at any bearing: arrive / fall",
                     "10-goal courses completed (goals a course)",
                     "the default body: arrive / fall"], rows)


def _median_table(study: list[StudyRun], n_lessons: int) -> str:
    """Per arm: median (min–max) over seeds of the step and wall time to each lesson, and far arrivals."""
    head = ["arm", "seeds"] + [f"lesson {i}" for i in range(1, n_lessons)] + ["far: arrivals"]
    rows = []
    for arm in ARMS:
        rs = [r for r in study if r.arm == arm]
        if not rs:
            continue
        cells = [arm, str(len(rs))]
        for i in range(1, n_lessons):
            got = [x for x in (r.entered(i) for r in rs) if x is not None]
            cell = spread([x[0] for x in got], _k)
            if got:
                cell += f", {spread([x[1] for x in got], _min)}"
            cells.append(cell if len(got) == len(rs) else f"{cell} ({len(got)}/{len(rs)} reached)")
        cells.append(spread([r.evals["far"]["arrivals"] for r in rs if "far" in r.evals], pct))
        rows.append(cells)
    return md_table(head, rows)


def _walkers(study: list[StudyRun], cfg0: dict[str, Any], figs: Path, log) -> str:
    """Render the default body and each co-evolved best body; the table of renders and leg scales."""
    from ..body.genome import Genome
    from ..media.stills import render_stills
    from ..run.store import Body
    from ..run.config import RunConfig

    todo = [(Body(Genome.default(), "default body"), "body_default.png")]
    for r in study:
        g = r.genome()
        if g is not None and r.arm in (ARMS[0], ARMS[2]):
            todo.append((Body(g, r.name), f"body_{r.name}.png"))
    log(f"rendering {len(todo)} bodies ...")
    render_stills(todo, RunConfig.from_dict(cfg0).body_config(), figs, progress=False)
    rows = []
    for body, name in todo:
        s = body.genome.scales
        rows.append([f"![{body.title}]({figs.name}/{name})", body.title] +
                    [" × ".join(f"{v:.2f}" for v in s[k]) for k in (4, 5, 6, 7)])
    return md_table(["render", "body", "front upper leg", "front lower leg", "back upper leg", "back lower leg"],
                    rows)


def _video(run: StudyRun, figs: Path, log) -> str:
    """Record the best walker on one far goal (any bearing); returns the page's section."""
    from dataclasses import replace

    from ..learn.policy import load_policy
    from ..render import write_image as _imwrite
    from ..media.video import record_episode
    from ..run.config import RunConfig

    cfg = RunConfig.from_dict(run.config)
    task = replace(cfg.task_config(len(cfg.lesson_list()) - 1), max_goal_angle=180.0)
    act = load_policy(run.path / "best" / "policy.zip", run.path / "best" / "vecnormalize.pkl")
    path, poster = figs / "best_walker.mp4", figs / "best_walker.png"
    log(f"recording {run.name} ...")
    res = record_episode(run.genome(), cfg.body_config(), task, act, path, seed=VIDEO_SEED,
                         label=f"{run.name}: {task.goal_distance:g} m goal", progress=False)
    _imwrite(poster, res.poster)
    ev = run.evals.get("far", {})
    return fill("walking", "best_walker", run=run.name, arm=run.arm, seed=run.seed,
                distance=f"{task.goal_distance:g}", angle=f"{task.max_goal_angle:g}", video_seed=VIDEO_SEED,
                outcome=res.describe(), arrivals=pct(ev.get("arrivals")), falls=pct(ev.get("falls")),
                label=ev.get("label", "–"), figs=figs.name, poster=poster.name, video=path.name)


def add_walking_commands(sub) -> None:
    """Add ``walking-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "walking-results", build_walking, default_dir="results/walking", default_out="docs/WALKING.md",
        help="rebuild docs/WALKING.md: co-evolution against the default body",
        description="Read the run folders in DIR (gaitforge collect --far RUN... --out results/walking copies their small "
                    "files and evaluations) and write the walking study's Markdown page with its figures: steps and "
                    "time to each lesson, arrivals on held-out goals, renders of the evolved walkers and a video of "
                    "the best.", video="skip the best walker's video")
