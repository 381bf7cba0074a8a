"""Typed run configuration: defaults, presets, YAML files, ``--set key=value``, validation.

A config is a nested dict of plain values (saved as config.yaml with every run) that
``RunConfig.from_dict`` turns into typed, validated dataclasses.  Unknown keys,
values of the wrong type and values out of range raise ConfigError naming the key.

The run config composes the packages' own configs, each with its checks beside it:
``body`` is ``body.builder.BodyConfig``, ``search`` is ``evolve.search.SearchConfig`` (its
``ga`` section is also read from a top-level ``ga:``, the key of runs before it), ``ppo`` is
``learn.config.PPOConfig``, ``world`` is ``world.kinds.WorldSection`` (the kind and every kind's
parameters); ``task`` and ``curriculum`` are the sections below.  The generic
dict-to-dataclass builder is ``gaitforge.config.build``.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ..body.builder import BodyConfig
from ..config import ConfigError, build, need
from ..errors import SEED_MAX
from ..evolve.search import SearchConfig
from ..learn.config import PPOConfig
from ..task.curriculum import METRICS, SEED_LESSONS, WALK_LESSONS, Lesson
from ..task.goal_reach import TASK_KINDS, TaskConfig
from ..task.walk import WEIGHTS
from ..world.arena import ArenaConfig
from ..world.base import World
from ..world.kinds import WorldSection, make_world, validate_section
from .design import DrawnBodiesConfig, start_genome

__all__ = ["ConfigError", "PRESETS", "PRESET_HELP", "RunConfig", "parse_set", "load_yaml", "resolve", "yaml_load"]


@dataclass
class TaskSection:
    kind: str = "walk"  #: 'walk' (bounded walking reward, task/walk.py) or 'seed' (the seed's, task/goal_reach.py)
    #: control steps (25 Hz) before an episode is truncated, where a lesson gives no time_limit
    max_episode_steps: int = 1000
    frame_skip: int = 4  #: physics steps (0.01 s) per control step
    progress_scale: float = 25.0  #: seed: reward per metre of approach
    goal_bonus: float = 100.0  #: seed: reward on arrival
    fall_penalty: float = 100.0  #: seed: penalty when head or torso touches the floor (4 m of progress)
    torque_cost: float = 0.01  #: seed: penalty weight on mean(action^2)
    reset_noise: float = 0.02  #: uniform noise on hinge angles (rad) and velocities (rad/s) at reset
    #: deg; tilting the torso further than this from upright counts as a fall (180: never, as in the seed)
    max_tilt_deg: float = 50.0
    #: a torso below this fraction of its height at reset counts as a fall (0: never, as in the seed)
    min_height_frac: float = 0.5
    target_speed: float = 1.0  #: walk: m/s towards the goal that the walk term pays most for
    #: walk: observe the terrain's height at 12 points around the torso (task/walk.py SCAN_POINTS), less that
    #: under it (zeros on flat ground)
    height_scan: bool = False
    #: walk: m, the largest goal distance the observation shows (0: no bound); a farther goal reads as this far
    #: (the last lesson's distance), so a goal 200 m away looks like the goals the policy trained on
    goal_obs_max: float = 25.0
    #: walk: weight of each reward term (task/walk.py): walk, arrival, action, fall, healthy
    rewards: dict[str, float] = field(default_factory=lambda: dict(WEIGHTS))


@dataclass
class CurriculumSection:
    #: distance (m), angle (deg), radius (m), threshold (pass mark) and optionally time_limit (s), relief
    #: (share of a graded world's relief, 0-1) and relief_spread (episodes draw relief uniformly in
    #: [relief - relief_spread, relief]) of each lesson
    lessons: list[dict[str, float]] = field(default_factory=lambda: [dataclasses.asdict(x) for x in WALK_LESSONS])
    start_lesson: int = 0  #: index into lessons (the seed starts at 1: its index 0 is Table 1's 'default')
    min_lesson_length: int = 100  #: completed episodes in a lesson before it may advance
    window: int = 100  #: the pass mark is met by this many most recent episodes in the lesson
    #: 'arrivals': the share of the window's episodes that reached the goal is >= the threshold;
    #: 'return' (the seed's): their mean return is above it
    metric: str = "arrivals"
    #: 0: off; ignored under metric 'return' (exams count arrivals).  Deterministic episodes of the policy (the
    #: population's bodies in turn, fresh goals of the lesson) that may pass a lesson its training episodes do not: if their share of arrivals meets
    #: the threshold.  Taken every ``exam_every`` generations while the window's share is >= ``exam_from``
    exam_episodes: int = 20
    exam_every: int = 5  #: generations between exams
    exam_from: float = 0.5  #: the window's share of arrivals from which exams are taken


@dataclass
class RunConfig:
    """A whole run: the top-level settings and every package's section."""

    seed: int = 0  #: seeds every random draw of the run (search, env resets, torch, numpy)
    total_steps: int = 1_500_000  #: env steps summed over the population
    population: int = 10  #: bodies per generation, stepped together
    #: env steps per generation, summed over the population; round_steps / population must hold the longest episode
    round_steps: int = 10_000
    #: a body's fitness: 'mean_return' (mean return of its completed episodes in the round) or
    #: 'last_return' (the seed's: the return of its last completed episode)
    fitness: str = "mean_return"
    nthread: int = 2  #: physics threads (mujoco.batch)
    checkpoint_every: int = 5  #: generations between checkpoints (and the last); a kill loses fewer rounds than this
    #: deterministic episodes per body of the last generation, under the final policy, that pick best/ at the end
    #: of training (the most arrivals, then return; best/champion.json); 0: best/ is the fittest body, as in the seed
    champion_episodes: int = 4
    #: how a genome becomes a creature; the walking task's bodies: PD servos and springs that stand at zero action
    body: BodyConfig = field(default_factory=lambda: BodyConfig(actuation="pd_target", stiffness=2000.0))
    task: TaskSection = field(default_factory=TaskSection)  #: episode, reward and posture settings
    curriculum: CurriculumSection = field(default_factory=CurriculumSection)  #: lessons and when to advance
    search: SearchConfig = field(default_factory=SearchConfig)  #: the body search (GA or CMA-ES)
    ppo: PPOConfig = field(default_factory=PPOConfig)  #: the shared policy's learner
    #: the world the bodies walk in: kind 'flat' (the default), 'rough', 'slope', 'steps', 'water', 'amphibious',
    #: and each kind's parameters (world/<kind>.py)
    world: WorldSection = field(default_factory=WorldSection)
    #: bodies drawn afresh each generation and trained beside the population (run/design.py)
    drawn_bodies: DrawnBodiesConfig = field(default_factory=DrawnBodiesConfig)
    #: a genome (its JSON mapping, e.g. ``--set "start_body=$(cat G.json)"``) the search starts around instead of
    #: the plan's default body; with ``search.ga.mutate: false`` every body is it (one body's own policy)
    start_body: dict[str, Any] = field(default_factory=dict)

    # ------------------------------------------------------------------ derived
    @property
    def n_bodies(self) -> int:
        """Bodies stepped together each generation: the population and the drawn bodies."""
        return self.population + self.drawn_bodies.count

    @property
    def steps_per_individual(self) -> int:
        return self.round_steps // self.n_bodies

    def body_config(self) -> BodyConfig:
        return self.body

    def world_model(self) -> World:
        """The world of ``world.kind`` with its parameters."""
        return make_world(self.world)

    def lesson_list(self) -> list[Lesson]:
        return [Lesson(**x) for x in self.curriculum.lessons]

    def episode_steps(self, lesson: int) -> int:
        """Control steps of lesson `lesson`'s episode limit: its time_limit, else task.max_episode_steps."""
        les = self.lesson_list()[lesson]
        if les.time_limit > 0:
            return max(1, int(round(les.time_limit / (self.task.frame_skip * ArenaConfig().timestep))))
        return self.task.max_episode_steps

    def task_config(self, lesson: int) -> TaskConfig:
        t, les = self.task, self.lesson_list()[lesson]
        return TaskConfig(goal_distance=les.distance, max_goal_angle=les.angle, goal_radius=les.radius,
                          max_episode_steps=self.episode_steps(lesson), frame_skip=t.frame_skip,
                          progress_scale=t.progress_scale, goal_bonus=t.goal_bonus, fall_penalty=t.fall_penalty,
                          torque_cost=t.torque_cost, reset_noise=t.reset_noise, max_tilt_deg=t.max_tilt_deg,
                          min_height_frac=t.min_height_frac, kind=t.kind, target_speed=t.target_speed,
                          rewards=tuple(sorted(t.rewards.items())), relief=les.relief,
                          relief_spread=les.relief_spread, height_scan=t.height_scan,
                          goal_obs_max=float(t.goal_obs_max))

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    # ------------------------------------------------------------------ parse
    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "RunConfig":
        if isinstance(d, dict) and isinstance(d.get("task"), dict) and "kind" not in d["task"]:
            # A config.yaml written before the walking task (every key of the seed's system, none of the
            # new ones): the keys it lacks take the seed's values, so it trains and reports as it did.
            d = deep_merge(_SEED_SYSTEM, d)
        cfg = build(cls, legacy_keys(_with_later_keys(d)), "")
        cfg.validate()
        return cfg

    def validate(self) -> None:
        need(0 <= self.seed <= SEED_MAX, "seed", self.seed, f"must be in [0, {SEED_MAX}]")
        need(self.population >= 2, "population", self.population, "must be >= 2")
        self.drawn_bodies.validate("drawn_bodies")
        need(isinstance(self.start_body, dict), "start_body", self.start_body, "must be a genome's JSON mapping")
        start_genome(self.start_body, self.body.body_plan())
        need(self.round_steps >= self.n_bodies, "round_steps", self.round_steps,
             "must be >= population + drawn_bodies.count")
        need(self.round_steps % self.n_bodies == 0, "round_steps", self.round_steps,
             f"must be a multiple of population + drawn_bodies.count ({self.n_bodies})")
        need(self.total_steps >= self.round_steps, "total_steps", self.total_steps, "must be >= round_steps")
        need(self.nthread >= 0, "nthread", self.nthread, "must be >= 0")
        need(self.checkpoint_every >= 1, "checkpoint_every", self.checkpoint_every, "must be >= 1")
        need(self.champion_episodes >= 0, "champion_episodes", self.champion_episodes, "must be >= 0")
        need(self.fitness in FITNESS, "fitness", self.fitness, f"must be one of {list(FITNESS)}")
        t = self.task
        need(t.kind in TASK_KINDS, "task.kind", t.kind, f"must be one of {list(TASK_KINDS)}")
        need(t.target_speed > 0, "task.target_speed", t.target_speed, "must be > 0")
        need(isinstance(t.goal_obs_max, (int, float)) and not isinstance(t.goal_obs_max, bool)
             and math.isfinite(t.goal_obs_max) and t.goal_obs_max >= 0, "task.goal_obs_max", t.goal_obs_max,
             "must be a distance in m >= 0 (0: the observed goal distance is not bounded)")
        need(not t.height_scan or t.kind == "walk", "task.height_scan", t.height_scan,
             "needs task.kind 'walk' (the seed's observation has no scan)")
        need(isinstance(t.rewards, dict), "task.rewards", t.rewards, "must be a mapping of term: weight")
        for k, w in t.rewards.items():
            if k not in WEIGHTS:
                raise ConfigError(f"unknown reward term 'task.rewards.{k}' (known: {', '.join(WEIGHTS)})")
            need(isinstance(w, (int, float)) and not isinstance(w, bool) and math.isfinite(w) and w >= 0,
                 f"task.rewards.{k}", w, "a weight must be a finite number >= 0 (each term carries its own sign)")
        need(t.max_episode_steps >= 1, "task.max_episode_steps", t.max_episode_steps, "must be >= 1")
        need(1 <= t.frame_skip <= 50, "task.frame_skip", t.frame_skip, "must be in [1, 50]")
        for k in ("goal_bonus", "fall_penalty", "torque_cost", "reset_noise", "progress_scale"):
            need(getattr(t, k) >= 0, f"task.{k}", getattr(t, k), "must be >= 0")
        need(0 < t.max_tilt_deg <= 180, "task.max_tilt_deg", t.max_tilt_deg, "must be in (0, 180]")
        need(0 <= t.min_height_frac < 1, "task.min_height_frac", t.min_height_frac, "must be in [0, 1)")
        c = self.curriculum
        need(isinstance(c.lessons, list) and len(c.lessons) >= 1, "curriculum.lessons", c.lessons,
             "must be a non-empty list")
        need(c.metric in METRICS, "curriculum.metric", c.metric, f"must be one of {list(METRICS)}")
        for i, les in enumerate(c.lessons):
            if (not isinstance(les, dict) or not {"distance", "angle", "radius", "threshold"} <= set(les)
                    or not set(les) <= {f.name for f in dataclasses.fields(Lesson)}):
                raise ConfigError(f"curriculum.lessons[{i}]={les!r}: needs distance, angle, radius, threshold "
                                  f"and optionally time_limit, relief and relief_spread")
            for k, v in les.items():
                need(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v),
                     f"curriculum.lessons[{i}].{k}", v, "must be a finite number")
            need(les["distance"] > 0, f"curriculum.lessons[{i}].distance", les["distance"], "must be > 0")
            need(les["radius"] > 0, f"curriculum.lessons[{i}].radius", les["radius"], "must be > 0")
            need(0 <= les["angle"] <= 180, f"curriculum.lessons[{i}].angle", les["angle"], "must be in [0, 180]")
            need(les.get("time_limit", 0) >= 0, f"curriculum.lessons[{i}].time_limit", les.get("time_limit"),
                 "must be >= 0 (s; 0: task.max_episode_steps)")
            need(0 <= les.get("relief", 1) <= 1, f"curriculum.lessons[{i}].relief", les.get("relief"),
                 "must be in [0, 1] (a share of the world's relief)")
            need(0 <= les.get("relief_spread", 0) <= les.get("relief", 1), f"curriculum.lessons[{i}].relief_spread",
                 les.get("relief_spread"), "must be in [0, relief] (episodes draw relief in [relief - spread, relief])")
            if c.metric == "arrivals":
                need(0 <= les["threshold"] <= 1, f"curriculum.lessons[{i}].threshold", les["threshold"],
                     "is a share of arrivals, must be in [0, 1]")
            if t.kind == "walk":
                steps = self.episode_steps(i)
                need(steps <= self.steps_per_individual, f"curriculum.lessons[{i}]", les,
                     f"its episodes ({steps} control steps) do not fit in a round's {self.steps_per_individual} "
                     f"steps per body (round_steps / (population + drawn_bodies.count)): no episode could end")
        need(0 <= c.start_lesson < len(c.lessons), "curriculum.start_lesson", c.start_lesson,
             f"must index the {len(c.lessons)} lessons")
        need(c.min_lesson_length >= 0, "curriculum.min_lesson_length", c.min_lesson_length, "must be >= 0")
        need(c.window >= 1, "curriculum.window", c.window, "must be >= 1")
        need(isinstance(c.exam_episodes, int) and c.exam_episodes >= 0, "curriculum.exam_episodes",
             c.exam_episodes, "must be a whole number >= 0 (0: no exams)")
        need(isinstance(c.exam_every, int) and c.exam_every >= 1, "curriculum.exam_every", c.exam_every,
             "must be a whole number >= 1")
        need(0 <= c.exam_from <= 1, "curriculum.exam_from", c.exam_from, "is a share of arrivals, must be in [0, 1]")
        validate_section(self.world, "world")
        need(self.world.kind == "flat" or t.kind == "walk", "world.kind", self.world.kind,
             "needs the walking task (task.kind: walk): the seed's task measures height from a flat floor")
        self.search.validate("search", self.population)
        self.ppo.validate("ppo", self.round_steps)


