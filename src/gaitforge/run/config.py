"""Typed run configuration: defaults, presets, YAML files, ``--set key=value``, validation, saved versions.

A config is a nested dict of plain values (saved as config.yaml with every run) that
``RunConfig.from_dict`` turns into typed, validated dataclasses.  Unknown keys,
values of the wrong type and values out of range raise ConfigError naming the key.

The run config composes the packages' own configs, each holding its defaults (the default run's) and its
checks: ``body`` is ``body.builder.BodyConfig``, ``search`` is ``evolve.search.SearchConfig`` (its
``ga`` section is also read from a top-level ``ga:``, the key of runs before it), ``ppo`` is
``learn.config.PPOConfig``, ``world`` is ``world.kinds.WorldSection`` (the kind and every kind's
parameters), ``task`` is ``task.kinds.section_class()`` (the kind and every task's settings) and
``curriculum`` is ``task.curriculum.CurriculumConfig``.  Where the default run differs from a package's
own default (the walking task's body and learner), the field below says so.  The generic dict-to-dataclass
builder is ``gaitforge.config.build``.

A saved config carries ``config_version``; ``migrate`` brings an older one (no version: one saved before
versions, told apart by the keys it lacks) to today's by the ordered steps of ``MIGRATIONS``.
"""

from __future__ import annotations

import copy
import dataclasses
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from ..body.builder import BodyConfig
from ..config import ConfigError, build, need
from ..errors import SEED_MAX
from ..evolve.search import SearchConfig
from ..learn.config import PPOConfig
from ..sim.push import PushConfig
from ..task import kinds as task_kinds
from ..task.base import Task, TaskConfig
from ..task.curriculum import SEED_LESSONS, WALK_LESSONS, CurriculumConfig, Lesson
from ..task.seed_goal import SeedGoalConfig
from ..world.arena import ArenaConfig, enclosing
from ..world.base import World
from ..world.kinds import WorldSection, make_world, validate_section
from .body_search import DrawnBodiesConfig, start_genome

__all__ = ["CONFIG_VERSION", "ConfigError", "PRESETS", "Preset", "RunConfig", "migrate", "parse_set", "load_yaml",
           "resolve", "yaml_load"]


