"""``gaitforge worlds-results DIR``: the worlds page (docs/WORLDS.md), rebuilt from small files.

For every world kind, a render of the default body at its start (the terrain of one seeded
reset).  DIR (``results/worlds``) holds one folder per training run in a world, with its small
files (``gaitforge collect --eval RUN... --out results/worlds`` copies them and evaluates the run): run.json, config.yaml,
metrics.csv, lessons.json, best/genome.json and ``eval-near.json`` (``gaitforge
eval``: 30 deterministic goals 15 m away within +-30 deg).  A run that keeps ``best/policy.zip``
and ``best/vecnormalize.pkl`` also gets a video.  Every figure on the page comes from those files.

Runs group into *arms* by their folder name less the seed (``rough-s3`` is arm ``rough``, ``rough-ramp25-s1``
``rough-ramp25``, ``rough-s0-3M`` ``rough-3M``).  An arm named after its world, plan or body (no ``-``) is that
one's default and gets a row of medians over its seeds in the main table; every other arm is an experiment on the
default named by its first word, with the config keys it changes read from the two arms' configs.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path
from typing import Any


from ..body.plan import known_plans
from ..errors import UserError
from . import add_study_command, fill, md_table, num, pct, spread
from .configs import config_changes
from ..run.config import RunConfig, resolve
from ..run.store import RunFiles, champion_body

#: The seed of the renders' terrain and goal, and of the videos' episode.
RENDER_SEED, VIDEO_SEED = 0, 1
#: A run walks when it arrives at this share of the held-out goals or more (docs/DECISIONS.md: "≥ 70 %").
WALKS = 0.7
#: The task column of a run trained before the retreat term and exams: left out of its arm's medians.
OLDER_TASK = "before retreat and exams"
#: A run folder's name: its arm, the seed, and what follows the seed (``-3M``: a continuation), part of the arm.
RUN_NAME = re.compile(r"(?P<base>.+?)-s\d+(?P<tail>-.+)?")
#: The width in pixels of the main table's renders and video stills.
THUMB_W = 160


def world_kinds() -> dict[str, Any]:
    """Every world kind's World at its default parameters, each after the world it extends."""
    kinds = [k for k in resolve().to_dict()["world"] if k != "kind"]
    worlds = {k: resolve(sets=[f"world.kind={k}"]).world_model() for k in kinds}
    return dict(sorted(worlds.items(), key=lambda kw: len(type(kw[1]).__mro__)))


def arm_name(run: str) -> str:
    """The arm of a run folder: its name less the seed (``rough-s0-3M`` -> ``rough-3M``; no seed: the name)."""
    m = RUN_NAME.fullmatch(run)
    return run if m is None else m["base"] + (m["tail"] or "")


def _page_task(cfg: RunConfig):
    """The task of the page's renders and videos: lesson 1's goals in the world as configured (relief 1)."""
    return cfg.task_config(1).at_full_relief()


def _relief(lesson: dict) -> str:
    """A saved lesson's relief: '1', or 'lo…hi' where its episodes draw it in a range (relief_spread)."""
    hi = float(lesson.get("relief", 1.0))
    lo = hi - float(lesson.get("relief_spread", 0.0))
    return f"{hi:g}" if lo == hi else f"{lo:g}…{hi:g}"


def _params(section: dict[str, Any], kind: str) -> str:
    p = section.get(kind) or {}
    return ", ".join(f"`{k}` {v:g}" for k, v in p.items()) or "–"


def _task(cfg: dict[str, Any]) -> str:
    """The walking task as the run was trained: with or without the retreat term and the exams, and the scan."""
    retreat = cfg["task"].get("rewards", {}).get("retreat", 0) > 0
    exams = cfg["curriculum"].get("exam_episodes", 0) > 0
    task = {(True, True): "today's", (False, True): "today's, no retreat term", (True, False): "today's, no exams",
            (False, False): OLDER_TASK}[retreat, exams]
    return task + (", height scan" if cfg["task"].get("height_scan") else "")