#: Keys added to the walking task after runs were saved with it, at the value that reproduces those runs.
#: A saved config lists every key of its day, so one missing under a present parent predates the key.
_LATER_KEYS: dict[tuple[str, ...], Any] = {
    ("task", "rewards", "retreat"): 0.0,  # the retreat term
    ("curriculum", "exam_episodes"): 0,  # exams, before they were on by default
    ("champion_episodes",): 0,  # best/ was the fittest body of the last generation
    ("task", "goal_obs_max"): 0.0,  # the observed goal distance was not bounded
}


def _with_later_keys(d: Any) -> Any:
    """A saved run config with each of ``_LATER_KEYS`` it predates set to its old value."""
    if not isinstance(d, dict):
        return d
    out = d
    for path, old in _LATER_KEYS.items():
        node = out
        for part in path[:-1]:
            node = node.get(part) if isinstance(node, dict) else None
        if isinstance(node, dict) and node and path[-1] not in node:
            patch: dict[str, Any] = {path[-1]: old}
            for part in reversed(path[:-1]):
                patch = {part: patch}
            out = deep_merge(out, patch)
    return out


def legacy_keys(d: Any) -> Any:
    """A config dict with the keys of older runs mapped to today's: top-level ``ga:`` -> ``search.ga``
    (merged over it: ``ga`` came from a later layer, or is the only one).  Other values pass through."""
    if not isinstance(d, dict) or "ga" not in d:
        return d
    out = {k: v for k, v in d.items() if k != "ga"}
    search = out.get("search", {})
    if not isinstance(search, dict):
        return out  # build() names search's bad value
    return {**out, "search": deep_merge(search, {"ga": d["ga"]})}


