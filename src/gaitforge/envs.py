"""``gym.make("gaitforge/GoalReach-v0", ...)``: a GoalReachEnv from a preset, a run and a body.

Composes the configs (``run.config``) into the env (``sim.gym_env``), as Gymnasium's MuJoCo envs
take their model and task options as keyword arguments::

    env = gym.make("gaitforge/GoalReach-v0", genome="runs/x/best/genome.json", goal_distance=20.0,
                   max_goal_angle=60.0, preset="default")
    env = gym.make("gaitforge/GoalReach-v0", run="runs/x")   # the run's config and best body

A run's policy (its deterministic action on the raw observation) loads with ``learn.policy.load_policy``, which
reads the files of every version::

    act = load_policy("runs/x/best/policy.zip", "runs/x/best/vecnormalize.pkl")

or with SB3 itself (``vecnormalize.pkl`` is SB3's own VecNormalize; an older run's names a gaitforge class
that only ``load_policy`` reads)::

    venv = VecNormalize.load("runs/x/best/vecnormalize.pkl", DummyVecEnv([lambda: env]))
    venv.training, venv.norm_reward = False, False
    model = PPO.load("runs/x/best/policy.zip")
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from .body.genome import Genome, GenomeError, as_plan, violations
from .body.plan import BodyPlan
from .errors import UserError


def _genome(genome: Any, plan: BodyPlan) -> Genome:
    """A Genome from a Genome, a genome JSON path, a genome dict (``Genome.to_dict``) or None (the plan's default)."""
    if genome is None:
        return Genome.default(plan)
    if isinstance(genome, Genome):
        g = genome
    elif isinstance(genome, (str, Path)):
        g = Genome.load(genome)
    elif isinstance(genome, dict):
        g = Genome.from_dict(genome)
    else:
        raise GenomeError(f"genome must be a Genome, a genome file or a dict, not {type(genome).__name__}")
    g = as_plan(g, plan)  # a genome file read into a config whose body.tapered differs
    bad = violations(g)
    if bad:
        raise GenomeError(f"invalid genome, violates: {', '.join(bad)}")
    return g


def make_goal_reach(genome: Any = None, preset: str | None = None, run: str | Path | None = None,
                    lesson: int | None = None, goal_distance: float | None = None,
                    max_goal_angle: float | None = None, goal_radius: float | None = None,
                    max_episode_steps: int | None = None, config: str | Path | None = None,
                    sets: list[str] | None = None, seed: int | None = None, render_mode: str | None = None,
                    width: int = 640, height: int = 480):
    """A ``GoalReachEnv``.

    Args:
        genome: a Genome, a genome JSON file, a genome dict, or None: the run's best body with
            ``run``, else the default body.
        preset: the config preset (default 'default', the walking task); ``config`` a YAML file and
            ``sets`` ``key=value`` items over it, as ``gaitforge train`` takes them.
        run: a run directory: its saved config instead of a preset (and its best body by default).
        lesson: the curriculum lesson whose goal distance, angle, radius and time limit the env uses
            (default: the run's last lesson entered, else the config's start lesson).
        goal_distance, max_goal_angle, goal_radius, max_episode_steps: override the lesson's (m, deg, m, steps).
        seed, render_mode, width, height: as ``GoalReachEnv``.
    """
    from .run.config import ConfigError, resolve
    from .sim.gym_env import GoalReachEnv

    if run is not None:
        if preset is not None or config is not None or sets:
            raise ValueError("give run or preset/config/sets, not both")
        from .run.store import RunData

        data = RunData(run)
        cfg = data.cfg
        if lesson is None:
            lesson = data.final_lesson
        if genome is None:
            best = data.best_genome()
            genome = best.genome if best is not None else None
    else:
        try:
            cfg = resolve(preset, config, sets)
        except ConfigError as e:
            raise UserError(str(e)) from None
        if lesson is None:
            lesson = cfg.curriculum.start_lesson
    n = len(cfg.lesson_list())
    if not 0 <= lesson < n:
        raise ValueError(f"lesson {lesson} is out of range: the config has lessons 0..{n - 1}")
    task = cfg.task_config(lesson)
    over = {k: v for k, v in (("goal_distance", goal_distance), ("max_goal_angle", max_goal_angle),
                              ("goal_radius", goal_radius), ("max_episode_steps", max_episode_steps)) if v is not None}
    task = replace(task, **over)
    return GoalReachEnv(genome=_genome(genome, cfg.body.body_plan()), task=task, body=cfg.body_config(), seed=seed,
                        render_mode=render_mode, width=width, height=height, world=cfg.world_model())