class Run(RunFiles):
    """One run folder's small files, as the page reads them: ``RunFiles`` with its evaluation."""

    ev: dict[str, Any] | None = None  #: eval-near.json; None where the run was not evaluated

    @classmethod
    def load(cls, path: Path) -> "Run":
        run = cls.read(path)
        run.ev = run.doc("eval-near.json")
        return run

    @property
    def arm(self) -> str:  # the seed's tail kept: rough-s0-3M is arm rough-3M
        return arm_name(self.name)

    @property
    def world(self) -> str:
        return self.config["world"]["kind"]

    @property
    def plan(self) -> str:
        return self.config["body"].get("plan", "quadruped")


def changes(arm: list[Run], default: list[Run]) -> str:
    """What an experiment's arm changes from its default, read from their runs' configs (``config_changes``)."""
    return config_changes([r.config for r in arm], [r.config for r in default])


def counted(runs: list[Run]) -> tuple[list[Run], list[Run]]:
    """(the runs an arm's medians count, those left out: trained under an older task)."""
    return [r for r in runs if _task(r.config) != OLDER_TASK], [r for r in runs if _task(r.config) == OLDER_TASK]


def arm_cells(runs: list[Run]) -> list[str]:
    """An arm's figures over its runs: seeds, how many walk, then median (min–max) of arrivals, falls, speed
    towards the goal, the last lesson entered and the steps it was entered at (runs past lesson 0), and the gait."""
    ev = [r.ev for r in runs if r.ev is not None]
    walk = f"{sum(e['arrivals'] >= WALKS for e in ev)} of {len(ev)}" if ev else "–"
    speed = spread([e.get("speed_to_goal_mps") for e in ev], lambda x: f"{x:.2f}")
    lesson = spread([r.last_lesson for r in runs], lambda x: f"{x:g}")
    entered = spread([float(r.last_lesson_step) for r in runs if r.last_lesson > 0],
                     lambda x: f"{x / 1e6:.2f}")
    labels = Counter(str(e["label"]) for e in ev if e.get("label"))
    gait = "–"
    if labels:
        label, n = labels.most_common(1)[0]
        gait = label if n == len(ev) else f"{label} ({n} of {len(ev)})"
    return [str(len(runs)), walk, spread([e["arrivals"] for e in ev]), spread([e["falls"] for e in ev]), speed,
            lesson, entered, gait]


ARM_HEAD = ["seeds", f"walk (≥ {100 * WALKS:.0f} % arrivals)", "arrivals", "falls", "speed towards the goal (m/s)",
            "last lesson", "entered at (M steps)", "gait"]


def _run_row(run: Run) -> list[str]:
    """One trained run's row: its world, plan, task, training and evaluation."""
    path, cfg, ev = run.path, run.config, run.ev or {}
    last = run.metrics[-1] if run.metrics else {}
    med = ev.get("median_time_to_goal_s")
    steps = f"{int(float(last.get('steps', 0))):,} of {int(cfg['total_steps']):,}"
    # best/: the champion of deterministic episodes (run/trainer.py pick_champion), or the fittest body
    best = "fittest"
    champion = champion_body(path)
    if champion is not None:
        best = f"champion ({champion[1]['arrivals']}/{champion[0]['episodes_per_body']})"
    # the lessons' share of a graded world's relief (curriculum.Lesson.relief; before it existed: 1 throughout)
    relief = "-".join(_relief(les) for les in cfg["curriculum"]["lessons"])
    relief = relief if RunConfig.from_dict(cfg).world_model().graded else "–"
    cells = [f"`{path.name}`", cfg["world"]["kind"], cfg["body"].get("plan", "quadruped"), _task(cfg), relief, steps,
             f"{float(last.get('wall_time', 0)) / 60:.0f} min", str(run.last_lesson), best,
             f"{ev.get('episodes', '–')}", pct(ev.get("arrivals")), pct(ev.get("falls")),
             "–" if med is None else f"{med:.1f} s", str(ev.get("label", "–")),
             "–" if ev.get("torso_height_rel") is None else f"{ev['torso_height_rel']:.2f}"]
    return cells


