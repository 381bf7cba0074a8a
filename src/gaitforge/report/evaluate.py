"""``gaitforge eval RUN``: does the trained policy walk to goals it never trained on?

Deterministic episodes of a run's final policy (``best/policy.zip`` + ``best/vecnormalize.pkl``)
on a body (``--body best``, ``default`` or a genome JSON file), with goals at ``--goal-distance``
m within +-``--goal-angle`` deg of the body's forward axis, drawn per episode from
``SeedSequence(seed, spawn_key=(i,))`` (``gait.episode_rng_state``).  The time limit is that of the
run's first lesson at least as far as the goal (its longest if none is), or ``--time-limit`` s.

Figures (``evaluate``; JSON with ``--json FILE``):

- ``arrivals``: share of episodes that reached the goal radius; ``falls``: share that ended unhealthy
- ``median_time_to_goal_s``: over the arrivals (null when none arrived)
- ``speed_to_goal_mps``: mean over episodes of (distance gained towards the goal) / (episode duration)
- ``late_progress_share``: mean share of the progress made in the second half of each episode
  (about 0.5 for a walk that lasts, near 0 for a lunge)
- ``torso_height_rel``, ``tilt_deg``: the torso's mean height over its height at reset, and its tilt
- ``label``: the gait label of most episodes (``gait.classify``), with ``labels`` counting each
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError

FORMAT_VERSION = 1


def _time_limit_steps(cfg, distance: float, time_limit: float | None) -> int:
    """Control steps of the evaluation's time limit (see the module docstring)."""
    dt = cfg.task.frame_skip * 0.01
    if time_limit is not None:
        return max(1, int(round(time_limit / dt)))
    lessons = cfg.lesson_list()
    steps = [(les.distance, cfg.episode_steps(i)) for i, les in enumerate(lessons)]
    far_enough = [s for d, s in sorted(steps) if d >= distance]
    return far_enough[0] if far_enough else max(s for _, s in steps)


def load_body(run, body: str):
    """The genome named by ``--body``: 'best', 'default' or a genome JSON file; UserError if unusable."""
    from ..body.genome import Genome, GenomeError, as_plan, violations

    if body == "best":
        b = run.best_genome()
        if b is None:
            raise UserError(f"{run.path} has no best body yet (no generation finished)")
        return b.genome
    if body == "default":
        return Genome.default(run.cfg.body.body_plan())
    try:
        g = Genome.load(body)
    except GenomeError as e:
        raise UserError(f"--body {body}: {e}") from None
    except OSError as e:
        raise UserError(f"--body {body}: cannot read it: {e.strerror or e}") from None
    g = as_plan(g, run.cfg.body.body_plan())  # the run's body.tapered decides the shape
    bad = violations(g)
    if bad:
        raise UserError(f"--body {body}: invalid genome, violates: {', '.join(bad)} "
                        f"(gaitforge body --genome {body} --repair makes a valid one)")
    return g


def evaluate(run, *, body: str = "best", goal_distance: float = 15.0, goal_angle: float = 30.0,
             episodes: int = 30, seed: int = 0, time_limit: float | None = None) -> dict[str, Any]:
    """The evaluation document (module docstring) of run `run` (a path or ``runs.RunData``)."""
    from dataclasses import replace

    from .gait import classify, episode_metrics, replay, run_label
    from .runs import RunData

    if episodes < 1:
        raise UserError(f"--episodes must be >= 1, got {episodes}")
    if not (goal_distance > 0 and math.isfinite(goal_distance)):
        raise UserError(f"--goal-distance must be a finite number > 0, got {goal_distance}")
    if not 0 <= goal_angle <= 180:
        raise UserError(f"--goal-angle must be in [0, 180] deg, got {goal_angle}")
    if time_limit is not None and not (time_limit > 0 and math.isfinite(time_limit)):
        raise UserError(f"--time-limit must be a finite number of seconds > 0, got {time_limit}")
    if not isinstance(run, RunData):
        run = RunData(run)
    genome = load_body(run, body)
    act, which = run.load_policy()
    cfg = run.cfg
    last = cfg.task_config(len(cfg.lesson_list()) - 1)
    task = replace(last.at_full_relief(), goal_distance=float(goal_distance), max_goal_angle=float(goal_angle),
                   max_episode_steps=_time_limit_steps(cfg, goal_distance, time_limit))
    _check_policy_fits(run, genome, task, act)
    trajs = replay(genome, cfg.body_config(), task, act, episodes, seed, world=cfg.world_model())
    per = [episode_metrics(t) for t in trajs]
    labels = [classify(m) for m in per]
    arrived = [m for m in per if m["outcome"] == "reached goal"]
    r = lambda x: None if x is None else round(float(x), 6)  # noqa: E731
    return {
        "version": FORMAT_VERSION, "run": run.name, "policy": which, "body": body, "world": cfg.world.kind,
        "genome": genome.to_dict(), "episodes": episodes, "seed": int(seed),
        "goal_distance_m": float(goal_distance), "goal_angle_deg": float(goal_angle),
        "goal_radius_m": float(task.goal_radius), "time_limit_s": r(task.max_episode_steps * trajs[0].dt),
        "arrivals": r(len(arrived) / episodes), "falls": r(np.mean([m["fall_rate"] for m in per])),
        "median_time_to_goal_s": r(np.median([m["duration_s"] for m in arrived])) if arrived else None,
        "speed_to_goal_mps": r(np.mean([m["progress_m"] / m["duration_s"] for m in per])),
        "late_progress_share": r(np.mean([m["late_progress_share"] for m in per])),
        "torso_height_rel": r(np.mean([m["torso_height_rel"] for m in per])),
        "tilt_deg": r(np.mean([m["tilt_deg"] for m in per])),
        "label": run_label(labels), "labels": {k: labels.count(k) for k in sorted(set(labels))},
        "per_episode": [{"outcome": m["outcome"], "label": lab, "duration_s": r(m["duration_s"]),
                         "progress_m": r(m["progress_m"]), "late_progress_share": r(m["late_progress_share"]),
                         "torso_height_rel": r(m["torso_height_rel"]), "tilt_deg": r(m["tilt_deg"])}
                        for m, lab in zip(per, labels)],
    }