FITNESS = ("mean_return", "last_return")


def deep_merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


# --------------------------------------------------------------------------- presets

#: The seed's system: every key whose default changed with the walking task, at its seed value.
#: The seed presets start from it, and a run directory's config.yaml from before the walking task
#: (no task.kind) is read over it.
_SEED_SYSTEM: dict[str, Any] = {
    "total_steps": 1_000_000, "round_steps": 5000, "fitness": "last_return", "champion_episodes": 0,
    "body": {"actuation": "joint_motor", "stiffness": 0.0},
    "task": {"kind": "seed", "max_episode_steps": 500, "max_tilt_deg": 180.0, "min_height_frac": 0.0,
             "goal_obs_max": 0.0},  # the walking task's bound: not the seed's observation
    "curriculum": {"lessons": [{k: v for k, v in dataclasses.asdict(x).items()
                                if k not in ("time_limit", "relief", "relief_spread")}
                               for x in SEED_LESSONS],  # no relief: the seed's task has no terrain worlds
                   "start_lesson": 1, "min_lesson_length": 50, "window": 50, "metric": "return",
                   "exam_episodes": 0},
    "ppo": {"n_epochs": 3, "minibatches": 4, "log_std_init": -2.0},
}


def _seed_preset(torque: float, mutate: bool) -> dict[str, Any]:
    # 5 PPO epochs and [256, 256] networks, as when results/seed-reproduction (docs/RESULTS.md) was trained:
    # re-running scripts/reproduce_seed.sh repeats those runs rather than new ones.
    return deep_merge(_SEED_SYSTEM, {"total_steps": 3_000_000, "population": 10, "round_steps": 5000,
                                     "body": {"torque_multiplier": torque}, "ga": {"mutate": mutate},
                                     "ppo": {"n_epochs": 5, "net_arch": [256, 256]}})


