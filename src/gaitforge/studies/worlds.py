"""``gaitforge worlds-results DIR``: the worlds page (docs/WORLDS.md), rebuilt from small files.

For every world kind, a render of the default body at its start (the terrain of one seeded
reset).  DIR (``results/worlds``) holds one folder per training run in a world, with its small
files (``scripts/collect.sh --dest results/worlds`` copies them and evaluates the run): run.json, config.yaml,
metrics.csv, lessons.json, best/genome.json and ``eval-near.json`` (``gaitforge
eval``: 30 deterministic goals 15 m away within +-30 deg).  A run that keeps ``best/policy.zip``
and ``best/vecnormalize.pkl`` also gets a video.  Every figure on the page comes from those files.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import yaml

from ..body.plan import known_plans
from ..errors import UserError
from . import add_study_command, md_table, pct
from ..run.config import RunConfig, resolve
from ..run.store import champion_body

#: What each world is, for the page (its parameters come from the config).
ABOUT = {
    "flat": "the seed's floor: a plane",
    "rough": "a heightfield of smooth random bumps, new every episode (seeded)",
    "slope": "the ground rises toward the goal at a set grade",
    "steps": "ledges of a set height toward the goal",
    "water": "a pool between the start and the goal, with MuJoCo's fluid forces",
    "amphibious": "the pool, with land again on the far side where the goal is",
}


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


def _run_row(path: Path) -> tuple[list[str], dict[str, Any]]:
    cfg = yaml.safe_load((path / "config.yaml").read_text())
    rows = list(csv.DictReader(open(path / "metrics.csv")))
    lessons = json.loads((path / "lessons.json").read_text())["lessons"]
    ev = json.loads((path / "eval-near.json").read_text()) if (path / "eval-near.json").exists() else {}
    last = rows[-1] if rows else {}
    med = ev.get("median_time_to_goal_s")
    steps = f"{int(float(last.get('steps', 0))):,} of {int(cfg['total_steps']):,}"
    # the walking task of its day: the retreat term and exams came on 2026-12-18 (docs/DECISIONS.md)
    retreat = cfg["task"].get("rewards", {}).get("retreat", 0) > 0
    exams = cfg["curriculum"].get("exam_episodes", 0) > 0
    task = {(True, True): "today's", (False, True): "today's, no retreat term", (True, False): "today's, no exams",
            (False, False): "before retreat and exams"}[retreat, exams]
    if cfg["task"].get("height_scan"):
        task += ", height scan"
    # best/: the champion of deterministic episodes (run/trainer.py pick_champion), or the fittest body
    best = "fittest"
    champion = champion_body(path)
    if champion is not None:
        best = f"champion ({champion[1]['arrivals']}/{champion[0]['episodes_per_body']})"
    # the lessons' share of a graded world's relief (curriculum.Lesson.relief; before it existed: 1 throughout)
    relief = "-".join(_relief(les) for les in cfg["curriculum"]["lessons"])
    relief = relief if RunConfig.from_dict(cfg).world_model().graded else "–"
    cells = [f"`{path.name}`", cfg["world"]["kind"], cfg["body"].get("plan", "quadruped"), task, relief, steps,
             f"{float(last.get('wall_time', 0)) / 60:.0f} min", str(max(int(x["lesson"]) for x in lessons)), best,
             f"{ev.get('episodes', '–')}", pct(ev.get("arrivals")), pct(ev.get("falls")),
             "–" if med is None else f"{med:.1f} s", str(ev.get("label", "–")),
             "–" if ev.get("torso_height_rel") is None else f"{ev['torso_height_rel']:.2f}"]
    return cells, cfg


def build_worlds(results: str | Path, out: str | Path, video: bool = True, log=print) -> Path:
    from ..body.genome import Genome
    from ..report.video import world_still

    results, out = Path(results), Path(out)
    runs = sorted(p for p in results.iterdir() if (p / "run.json").exists()) if results.is_dir() else []
    if results.exists() and not results.is_dir():
        raise UserError(f"{results} is not a folder of runs")
    figs = out.parent / out.stem.lower()
    figs.mkdir(parents=True, exist_ok=True)
    base = resolve()
    section = base.to_dict()["world"]
    L = ["# Worlds\n",
         "*Written by `gaitforge worlds-results` from the small files in `results/worlds/`; do not edit.*\n",
         "A world is one module of `src/gaitforge/world/` (`--set world.kind=KIND`, its parameters under "
         "`world.KIND.*`, saved in each run's config.yaml). Terrain worlds replace the floor plane with a "
         "heightfield (the geom `floor`, so contact sensors and fall rules read it) rewritten at every reset "
         "from the episode's generator; the body is set down on it at its standing height, and the walking "
         "task's height rule and height observation are measured from the terrain under the torso. "
         "MuJoCo's fluid models (inertia and ellipsoid) have no buoyancy: in `water` and `amphibious` the "
         "body wades along the bottom against drag and added mass.\n",
         "## The worlds\n"]
    rows = []
    for kind, about in ABOUT.items():
        png = figs / f"{kind}.png"
        cfg = resolve(sets=[f"world.kind={kind}"])
        log(f"rendering {kind} ...")
        world_still(Genome.default(), cfg.body_config(), _page_task(cfg), cfg.world_model(), png, seed=0)
        rows.append([f"![{kind}]({figs.name}/{png.name})", f"`{kind}`", about, _params(section, kind)])
    L.append(md_table(["render (default body, seed 0, a lesson-1 goal)", "kind", "what", "default parameters"],
                    rows) + "\n")
    L += _plans_section(figs, log)

    L.append("## Trained worlds and plans\n")
    if not runs:
        L.append("No run in `results/worlds/` yet.\n")
    else:
        trows = []
        for p in runs:
            cells, _ = _run_row(p)
            trows.append(cells)
        head = ["run", "world", "plan", "task", "relief by lesson", "steps", "training time", "last lesson",
                "best body", "eval episodes", "arrivals", "falls", "median time to goal", "gait", "torso height"]
        L.append(md_table(head, trows) + "\n")
        L.append("Task: the walking task as the run was trained: today's (with the `retreat` term and exams), "
                 "today's without one of them, or the one before them. Relief by lesson: each lesson's share of "
                 "the world's relief (`relief` in `curriculum.lessons`; graded worlds only: rough, slope, steps), "
                 "'lo…hi' where each episode draws it in that range (`relief_spread`); the evaluation's always 1. "
                 "Best body: the one evaluated, best/ of the run: the champion of the last generation (the body "
                 "the final policy walks best in deterministic episodes, with its arrivals of those; "
                 "`best/champion.json`) or, for runs trained before champions, its fittest body. "
                 "Steps: those trained, of the run's budget (its config's `total_steps`; "
                 "co-evolution). Eval: `gaitforge eval RUN --episodes 30` "
                 "(the final policy on the best body, deterministic, goals 15 m away within ±30°, in the run's "
                 "world with fresh seeded terrain per episode). Training time is the run's own wall time "
                 "beside other runs on 2 cores.\n")
        configs = [yaml.safe_load((p / "config.yaml").read_text()) for p in runs]
        trained = {c["world"]["kind"] for c in configs} | {c["body"].get("plan", "quadruped") for c in configs}
        rest = [k for k in [*ABOUT, *known_plans()] if k not in trained and k not in ("flat", "quadruped")]
        if rest:
            L.append(f"No training run here yet for: {', '.join(f'`{k}`' for k in rest)} (each passes the same "
                     "checks: feet on the ground and no interpenetration at reset, 1000 stable random "
                     "steps, a render unlike flat; `tests/world/`, `tests/body/test_plans.py`). The quadruped's "
                     "runs on flat ground are in `docs/WALKING.md`.\n")
    notes = results / "NOTES.md"
    if notes.is_file():
        L.append("## What was tried\n")
        L.append(notes.read_text().strip() + "\n")
    if runs:
        if video:
            for p in runs:
                if (p / "best" / "policy.zip").exists():
                    L.append(_video(p, figs, log) + "\n")
    out.write_text("\n".join(L))
    return out


def _plans_section(figs: Path, log) -> list[str]:
    """A render and the sizes of every body plan's default body."""
    from ..body.genome import Genome
    from ..body.plan import get_plan
    from ..report.video import world_still

    rows = []
    for name in known_plans():
        plan = get_plan(name)
        cfg = resolve(sets=[f"body.plan={name}"])
        genome = Genome.default(plan)
        png = figs / f"plan_{name}.png"
        log(f"rendering {name} ...")
        world_still(genome, cfg.body_config(), _page_task(cfg), cfg.world_model(), png, seed=0)
        caps = plan.capsules(genome.scales)
        rest = plan.placement(genome.scales)
        # kg, as MuJoCo's (parts the default genome folds away weigh a gram: left out)
        mass = cfg.body.density * sum(caps[plan.part_section[p]].volume for p in plan.parts if p not in rest.folded)
        height = rest.torso_height
        rows.append([f"![{name}]({figs.name}/{png.name})", f"`{name}`", str(len(plan.parts)),
                     f"{len(plan.sections)} × 3", str(plan.action_size), f"{mass:.0f} kg", f"{height:.2f} m"])
    return ["## The body plans\n",
            "A body plan is one module of `src/gaitforge/body/plans/` (`--set body.plan=NAME`): its parts, genome "
            "sections, constraints and repair; the same GA or CMA-ES searches its genomes and the policy observes "
            "its own genome. Each run trains one plan.\n",
            md_table(["render (default body, flat, seed 0)", "plan", "parts", "genome", "actions", "mass",
                    "root height"], rows) + "\n"]