def _check_policy_fits(run, genome, task, act) -> None:
    """UserError unless the policy takes this body's observation (a foreign genome shape or task)."""
    from ..sim.backend import make_backend

    sim = make_backend([genome], run.cfg.body_config(), task, nthread=0, seed=0, world=run.cfg.world_model())
    try:
        obs = sim.reset_env(0)
        try:
            a = np.asarray(act(obs))
        except Exception as e:
            raise UserError(f"the policy of {run.path} does not take this body's observation "
                            f"({obs.shape[0]} numbers): {type(e).__name__}: {e}") from None
        if a.size != sim.nu:
            raise UserError(f"the policy of {run.path} gives {a.size} actions, the body has {sim.nu}")
    finally:
        sim.close()


def describe(doc: dict[str, Any]) -> str:
    """A few lines for a person."""
    t = doc["median_time_to_goal_s"]
    return (f"{doc['run']}: {doc['body']} body, {doc['episodes']} deterministic episodes, goals "
            f"{doc['goal_distance_m']:g} m away within +-{doc['goal_angle_deg']:g} deg (radius "
            f"{doc['goal_radius_m']:g} m, limit {doc['time_limit_s']:g} s), seed {doc['seed']}:\n"
            f"  arrivals {100 * doc['arrivals']:.0f} %, falls {100 * doc['falls']:.0f} %, median time to goal "
            f"{'-' if t is None else f'{t:.1f} s'}, speed towards the goal {doc['speed_to_goal_mps']:.2f} m/s\n"
            f"  progress in the second half {100 * doc['late_progress_share']:.0f} %, torso at "
            f"{doc['torso_height_rel']:.2f} of its height, tilted {doc['tilt_deg']:.0f} deg; gait: {doc['label']} "
            f"({', '.join(f'{k} {v}' for k, v in doc['labels'].items())})")


def add_eval_commands(sub) -> None:
    """Add ``eval`` to the ``gaitforge`` parser's subcommands."""
    from ..errors import seed_arg

    e = sub.add_parser(
        "eval", help="deterministic episodes of a run's final policy on goals it may never have seen: arrivals, "
                     "falls, time to goal, gait",
        description="Replay N deterministic episodes of a run's final policy on a body, with goals at a distance "
                    "and within an angle you choose, and report arrivals, falls, median time to goal, speed "
                    "towards the goal, the share of progress made in the second half (a lunge shows near 0), "
                    "torso height and tilt, and the gait label.")
    e.add_argument("run", metavar="RUN", help="run directory")
    e.add_argument("--body", default="best", metavar="best|default|GENOME.json",
                   help="the run's best body (default), the default body, or a genome file")
    e.add_argument("--goal-distance", type=float, default=15.0, metavar="M", help="m from the start (default 15)")
    e.add_argument("--goal-angle", type=float, default=30.0, metavar="DEG",
                   help="goals drawn uniformly within +-DEG of the forward axis (default 30)")
    e.add_argument("--episodes", type=int, default=30, metavar="N", help="episodes (default 30)")
    e.add_argument("--seed", type=seed_arg, default=0, help="episode i's goal and reset noise come from (seed, i)")
    e.add_argument("--time-limit", type=float, metavar="S",
                   help="episode limit in s (default: that of the run's first lesson at least this far)")
    e.add_argument("--json", metavar="FILE", help="also write the figures as JSON")
    e.set_defaults(func=_eval)


def _eval(args) -> int:
    import json

    from ..run.store import atomic_write

    out = Path(args.json) if args.json else None
    if out is not None and out.is_dir():
        raise UserError(f"--json {out} is a directory")
    doc = evaluate(args.run, body=args.body, goal_distance=args.goal_distance, goal_angle=args.goal_angle,
                   episodes=args.episodes, seed=args.seed, time_limit=args.time_limit)
    print(describe(doc))
    if out is not None:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            atomic_write(out, json.dumps(doc, indent=2) + "\n")
        except OSError as e:
            raise UserError(f"cannot write {out}: {e.strerror or e}") from None
        print(f"wrote {out}")
    return 0
