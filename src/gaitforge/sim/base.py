"""The one interface for stepping a population of bodies: what the trainer, gait, video and eval use.

A backend holds N episodes of the task, one body each (any proportions of one body plan), and
steps them together.  ``sim/batch.py``'s ``GoalReachBatch`` (MuJoCo's batch on threads) is the one
implementation; a distributed or GPU one subclasses ``Backend`` and is returned by ``sim.backend.make_backend``.
Callers use only this interface (and the MuJoCo model and data it hands out for drawing).
"""

from __future__ import annotations

import abc
from dataclasses import dataclass

import numpy as np

from ..world.base import World


@dataclass
class StepResult:
    """Outcome of one batched step; every array has leading axis N (the properties are views)."""

    obs: np.ndarray  # (N, obs_size) float32
    values: np.ndarray  # (N, 1 + terms): reward, then the reward terms in term_names order
    flags: np.ndarray  # (N, 5) bool: reached, fell, terminated, truncated, unstable
    term_names: tuple[str, ...] = ()

    @property
    def reward(self) -> np.ndarray:
        return self.values[:, 0]

    @property
    def terms(self) -> dict[str, np.ndarray]:
        """Reward terms by name, each (N,)."""
        return dict(zip(self.term_names, self.values[:, 1:].T))

    @property
    def reached(self) -> np.ndarray:
        return self.flags[:, 0]

    @property
    def fell(self) -> np.ndarray:
        return self.flags[:, 1]

    @property
    def terminated(self) -> np.ndarray:
        """Goal reached or fell."""
        return self.flags[:, 2]

    @property
    def truncated(self) -> np.ndarray:
        """Time limit or unstable simulation."""
        return self.flags[:, 3]

    @property
    def unstable(self) -> np.ndarray:
        return self.flags[:, 4]


class Backend(abc.ABC):
    """N task episodes of N bodies, stepped together.  Env i draws its resets from its own generator."""

    n: int  #: episodes (bodies) stepped together
    obs_size: int  #: length of one observation
    nu: int  #: length of one action (the plan's action_size)
    reward_terms: tuple[str, ...]  #: the names of StepResult.terms
    world: "World"  #: the world the bodies are in (``world.kinds``; flat unless configured)

    # ------------------------------------------------------------------ set-up
    @abc.abstractmethod
    def set_bodies(self, genomes: list) -> None:
        """Swap in new bodies (N may change); every episode must be reset afterwards."""

    @abc.abstractmethod
    def set_task(self, task) -> None:
        """Change the lesson (goals move at each env's next reset)."""

    @abc.abstractmethod
    def seed(self, seed: int | None) -> None:
        """Reseed env i's reset generator from (seed, i)."""

    @abc.abstractmethod
    def rng_states(self) -> list[dict]:
        """The reset generators' states (for checkpoints)."""

    @abc.abstractmethod
    def set_rng_states(self, states: list[dict]) -> None:
        """Restore ``rng_states``."""

    def set_push(self, push) -> None:
        """Shove the torsos at random while stepping (``sim.push.PushConfig``; training only); None: never."""
        if push is not None and push.on:
            raise NotImplementedError(f"{type(self).__name__} cannot push its bodies")

    # ------------------------------------------------------------------ episodes
    @abc.abstractmethod
    def reset_env(self, i: int) -> np.ndarray:
        """Start a new episode for env i; its observation (obs_size,)."""

    @abc.abstractmethod
    def step(self, action: np.ndarray) -> StepResult:
        """Advance every env one control step under actions (N, nu); ended envs are not reset."""

    @abc.abstractmethod
    def observe(self, envs: slice = slice(None)) -> np.ndarray:
        """Observations (n, obs_size) of the envs in ``envs`` (default all N) in their current state, a fresh array."""

    @abc.abstractmethod
    def set_goal(self, i: int, xy: np.ndarray) -> np.ndarray:
        """Move env i's goal to xy (2,) m, world frame, mid-episode (a course's next waypoint): its step count
        restarts, the body keeps its state; its observation (obs_size,) towards the new goal."""

    @abc.abstractmethod
    def reshape(self, genomes: list) -> None:
        """Give every env a new body of the same plan mid-episode (a body that changes shape as it walks): the
        state (pose, velocities, goal, step count) carries over; the observed genome is the new one."""

    @property
    @abc.abstractmethod
    def control_dt(self) -> float:
        """s per control step."""

    # ------------------------------------------------------------------ body state
    @abc.abstractmethod
    def root_pose(self, i: int) -> np.ndarray:
        """Env i's root part (torso): (7,) position (m, world) and orientation quaternion (w, x, y, z), a copy."""

    def root_position(self, i: int) -> np.ndarray:
        """Env i's root part position (3,), m, world frame."""
        return self.root_pose(i)[0:3]

    def ground_height(self, i: int) -> float:
        """Terrain height (m) under env i's root part after its last reset or step (0 on flat ground)."""
        return 0.0

    @abc.abstractmethod
    def foot_contacts(self, i: int) -> np.ndarray:
        """Env i's feet on the floor (feet,) 0/1, as the task observes them, a copy."""

    @abc.abstractmethod
    def goal_position(self, i: int) -> np.ndarray:
        """Env i's goal (2,), m, world frame, a copy."""

    @abc.abstractmethod
    def goal_distance(self, i: int) -> float:
        """Env i's horizontal torso-to-goal distance (m) after its last reset or step."""

    @abc.abstractmethod
    def goal_progress(self, i: int) -> float:
        """How much nearer (m) env i's torso is to its goal than when the goal was set (reset or ``set_goal``)."""

    @abc.abstractmethod
    def terrain_height(self, i: int, x: float, y: float) -> float:
        """Height (m) of env i's terrain, as its last reset made it, at (x, y) m (0 on the flat floor)."""

    # ------------------------------------------------------------------ drawing
    @abc.abstractmethod
    def model(self, i: int):
        """Env i's ``mujoco.MjModel`` (for a renderer or viewer)."""

    @abc.abstractmethod
    def data(self, i: int):
        """A ``mujoco.MjData`` of env i at its current state (poses computed, goal marker placed)."""

    @abc.abstractmethod
    def close(self) -> None:
        """Free threads and buffers (the backend cannot step afterwards)."""