def _video(path: Path, figs: Path, log) -> str:
    from ..body.genome import Genome
    from ..learn.ppo import load_policy
    from ..report.build import _imwrite
    from ..report.video import record_episode

    cfg = RunConfig.from_dict(yaml.safe_load((path / "config.yaml").read_text()))
    task = _page_task(cfg)
    act = load_policy(path / "best" / "policy.zip", path / "best" / "vecnormalize.pkl")
    genome = Genome.load(path / "best" / "genome.json")
    mp4 = figs / f"{path.name}.mp4"
    log(f"recording {path.name} ...")
    res = record_episode(genome, cfg.body_config(), task, act, mp4, seed=1, world=cfg.world_model(),
                         label=f"{path.name}: {cfg.world.kind}, {task.goal_distance:g} m goal", progress=False)
    poster = figs / f"{path.name}.png"
    _imwrite(poster, res.poster)
    return (f"### `{path.name}`\n\nThe best body on a {task.goal_distance:g} m goal within ±{task.max_goal_angle:g}° "
            f"(seed 1): {res.describe()}.\n\n[![{path.name}]({figs.name}/{poster.name})]({figs.name}/{mp4.name}) "
            "(click for the video)")


def add_worlds_commands(sub) -> None:
    """Add ``worlds-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "worlds-results", build_worlds, default_dir="results/worlds", default_out="docs/WORLDS.md",
        help="rebuild docs/WORLDS.md: a render of every world and body plan, and their trained runs",
        description="Render every world kind and body plan and read the run folders in DIR (scripts/collect.sh "
                    "--dest results/worlds copies their small files and evaluation) into the worlds page: eval "
                    "figures per trained world or plan and a video where the policy is kept.", video="skip the videos")