def build_worlds(results: str | Path, out: str | Path, video: bool = True, log=print) -> Path:
    """Write the page `out` and its figures (a folder beside it) from the run folders in `results`.  The videos
    already beside the page (and their outcomes) stay on it; with `video`, ``to_film``'s runs are filmed too."""
    results, out = Path(results), Path(out)
    runs = sorted(p for p in results.iterdir() if (p / "run.json").exists()) if results.is_dir() else []
    if results.exists() and not results.is_dir():
        raise UserError(f"{results} is not a folder of runs")
    figs = out.parent / out.stem.lower()
    figs.mkdir(parents=True, exist_ok=True)
    worlds = world_kinds()
    blocks = [fill("worlds", "worlds", table=_worlds_table(worlds, figs, log)), _plans_section(figs, log)]
    loaded = [Run.load(p) for p in runs]
    kept = [r for r in loaded if (r.path / "best" / "policy.zip").exists()]
    before = {r.name: _kept_video(r.path, figs) for r in kept}
    film = to_film(list(before), {name for name, block in before.items() if block}) if video else set()
    videos = [_video(r, figs, log) if r.name in film else before[r.name] for r in kept]
    blocks += summary_blocks(loaded, worlds, figs)
    notes = results / "NOTES.md"
    if notes.is_file():
        blocks.append(fill("worlds", "notes", notes=notes.read_text().strip()))
    if any(videos):
        blocks += [fill("worlds", "videos"), *(v for v in videos if v)]
    if runs:
        blocks.append(_every_run(loaded, worlds))
    out.write_text("\n".join(blocks))
    return out


def _worlds_table(worlds: dict[str, Any], figs: Path, log) -> str:
    """A render of the default body in every world, with what the world is and its default parameters."""
    from ..body.genome import Genome
    from ..media.video import world_still

    section = resolve().to_dict()["world"]
    rows = []
    for kind, world in worlds.items():
        png = figs / f"{kind}.png"
        cfg = resolve(sets=[f"world.kind={kind}"])
        log(f"rendering {kind} ...")
        world_still(Genome.default(), cfg.body_config(), _page_task(cfg), world, png, seed=RENDER_SEED)
        rows.append([f"![{kind}]({figs.name}/{png.name})", f"`{kind}`", world.about, _params(section, kind)])
    return md_table([f"render (default body, seed {RENDER_SEED}, a lesson-1 goal)", "kind", "what",
                     "default parameters"], rows)


def _thumb(figs: Path, png: str, alt: str, href: str | None = None) -> str:
    img = f'<img src="{figs.name}/{png}" width="{THUMB_W}" alt="{alt}">'
    return img if href is None else f'<a href="{figs.name}/{href}">{img}</a>'


def _arm_media(runs: list[Run], figs: Path) -> list[str]:
    """An arm's render (its world's, or on flat ground its plan's) and the still of its first filmed run, linked
    to the video ('–' where none of its runs has one)."""
    world, plan = runs[0].world, runs[0].plan
    render = f"{world}.png" if world != "flat" else f"plan_{plan}.png"
    filmed = [r.name for r in runs if (figs / f"{r.name}.mp4").is_file() and (figs / f"{r.name}.png").is_file()]
    still = _thumb(figs, f"{filmed[0]}.png", filmed[0], f"{filmed[0]}.mp4") + f"<br>`{filmed[0]}`" if filmed else "–"
    return [_thumb(figs, render, world if world != "flat" else plan) if (figs / render).is_file() else "–", still]


def _by_arm(runs: list[Run], worlds: dict[str, Any]) -> dict[str, list[Run]]:
    """The runs by arm, the arms in the page's order: the quadruped's first, then plan, world and name."""
    plans = list(known_plans())
    order = {w: i for i, w in enumerate(worlds)}
    arms: dict[str, list[Run]] = {}
    for r in sorted(runs, key=lambda r: (r.plan != "quadruped", plans.index(r.plan) if r.plan in plans else len(plans),
                                          order.get(r.world, len(order)), r.arm, r.name)):
        arms.setdefault(r.arm, []).append(r)
    return arms


