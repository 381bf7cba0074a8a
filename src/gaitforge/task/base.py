"""What a task is: its config (the lesson, the episode's limits and its own weights) and its step's rules.

A task kind is one module of this package holding a ``Task`` as ``TASK`` (``kinds.py`` finds them), or one
registered from outside (``kinds.register``).  The backend (``sim.batch``) owns the physics and the per-env
arrays; the task turns them into observations, reward terms and episode ends with two compiled kernels,
``observe`` and ``outcome``, on ``common.EnvArrays``.
"""

from __future__ import annotations

import math
from dataclasses import MISSING, dataclass, field, fields, replace
from typing import Any, ClassVar, NamedTuple

import numpy as np

from ..config import need
from .common import EnvArrays, StepOut

#: The config fields a lesson (``curriculum.Lesson``) sets; not part of the run config's ``task`` section.
LESSON_FIELDS = ("goal_distance", "max_goal_angle", "goal_radius", "relief", "relief_spread")


@dataclass(frozen=True)
class TaskConfig:
    """The settings every task shares: one lesson, the episode's limits and the health rules.

    A task's own config subclasses it with its reward weights; its defaults are the default run's (a task
    may set its own, as the seed's does).  ``check`` (run at construction) raises ConfigError naming
    ``task.<field>``.
    """

    kind: ClassVar[str] = ""  #: the task's registered name (``task.kind``)
    goal_distance: float = 15.0  #: m from the start to the goal
    max_goal_angle: float = 0.0  #: deg; the goal is drawn uniformly within +-this of the forward axis
    goal_radius: float = 6.0  #: m; arriving within it ends the episode
    #: the lesson's share of a graded world's relief (``curriculum.Lesson.relief``)
    relief: float = 1.0
    relief_spread: float = 0.0  #: each episode's relief is uniform in [relief - relief_spread, relief]
    #: control steps (25 Hz) before an episode is truncated, where a lesson gives no time_limit
    max_episode_steps: int = 1000
    frame_skip: int = 4  #: physics steps (0.01 s) per control step
    reset_noise: float = 0.02  #: uniform noise on hinge angles (rad) and velocities (rad/s) at reset
    #: deg; tilting the torso further than this from upright counts as a fall (180: never, as in the seed).
    #: Counting only head or torso contact, long-legged bodies learned to tip over onto their legs, bank the
    #: progress and lie still.
    max_tilt_deg: float = 50.0
    #: a torso lower over the terrain than this fraction of its height at reset counts as a fall (0: never):
    #: tilting alone left the exploit of lunging and then sinking onto the legs
    min_height_frac: float = 0.5

    def __post_init__(self) -> None:
        self.check("task")

    def check(self, key: str) -> None:
        """ConfigError naming ``key.<field>`` for a value out of range."""
        for name in ("goal_distance", "goal_radius"):
            need(getattr(self, name) > 0, f"{key}.{name}", getattr(self, name), "must be > 0")
        need(0 <= self.max_goal_angle <= 180, f"{key}.max_goal_angle", self.max_goal_angle, "must be in [0, 180]")
        need(0 <= self.relief <= 1, f"{key}.relief", self.relief, "must be in [0, 1]")
        need(0 <= self.relief_spread <= self.relief, f"{key}.relief_spread", self.relief_spread,
             "must be in [0, relief]")
        need(self.max_episode_steps >= 1, f"{key}.max_episode_steps", self.max_episode_steps, "must be >= 1")
        need(1 <= self.frame_skip <= 50, f"{key}.frame_skip", self.frame_skip, "must be in [1, 50]")
        need(self.reset_noise >= 0, f"{key}.reset_noise", self.reset_noise, "must be >= 0")
        need(0 < self.max_tilt_deg <= 180, f"{key}.max_tilt_deg", self.max_tilt_deg, "must be in (0, 180]")
        need(0 <= self.min_height_frac < 1, f"{key}.min_height_frac", self.min_height_frac, "must be in [0, 1)")

    def with_lesson(self, distance: float, angle: float, radius: float) -> "TaskConfig":
        return replace(self, goal_distance=float(distance), max_goal_angle=float(angle), goal_radius=float(radius))

    def at_full_relief(self) -> "TaskConfig":
        """This task in the world as configured: relief 1, no spread (what eval and the worlds page show)."""
        return replace(self, relief=1.0, relief_spread=0.0)

    @classmethod
    def settings(cls) -> tuple[str, ...]:
        """The fields a run config's ``task`` section holds for this task (all but the lesson's)."""
        return tuple(f.name for f in fields(cls) if f.name not in LESSON_FIELDS)

    @classmethod
    def section_field(cls, name: str) -> tuple[type, Any]:
        """(type, ``dataclasses.field``) of setting ``name`` in the run config's ``task`` section: this class's."""
        f = next(f for f in fields(cls) if f.name == name)
        if f.default_factory is not MISSING:
            return f.type, field(default_factory=f.default_factory)
        return f.type, field(default=f.default)

    @classmethod
    def from_section(cls, values: dict[str, Any], **lesson: Any) -> "TaskConfig":
        """This config from a section's settings (``settings()``) and a lesson's fields (``LESSON_FIELDS``)."""
        return cls(**values, **lesson)


