"""``gaitforge worlds-results DIR``: the worlds page (docs/WORLDS.md), rebuilt from small files.

For every world kind, a render of the default body at its start (the terrain of one seeded
reset).  DIR (``results/worlds``) holds one folder per training run in a world, with its small
files (``gaitforge collect --eval RUN... --out results/worlds`` copies them and evaluates the run): run.json, config.yaml,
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
from . import add_study_command, fill, md_table, num, pct
from ..run.config import RunConfig, resolve
from ..run.store import champion_body

#: The seed of the renders' terrain and goal, and of the videos' episode.
RENDER_SEED, VIDEO_SEED = 0, 1


def world_kinds() -> dict[str, Any]:
    """Every world kind's World at its default parameters, each after the world it extends."""
    kinds = [k for k in resolve().to_dict()["world"] if k != "kind"]
    worlds = {k: resolve(sets=[f"world.kind={k}"]).world_model() for k in kinds}
    return dict(sorted(worlds.items(), key=lambda kw: len(type(kw[1]).__mro__)))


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


def _run_row(path: Path) -> list[str]:
    """One trained run's row: its world, plan, task, training and evaluation."""
    cfg = yaml.safe_load((path / "config.yaml").read_text())
    rows = list(csv.DictReader(open(path / "metrics.csv")))
    lessons = json.loads((path / "lessons.json").read_text())["lessons"]
    ev = json.loads((path / "eval-near.json").read_text()) if (path / "eval-near.json").exists() else {}
    last = rows[-1] if rows else {}
    med = ev.get("median_time_to_goal_s")
    steps = f"{int(float(last.get('steps', 0))):,} of {int(cfg['total_steps']):,}"
    # the walking task as the run was trained: with or without the retreat term and the exams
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
    return cells


def build_worlds(results: str | Path, out: str | Path, video: bool = True, log=print) -> Path:
    results, out = Path(results), Path(out)
    runs = sorted(p for p in results.iterdir() if (p / "run.json").exists()) if results.is_dir() else []
    if results.exists() and not results.is_dir():
        raise UserError(f"{results} is not a folder of runs")
    figs = out.parent / out.stem.lower()
    figs.mkdir(parents=True, exist_ok=True)
    worlds = world_kinds()
    blocks = [fill("worlds", "worlds", table=_worlds_table(worlds, figs, log)), _plans_section(figs, log)]
    blocks += _trained_blocks(runs, worlds)
    notes = results / "NOTES.md"
    if notes.is_file():
        blocks.append(fill("worlds", "notes", notes=notes.read_text().strip()))
    if video:
        blocks += [_video(p, figs, log) for p in runs if (p / "best" / "policy.zip").exists()]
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


def _trained_blocks(runs: list[Path], worlds: dict[str, Any]) -> list[str]:
    """The table of trained runs and how to read it, and the worlds and plans no run has trained in."""
    if not runs:
        return [fill("worlds", "no_runs")]
    head = ["run", "world", "plan", "task", "relief by lesson", "steps", "training time", "last lesson",
            "best body", "eval episodes", "arrivals", "falls", "median time to goal", "gait", "torso height"]
    near = next((json.loads((p / "eval-near.json").read_text()) for p in runs if (p / "eval-near.json").exists()),
                {})
    blocks = [fill("worlds", "trained", table=md_table(head, [_run_row(p) for p in runs]),
                   graded=", ".join(k for k, w in worlds.items() if w.graded),
                   eval_episodes=near.get("episodes", "–"), eval_distance=num(near.get("goal_distance_m")),
                   eval_angle=num(near.get("goal_angle_deg")))]
    configs = [yaml.safe_load((p / "config.yaml").read_text()) for p in runs]
    trained = {c["world"]["kind"] for c in configs} | {c["body"].get("plan", "quadruped") for c in configs}
    rest = [k for k in [*worlds, *known_plans()] if k not in trained and k not in ("flat", "quadruped")]
    if rest:
        blocks.append(fill("worlds", "untrained", kinds=", ".join(f"`{k}`" for k in rest)))
    return blocks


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


def _video(path: Path, figs: Path, log) -> str:
    from ..body.genome import Genome
    from ..learn.policy import load_policy
    from ..render import write_image as _imwrite
    from ..media.video import record_episode

    cfg = RunConfig.from_dict(yaml.safe_load((path / "config.yaml").read_text()))
    task = _page_task(cfg)
    act = load_policy(path / "best" / "policy.zip", path / "best" / "vecnormalize.pkl")
    genome = Genome.load(path / "best" / "genome.json")
    mp4 = figs / f"{path.name}.mp4"
    log(f"recording {path.name} ...")
    res = record_episode(genome, cfg.body_config(), task, act, mp4, seed=VIDEO_SEED, world=cfg.world_model(),
                         label=f"{path.name}: {cfg.world.kind}, {task.goal_distance:g} m goal", progress=False)
    poster = figs / f"{path.name}.png"
    _imwrite(poster, res.poster)
    return fill("worlds", "video", run=path.name, distance=f"{task.goal_distance:g}",
                angle=f"{task.max_goal_angle:g}", seed=VIDEO_SEED, outcome=res.describe(), figs=figs.name,
                poster=poster.name, video=mp4.name)


def add_worlds_commands(sub) -> None:
    """Add ``worlds-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "worlds-results", build_worlds, default_dir="results/worlds", default_out="docs/WORLDS.md",
        help="rebuild docs/WORLDS.md: a render of every world and body plan, and their trained runs",
        description="Render every world kind and body plan and read the run folders in DIR (gaitforge collect --eval "
                    "--dest results/worlds copies their small files and evaluation) into the worlds page: eval "
                    "figures per trained world or plan and a video where the policy is kept.", video="skip the videos")