#: The walking task as first released (the default run until the observed goal distance was bounded and bodies
#: were drawn beside the population): kept bit for bit, as Gymnasium keeps Ant-v4 beside Ant-v5.
_WALK_V1: dict[str, Any] = {"task": {"goal_obs_max": 0.0}, "drawn_bodies": {"count": 0}}

PRESETS: dict[str, dict[str, Any]] = {
    "default": {},
    "walk-v1": _WALK_V1,
    # One policy for any body: as many bodies drawn each generation as bred, over twice the steps.
    "generalist": {"total_steps": 3_000_000, "round_steps": 20_000, "drawn_bodies": {"count": 10}},
    # The seed's system at the seed's 1 M-step default (the default preset before the walking task).
    "seed": _SEED_SYSTEM,
    "seed-model1": _seed_preset(125.0, True),
    "seed-model2": _seed_preset(250.0, True),
    "seed-model3": _seed_preset(500.0, True),
    "seed-model4": _seed_preset(500.0, False),
    # MAP-Elites (pyribs): the fittest body of each cell of leg length / torso length x mass, docs/MAP.md.
    "map": {"total_steps": 3_000_000, "search": {"algorithm": "map_elites"}},
    # A few-second run for smoke tests and first looks.
    "tiny": {"total_steps": 2000, "population": 4, "round_steps": 400, "checkpoint_every": 1,
             "task": {"max_episode_steps": 100},
             "curriculum": {"lessons": [{**dataclasses.asdict(x), "time_limit": 0.0} for x in WALK_LESSONS],
                            "min_lesson_length": 4, "window": 4}},
}
PRESET_HELP = {
    "default": "the walking task: 1.5 M steps, T = 250, PD servos with springs, mutation on",
    "walk-v1": "the walking task's first version (unbounded goal distance in the observation, no drawn bodies)",
    "generalist": "one policy for any body: 10 bred and 10 freshly drawn bodies a generation, 3 M steps",
    "seed": "the seed's task and curriculum at 1 M steps (the default before the walking task)",
    "seed-model1": "seed model 1: T = 125, mutation, 3 M steps",
    "seed-model2": "seed model 2: T = 250, mutation, 3 M steps",
    "seed-model3": "seed model 3: T = 500, mutation, 3 M steps",
    "seed-model4": "seed model 4: T = 500, no mutation (default bodies), 3 M steps",
    "map": "MAP-Elites: the best body of each of 10 x 10 cells of leg length / torso length x mass, 3 M steps",
    "tiny": "2,000 steps, 4 bodies of the walking task: a smoke test",
}