class History(NamedTuple):
    """Where an observation repeats earlier control steps (``Task.history``)."""

    at: int  #: its first column
    columns: np.ndarray  #: the columns of the observation each step back repeats, in order
    steps: int  #: how many steps back


def finite_weight(key: str, w: Any) -> None:
    """ConfigError unless w is a finite number >= 0 (a reward weight; each term carries its own sign)."""
    need(isinstance(w, (int, float)) and not isinstance(w, bool) and math.isfinite(w) and w >= 0, key, w,
         "a weight must be a finite number >= 0 (each term carries its own sign)")


class Task:
    """A task: its config class, observation, compiled step rules and reward terms.

    ``params`` turns a config into the numbers the kernels take (a NamedTuple); ``observe`` and ``outcome``
    are compiled on ``EnvArrays``.  The hooks below default to "none" (no features, no height scan, no
    plug-in terms).
    """

    name: ClassVar[str] = ""
    Config: ClassVar[type[TaskConfig]] = TaskConfig
    #: the round must hold a whole episode of every lesson (fitness needs completed episodes); the seed's task
    #: let an episode run on across rounds, as the seed did
    whole_episodes: ClassVar[bool] = True

    def allows(self, world) -> bool:
        """Whether this task can be set in ``world`` (a ``world.base.World``)."""
        return True

    def reward_terms(self) -> tuple[str, ...]:
        """The names of the reward terms, in ``StepOut.values`` order after the reward."""
        raise NotImplementedError

    def observation_size(self, plan, cfg: TaskConfig) -> int:
        raise NotImplementedError

    def observation_structure(self, plan, cfg: TaskConfig) -> dict[str, slice]:
        """name -> slice of the observation of a body of ``plan`` (the Gymnasium ``observation_structure`` idea)."""
        raise NotImplementedError

    def params(self, cfg: TaskConfig, control_dt: float, nu: int) -> NamedTuple:
        """The numbers the kernels take, once per config (nu: action dimensions)."""
        raise NotImplementedError

    def observe(self, env: EnvArrays, params: NamedTuple, obs: np.ndarray) -> None:
        """Observations of the envs of ``env`` into obs (n, observation_size) float32."""
        raise NotImplementedError

    def outcome(self, env: EnvArrays, params: NamedTuple, out: StepOut) -> None:
        """Everything one control step decides, after the physics moved the envs (compiled)."""
        raise NotImplementedError

    def genome_features(self, genomes: list) -> np.ndarray:
        """(N, k) the features of the bodies this task observes (``EnvArrays.features``); none by default."""
        return np.zeros((len(genomes), 0))

    def scan_at(self, plan, cfg: TaskConfig) -> int | None:
        """The first observation column of a terrain height scan (``walk.scan_heights``), None: no scan."""
        return None

    def history(self, plan, cfg: TaskConfig) -> History | None:
        """Where the observation repeats earlier control steps; None: it does not (the default)."""
        return None

    def observation_mirror(self, plan, cfg: TaskConfig) -> tuple[np.ndarray, np.ndarray] | None:
        """(perm, sign): the observation of a body's left-right mirror image is ``sign * obs[perm]``; None: this task
        does not say (the default), so ``ppo.mirror_coef`` refuses it."""
        return None

    def plugin_weights(self, cfg: TaskConfig) -> np.ndarray:
        """The weights of the plug-in reward terms evaluated after the kernel (none by default)."""
        return np.zeros(0)

    def add_plugin_terms(self, env: EnvArrays, flags: np.ndarray, control_dt: float, weights: np.ndarray,
                         values: np.ndarray) -> None:
        """Add the plug-in terms' weighted values to values (N, 1 + terms) after the kernel's (flags (N, 5))."""