def summary_blocks(runs: list[Run], worlds: dict[str, Any], figs: Path) -> list[str]:
    """The main table (a row of medians per default arm: world, plan or body), the runs it leaves out, the
    experiments (a row per other arm, with what it changes from its default) and the worlds and plans no run has
    trained in."""
    if not runs:
        return [fill("worlds", "no_runs")]
    arms = _by_arm(runs, worlds)
    defaults = {a: rs for a, rs in arms.items() if "-" not in a}
    rows, dropped = [], []
    for arm, rs in defaults.items():
        kept, left = counted(rs)
        dropped += left
        rows.append([f"**`{arm}`**", rs[0].world, rs[0].plan, *_arm_media(rs, figs), *arm_cells(kept)])
    left_out = (f"Left out of the medians (trained under an older task, {OLDER_TASK}; they count again when seeds "
                f"under today's task are added): {', '.join(f'`{r.name}`' for r in dropped)}." if dropped
                else "Every run of these arms counts.")
    near = next((r.ev for r in runs if r.ev is not None), {})
    blocks = [fill("worlds", "trained", left_out=left_out, walks=f"{100 * WALKS:.0f} %",
                   table=md_table(["arm", "world", "plan", "render", "video", *ARM_HEAD], rows),
                   eval_episodes=near.get("episodes", "–"), eval_distance=num(near.get("goal_distance_m")),
                   eval_angle=num(near.get("goal_angle_deg")))]
    experiments = _experiments(arms, defaults)
    if experiments:
        blocks.append(fill("worlds", "experiments", table=experiments))
    trained = {r.world for r in runs} | {r.plan for r in runs}
    rest = [k for k in [*worlds, *known_plans()] if k not in trained and k not in ("flat", "quadruped")]
    if rest:
        blocks.append(fill("worlds", "untrained", kinds=", ".join(f"`{k}`" for k in rest)))
    return blocks


def _experiments(arms: dict[str, list[Run]], defaults: dict[str, list[Run]]) -> str:
    """The experiments' table, each default that has one first as the reference, then its arms; '' for none."""
    rows = []
    for base, rs in defaults.items():
        others = [(a, o) for a, o in arms.items() if a != base and a.split("-")[0] == base]
        if not others:
            continue
        base_kept = counted(rs)[0]
        rows.append([f"**`{base}`**", "the default", *arm_cells(base_kept)])
        rows += [[f"`{a}`", changes(counted(o)[0], base_kept), *arm_cells(counted(o)[0])] for a, o in others]
    orphans = [a for a in arms if "-" in a and a.split("-")[0] not in defaults]
    rows += [[f"`{a}`", "– (no default arm)", *arm_cells(counted(arms[a])[0])] for a in orphans]
    return md_table(["arm", "what it changes (config)", *ARM_HEAD], rows) if rows else ""


def _every_run(runs: list[Run], worlds: dict[str, Any]) -> str:
    """The appendix: every run's row, and how to read its columns."""
    head = ["run", "world", "plan", "task", "relief by lesson", "steps", "training time", "last lesson",
            "best body", "eval episodes", "arrivals", "falls", "median time to goal", "gait", "torso height"]
    return fill("worlds", "every_run", table=md_table(head, [_run_row(p) for p in runs]),
                graded=", ".join(k for k, w in worlds.items() if w.graded))