@dataclass
class RunConfig:
    """A whole run: the top-level settings and every package's section."""

    #: the layout of this config (``MIGRATIONS``): a saved config of an older one is migrated when read
    config_version: int = field(default_factory=lambda: CONFIG_VERSION)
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
    #: the task (``kind``: task/<kind>.py) and every task's episode, reward and posture settings
    task: Any = field(default_factory=lambda: task_kinds.section_class()())
    curriculum: CurriculumConfig = field(default_factory=CurriculumConfig)  #: lessons and when to advance
    search: SearchConfig = field(default_factory=SearchConfig)  #: the body search (GA or CMA-ES)
    ppo: PPOConfig = field(default_factory=PPOConfig)  #: the shared policy's learner
    #: the world the bodies walk in: kind 'flat' (the default), 'rough', 'slope', 'steps', 'water', 'amphibious',
    #: and each kind's parameters (world/<kind>.py)
    world: WorldSection = field(default_factory=WorldSection)
    #: bodies drawn afresh each generation and trained beside the population (run/body_search.py)
    drawn_bodies: DrawnBodiesConfig = field(default_factory=DrawnBodiesConfig)
    #: random shoves of the training bodies' torsos (sim/push.py; off by default; eval and play never push)
    push: PushConfig = field(default_factory=PushConfig)
    #: a genome (its JSON mapping, e.g. ``--set "start_body=$(cat G.json)"``) the search starts around instead of
    #: the plan's default body; with ``search.ga.mutate: false`` every body is it (one body's own policy)
    start_body: dict[str, Any] = field(default_factory=dict)

    # ------------------------------------------------------------------ derived
    @property
    def n_bodies(self) -> int:
        """Bodies stepped together each generation: the population and the drawn bodies."""
        return self.population + self.drawn_bodies.count

    @property
    def generations(self) -> int:
        """Generations a run of ``total_steps`` plays: whole rounds, the last one past total_steps if need be."""
        return -(-self.total_steps // self.round_steps)

    @property
    def steps_per_individual(self) -> int:
        return self.round_steps // self.n_bodies

    def body_config(self) -> BodyConfig:
        return self.body

    def world_model(self) -> World:
        """The world of ``world.kind`` with its parameters."""
        return make_world(self.world)

    def task_model(self) -> Task:
        """The task of ``task.kind`` (``task.kinds``)."""
        return task_kinds.get_task(self.task.kind)

    def lesson_list(self) -> list[Lesson]:
        return self.curriculum.lesson_list()

    def arena(self) -> ArenaConfig:
        """The arena that every lesson's goals fit in (``world.arena.enclosing`` the farthest)."""
        return enclosing(max(les.distance for les in self.lesson_list()))

    def episode_steps(self, lesson: int) -> int:
        """Control steps of lesson `lesson`'s episode limit: its time_limit, else task.max_episode_steps."""
        les = self.lesson_list()[lesson]
        if les.time_limit > 0:
            return max(1, int(round(les.time_limit / (self.task.frame_skip * ArenaConfig().timestep))))
        return self.task.max_episode_steps

    def task_config(self, lesson: int) -> TaskConfig:
        """The task's config in lesson ``lesson`` (its goals, relief and episode limit)."""
        les = self.lesson_list()[lesson]
        return task_kinds.task_config(self.task, {"max_episode_steps": self.episode_steps(lesson)},
                                      goal_distance=les.distance, max_goal_angle=les.angle, goal_radius=les.radius,
                                      relief=les.relief, relief_spread=les.relief_spread)

    def genome_columns(self) -> tuple[int, int] | None:
        """(start, stop) of the genome in the task's observation (what ``ppo.genome_film`` reads); None: the
        task does not observe the genome."""
        cols = self.task_model().observation_structure(self.body.body_plan(), self.task_config(0)).get("genome")
        return None if cols is None else (cols.start, cols.stop)

    def mirror(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
        """The body's left-right mirror that ``ppo.mirror_coef`` trains towards: (observation perm, sign, action
        perm, sign), the image's observation ``sign * obs[perm]`` and action ``sign * a[perm]``; None: the task or
        the plan has none."""
        plan = self.body.body_plan()
        obs = self.task_model().observation_mirror(plan, self.task_config(0))
        try:
            act = plan.joint_mirror()
        except ValueError:
            return None
        return None if obs is None else (*obs, *act)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    # ------------------------------------------------------------------ parse
    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "RunConfig":
        """A config from a dict: a saved config.yaml of any version (migrated), or a composed one."""
        d = migrate(d)
        if isinstance(d, dict):
            task_kinds.section_kind(d.get("task"))  # a task from outside the package: its settings are then known
        cfg = build(cls, d, "")
        cfg.validate()
        return cfg

    def validate(self) -> None:
        need(self.config_version == CONFIG_VERSION, "config_version", self.config_version,
             f"must be {CONFIG_VERSION} (a saved config of an older version is migrated when read)")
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
        task_kinds.validate_section(self.task, "task")
        self.curriculum.validate("curriculum")
        task = self.task_model()
        if task.whole_episodes:
            for i, les in enumerate(self.curriculum.lessons):
                steps = self.episode_steps(i)
                need(steps <= self.steps_per_individual, f"curriculum.lessons[{i}]", les,
                     f"its episodes ({steps} control steps) do not fit in a round's {self.steps_per_individual} "
                     f"steps per body (round_steps / (population + drawn_bodies.count)): no episode could end")
        validate_section(self.world, "world")
        need(task.allows(self.world_model()), "world.kind", self.world.kind,
             f"cannot hold task.kind {self.task.kind!r} (the seed's task measures height from a dry flat floor)")
        self.search.validate("search", self.population)
        self.ppo.validate("ppo", self.round_steps)
        self.push.validate("push")
        need(not self.ppo.genome_film or self.genome_columns() is not None, "ppo.genome_film", True,
             f"needs a task that observes the genome (task.kind {self.task.kind!r} does not)")
        need(not self.ppo.mirror_coef or self.mirror() is not None, "ppo.mirror_coef", self.ppo.mirror_coef,
             f"needs a task and a body plan with a left-right mirror (task.kind {self.task.kind!r} on body.plan "
             f"{self.body.plan!r} has none)")


FITNESS = ("mean_return", "last_return")


def deep_merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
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


# --------------------------------------------------------------------------- the seed's system

#: The seed's system: every key whose default changed with the walking task, at its seed value (the seed's
#: task settings are ``SeedGoalConfig``'s own).  The seed presets start from it, and a config saved before the
#: walking task (no task.kind) is read over it.
_SEED_SYSTEM: dict[str, Any] = {
    "total_steps": 1_000_000, "round_steps": 5000, "fitness": "last_return", "champion_episodes": 0,
    "body": {"actuation": "joint_motor", "stiffness": 0.0},
    "task": {"kind": "seed", **{k: getattr(SeedGoalConfig(), k) for k in ("max_episode_steps", "max_tilt_deg",
                                                                           "min_height_frac")},
             "goal_obs_max": 0.0},  # the walking task's bound: not the seed's observation
    "curriculum": {"lessons": [{k: v for k, v in dataclasses.asdict(x).items()
                                if k not in ("time_limit", "relief", "relief_spread")}
                               for x in SEED_LESSONS],  # no relief: the seed's task has no terrain worlds
                   "start_lesson": 1, "min_lesson_length": 50, "window": 50, "metric": "return",
                   "exam_episodes": 0},
    "ppo": {"n_epochs": 3, "minibatches": 4, "log_std_init": -2.0},
}


# --------------------------------------------------------------------------- saved versions

@dataclass(frozen=True)
class Migration:
    """One step from the version before ``to`` to ``to``: ``apply`` takes and returns a config dict."""

    to: int
    what: str
    apply: Callable[[dict[str, Any]], dict[str, Any]]


def _seed_system(d: dict[str, Any]) -> dict[str, Any]:
    """A config written before the walking task (a task section without kind): the seed's system under it."""
    if isinstance(d.get("task"), dict) and "kind" not in d["task"]:
        return deep_merge(_SEED_SYSTEM, d)
    return d


def _added(path: tuple[str, ...], old: Any) -> Callable[[dict[str, Any]], dict[str, Any]]:
    """A step that sets key ``path`` to ``old`` (the value that reproduces the runs before it) where a config
    lacks it under a present, non-empty parent: a saved config lists every key of its day."""
    def apply(d: dict[str, Any]) -> dict[str, Any]:
        node: Any = d
        for part in path[:-1]:
            node = node.get(part) if isinstance(node, dict) else None
        if not (isinstance(node, dict) and node and path[-1] not in node):
            return d
        patch: dict[str, Any] = {path[-1]: old}
        for part in reversed(path[:-1]):
            patch = {part: patch}
        return deep_merge(d, patch)
    return apply


#: Every layout change, oldest first.  Version 0 is a config saved before versions were recorded: each step
#: then applies only where the config lacks what it adds.
MIGRATIONS: tuple[Migration, ...] = (
    Migration(1, "the walking task: a task section without kind is the seed's system", _seed_system),
    Migration(2, "task.rewards.retreat: the retreat term, weight 0 before it",
              _added(("task", "rewards", "retreat"), 0.0)),
    Migration(3, "curriculum.exam_episodes: no exams before them", _added(("curriculum", "exam_episodes"), 0)),
    Migration(4, "champion_episodes: best/ was the fittest body of the last generation",
              _added(("champion_episodes",), 0)),
    Migration(5, "task.goal_obs_max: the observed goal distance was not bounded",
              _added(("task", "goal_obs_max"), 0.0)),
    Migration(6, "ga: -> search.ga, and config_version recorded", legacy_keys),
)
CONFIG_VERSION = MIGRATIONS[-1].to


def migrate(d: Any) -> Any:
    """A config dict of any saved version as one of ``CONFIG_VERSION`` (a dict of today's passes unchanged)."""
    if not isinstance(d, dict):
        return d  # build() names it
    version = d.get("config_version", 0)
    if not isinstance(version, int) or isinstance(version, bool) or not 0 <= version <= CONFIG_VERSION:
        raise ConfigError(f"config_version={version!r}: must be a whole number in [0, {CONFIG_VERSION}] "
                          f"(a config of a newer gaitforge?)")
    for step in MIGRATIONS:
        if step.to > version:
            d = step.apply(d)
    return {**d, "config_version": CONFIG_VERSION}


# --------------------------------------------------------------------------- presets

@dataclass(frozen=True)
class Preset:
    """A named set of overrides over the defaults, with what it is in a line (``train --help``)."""

    help: str
    overrides: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        build(RunConfig, self.overrides, "")  # every key a real one, every value of its type (ranges: resolve)


def _seed_preset(torque: float, mutate: bool, what: str) -> Preset:
    # 5 PPO epochs and [256, 256] networks, as when results/seed-reproduction (docs/RESULTS.md) was trained:
    # re-running sweeps/seed-reproduction.yaml repeats those runs rather than new ones.
    return Preset(what, deep_merge(_SEED_SYSTEM, {"total_steps": 3_000_000, "population": 10, "round_steps": 5000,
                                                  "body": {"torque_multiplier": torque},
                                                  "search": {"ga": {"mutate": mutate}},
                                                  "ppo": {"n_epochs": 5, "net_arch": [256, 256]}}))


#: Relief (a graded world's difficulty) ramped over the first three lessons, with more time for each.
_RAMPED = {"lessons": [{**dataclasses.asdict(x), "relief": r, "time_limit": t}
                       for x, r, t in zip(WALK_LESSONS, (0.25, 0.5, 0.75, 1.0, 1.0), (30.0, 30.0, 36.0, 40.0, 40.0))]}

#: The generalist's bodies and budget: 10 drawn beside 10 bred, rounds of 1,000 steps a body, 3 M steps.
_GENERALIST = {"total_steps": 3_000_000, "round_steps": 20_000, "drawn_bodies": {"count": 10}}

#: Two bodies drawn near the default body a generation beside the 10 bred, for 2.5 M steps (walk-v3, the default).
_DRAWN_NEAR = {"total_steps": 2_500_000, "round_steps": 12_000, "drawn_bodies": {"count": 2, "sigma": 0.2}}

#: MAP-Elites over the default grid at the generalist's budget; the best 30 % of bodies pass the lessons.
_MAP = {"total_steps": 3_000_000, "search": {"algorithm": "map_elites"}, "curriculum": {"judged_share": 0.3}}

PRESETS: dict[str, Preset] = {
    # Two bodies drawn near the default body each generation keep the bred population's policy walking it, and
    # the generalist's slower target gait (0.7 m/s) keeps the default body from toppling (docs/DECISIONS.md D25).
    "default": Preset("the walking task: 2.5 M steps, T = 250, PD servos with springs, mutation on; 10 bred and 2 "
                      "drawn bodies (near the default body) a generation; a target speed of 0.7 m/s",
                      deep_merge(_DRAWN_NEAR, {"task": {"target_speed": 0.7}})),
    # Kept bit for bit, as Gymnasium keeps Ant-v4 beside Ant-v5.
    "walk-v3": Preset("the walking task's third version, the default before the 0.7 m/s target: 2.5 M steps, 10 bred "
                      "and 2 drawn bodies a generation, a target speed of 1 m/s", _DRAWN_NEAR),
    "walk-v2": Preset("the walking task's second version, the default before drawn bodies: 1.5 M steps, 10 bred "
                      "bodies a generation"),
    "walk-v1": Preset("the walking task's first version (unbounded goal distance in the observation, no drawn bodies)",
                      {"task": {"goal_obs_max": 0.0}, "drawn_bodies": {"count": 0}}),
    # Less action noise at the start (generalist, map): under std 0.37 most training episodes ended in a fall.
    # A slower target gait (0.7 m/s) walked more of the bodies the generalist never met.
    "generalist": Preset("one policy for any body: 10 bred and 10 freshly drawn bodies a generation, 3 M steps, "
                         "action noise std 0.2 at the start, a target speed of 0.7 m/s",
                         deep_merge(_GENERALIST, {"ppo": {"log_std_init": -1.6}, "task": {"target_speed": 0.7}})),
    "generalist-v1": Preset("the generalist preset's first version: action noise std 0.37 at the start, a target "
                            "speed of 1 m/s, kept bit for bit", _GENERALIST),
    "seed": Preset("the seed's task and curriculum at 1 M steps (the default before the walking task)", _SEED_SYSTEM),
    "seed-model1": _seed_preset(125.0, True, "seed model 1: T = 125, mutation, 3 M steps"),
    "seed-model2": _seed_preset(250.0, True, "seed model 2: T = 250, mutation, 3 M steps"),
    "seed-model3": _seed_preset(500.0, True, "seed model 3: T = 500, mutation, 3 M steps"),
    "seed-model4": _seed_preset(500.0, False, "seed model 4: T = 500, no mutation (default bodies), 3 M steps"),
    "biped": Preset("the biped plan, paid 0.5 a step for staying up (task.rewards.healthy), 5 M steps",
                    {"total_steps": 5_000_000, "body": {"plan": "biped"}, "task": {"rewards": {"healthy": 0.5}}}),
    # Uphill the bodies walk slower and learn later: relief grows over the first lessons, with more time for them.
    "slope": Preset("the slope world (grade 0.1): the grade ramped over the first three lessons (0.25, 0.5, 0.75 of "
                    "it) and 30-30-36-40-40 s to reach the goals",
                    {"world": {"kind": "slope"}, "curriculum": _RAMPED}),
    # Through the water the bodies wade slowly: the slope's ramp (a lesson's relief scales the pool's depth).
    "amphibious": Preset("the amphibious crossing: a pool 0.4 m deep and 6 m across, its far bank rising over 4 m, "
                         "the depth ramped as the slope's grade is, with its times",
                         {"world": {"kind": "amphibious", "amphibious": {"depth": 0.4, "bank": 4.0}},
                          "curriculum": _RAMPED}),
    # Driven directly, a muscle body lunges and falls; through a stretch reflex its action is a target angle.
    "muscle": Preset("muscle bodies: an antagonist pair of MuJoCo muscles per hinge, driven through a stretch reflex "
                     "(drive 8 per rad of error, 0.8 per rad/s) towards the action's target angle",
                     {"body": {"actuation": "muscle", "muscle_reflex_kp": 8.0, "muscle_reflex_kv": 0.8}}),
    "map": Preset("MAP-Elites: the best body of each of 10 x 10 cells of leg length / torso length x mass, 3 M steps, "
                  "action noise std 0.2 at the start", deep_merge(_MAP, {"ppo": {"log_std_init": -1.6}})),
    "map-v1": Preset("the map preset's first version: action noise std 0.37 at the start, kept bit for bit", _MAP),
    "tiny": Preset("2,000 steps, 4 bodies of the walking task: a smoke test",
                   {"total_steps": 2000, "population": 4, "round_steps": 400, "checkpoint_every": 1,
                    "task": {"max_episode_steps": 100},
                    "curriculum": {"lessons": [{**dataclasses.asdict(x), "time_limit": 0.0} for x in WALK_LESSONS],
                                   "min_lesson_length": 4, "window": 4}}),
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
    d = deep_merge(RunConfig().to_dict(), PRESETS[name].overrides)
    for layer in (load_yaml(file) if file is not None else None, parse_set(sets) if sets else None, overrides):
        if layer:
            d = deep_merge(d, legacy_keys(layer))
    return RunConfig.from_dict(d)