class _YAMLLoader(yaml.SafeLoader):
    """PyYAML's safe loader, reading numbers such as ``1e9`` and ``3e-4`` as YAML 1.2 does: as floats.

    PyYAML follows YAML 1.1, whose floats need a dot, so ``learning_rate: 3e-4`` came back as the
    string '3e-4' and was refused as "not a number".
    """


_YAMLLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+.0123456789"))


def yaml_load(text: str) -> Any:
    """YAML text -> Python values, with YAML 1.2 exponent floats (``_YAMLLoader``)."""
    return yaml.load(text, Loader=_YAMLLoader)


def parse_set(items: list[str]) -> dict[str, Any]:
    """``["ga.mutation_rate=0.2", "body.actuation=limb_torque"]`` -> nested dict (values parsed as YAML)."""
    out: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected key=value")
        key, raw = item.split("=", 1)
        key = key.strip()
        if not key or any(not part for part in key.split(".")):
            raise ConfigError(f"--set {item!r}: empty key")
        try:
            value = yaml_load(raw) if raw.strip() else raw
        except yaml.YAMLError:
            value = raw
        node = out
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise ConfigError(f"--set {item!r}: '{part}' is not a section")
        node[parts[-1]] = value
    return out


def load_yaml(path: str | Path) -> dict[str, Any]:
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as e:
        raise ConfigError(f"cannot read config file {p}: {e.strerror}") from None
    try:
        d = yaml_load(text)
    except yaml.YAMLError as e:
        raise ConfigError(f"config file {p} is not valid YAML: {str(e).splitlines()[0]}") from None
    if d is None:
        return {}
    if not isinstance(d, dict):
        raise ConfigError(f"config file {p} must hold a mapping, not {type(d).__name__}")
    return d


def resolve(preset: str | None = None, file: str | Path | None = None, sets: list[str] | None = None,
            overrides: dict[str, Any] | None = None) -> RunConfig:
    """Defaults <- preset <- YAML file <- --set items <- explicit overrides (later wins)."""
    name = preset or "default"
    if name not in PRESETS:
        raise ConfigError(f"unknown preset '{name}' (known: {', '.join(PRESETS)})")
    d = deep_merge(RunConfig().to_dict(), legacy_keys(PRESETS[name]))
    for layer in (load_yaml(file) if file is not None else None, parse_set(sets) if sets else None, overrides):
        if layer:
            d = deep_merge(d, legacy_keys(layer))
    return RunConfig.from_dict(d)