def _plans_section(figs: Path, log) -> list[str]:
    """A render and the sizes of every body plan's default body."""
    from ..body.genome import Genome
    from ..body.plan import get_plan
    from ..media.video import world_still

    rows = []
    for name in known_plans():
        plan = get_plan(name)
        cfg = resolve(sets=[f"body.plan={name}"])
        genome = Genome.default(plan)
        png = figs / f"plan_{name}.png"
        log(f"rendering {name} ...")
        world_still(genome, cfg.body_config(), _page_task(cfg), cfg.world_model(), png, seed=RENDER_SEED)
        caps = plan.capsules(genome.scales)
        rest = plan.placement(genome.scales)
        # kg, as MuJoCo's (parts the default genome folds away weigh a gram: left out)
        mass = cfg.body.density * sum(caps[plan.part_section[p]].volume for p in plan.parts if p not in rest.folded)
        height = rest.torso_height
        rows.append([f"![{name}]({figs.name}/{png.name})", f"`{name}`", str(len(plan.parts)),
                     f"{len(plan.sections)} × 3", str(plan.action_size), f"{mass:.0f} kg", f"{height:.2f} m"])
    return fill("worlds", "plans", table=md_table([f"render (default body, flat, seed {RENDER_SEED})", "plan",
                                                    "parts", "genome", "actions", "mass", "root height"], rows))


def to_film(runs: list[str], filmed: set[str]) -> set[str]:
    """The runs to film: the first (by name) of each default arm (world, plan or body) none of whose runs has a
    video yet.  A video beside the page stays as it is: filming it again would only re-encode the same episode."""
    arms_filmed = {arm_name(r) for r in filmed}
    first: dict[str, str] = {}
    for r in sorted(runs):
        first.setdefault(arm_name(r), r)
    return {r for arm, r in first.items() if "-" not in arm and arm not in arms_filmed}


def _video_block(run: str, figs: Path, film: dict[str, Any]) -> str:
    """A filmed run's block: its episode (from the film's sidecar, ``<run>.json`` beside the video) and the still
    linked to the video."""
    outcome = (f"The best body on a {film['distance']:g} m goal within ±{film['angle']:g}° (seed {film['seed']}): "
               f"{film['outcome']}." if film else "The best body on a lesson-1 goal.")
    return fill("worlds", "video", run=run, outcome=outcome, figs=figs.name, poster=f"{run}.png", video=f"{run}.mp4")


def _kept_video(path: Path, figs: Path) -> str:
    """The block of a video filmed before (``--no-video``), '' where there is none."""
    if not ((figs / f"{path.name}.mp4").is_file() and (figs / f"{path.name}.png").is_file()):
        return ""
    side = figs / f"{path.name}.json"
    return _video_block(path.name, figs, json.loads(side.read_text()) if side.is_file() else {})


def _video(run: Run, figs: Path, log) -> str:
    from ..body.genome import Genome
    from ..learn.policy import load_policy
    from ..render import write_image as _imwrite
    from ..media.video import record_episode

    path, cfg = run.path, RunConfig.from_dict(run.config)
    task = _page_task(cfg)
    act = load_policy(path / "best" / "policy.zip", path / "best" / "vecnormalize.pkl")
    genome = Genome.load(path / "best" / "genome.json")
    mp4 = figs / f"{path.name}.mp4"
    log(f"recording {path.name} ...")
    res = record_episode(genome, cfg.body_config(), task, act, mp4, seed=VIDEO_SEED, world=cfg.world_model(),
                         label=f"{path.name}: {cfg.world.kind}, {task.goal_distance:g} m goal", progress=False)
    _imwrite(figs / f"{path.name}.png", res.poster)
    film = {"distance": task.goal_distance, "angle": task.max_goal_angle, "seed": VIDEO_SEED,
            "outcome": res.describe()}
    (figs / f"{path.name}.json").write_text(json.dumps(film, indent=2) + "\n")
    return _video_block(path.name, figs, film)


def add_worlds_commands(sub) -> None:
    """Add ``worlds-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "worlds-results", build_worlds, default_dir="results/worlds", default_out="docs/WORLDS.md",
        help="rebuild docs/WORLDS.md: a render of every world and body plan, and their trained runs",
        description="Render every world kind and body plan and read the run folders in DIR (gaitforge collect --eval "
                    "--dest results/worlds copies their small files and evaluation) into the worlds page: a row of "
                    "medians over seeds per world or plan, the experiments beside their defaults, every run, and its "
                    "videos: those already beside the page, and one of the first run of each world or plan that has "
                    "none.",
        video="film no episode: keep the videos already beside the page, with their outcomes")
