"""One deterministic episode of a body under a policy, recorded as every MuJoCo body's world pose per control step.

The episode runs on the backend the trainer uses (``sim.backend``, N = 1), so physics, goal and episode ends
are those of training.  Frames: one at the reset and one after each control step, as the video has.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

import numpy as np


@dataclass
class Recording:
    """What one recorded episode holds; arrays have one row per frame (steps + 1) unless said otherwise."""

    model: object  #: the episode's ``mujoco.MjModel`` (body tree, geoms, materials)
    dt: float  #: s per control step (the frames' spacing)
    xpos: np.ndarray  #: (frames, nbody, 3) m, world frame (MuJoCo's ``data.xpos``, z up)
    xquat: np.ndarray  #: (frames, nbody, 4) w, x, y, z (MuJoCo's ``data.xquat``)
    obs: np.ndarray  #: (frames, obs_size) float32: the observation at each frame (the last one is the end's)
    actions: np.ndarray  #: (steps, nu) float64: the action taken after each frame but the last
    goal: np.ndarray  #: (3,) m: the goal's centre on the ground, world frame
    goal_radius: float  #: m
    outcome: str  #: 'reached goal', 'fell', 'unstable simulation' or 'time out'
    ret: float  #: the episode's return

    @property
    def steps(self) -> int:
        return len(self.actions)

    @property
    def times(self) -> np.ndarray:
        """(frames,) s."""
        return np.arange(self.steps + 1) * self.dt


def record(genome, body_cfg, task_cfg, act: Callable[[np.ndarray], np.ndarray], *, seed: int = 0,
           steps: int | None = None, world=None) -> Recording:
    """Play one episode of `genome` under ``act(obs) -> action`` and keep every body's pose at each frame.

    steps: at most this many control steps (default: the task's episode limit; a longer one lifts the limit).
    The episode ends early when the body reaches the goal, falls or the simulation diverges.
    """
    from ..sim.backend import make_backend
    from ..sim.episodes import play

    limit = int(steps) if steps is not None else int(task_cfg.max_episode_steps)
    if limit < 1:
        raise ValueError(f"steps must be >= 1, got {limit}")
    task_cfg = replace(task_cfg, max_episode_steps=max(limit, int(task_cfg.max_episode_steps)))
    sim = make_backend([genome], body_cfg, task_cfg, nthread=0, seed=seed, world=world)
    try:
        xpos, xquat, seen, acts, goal = [], [], [], [], []

        def keep(sim, eps, r) -> None:
            if r is None:  # the goal's centre on the ground of this episode's terrain
                x, y = sim.goal_position(0)
                goal.extend([x, y, sim.terrain_height(0, float(x), float(y))])
            d = sim.data(0)  # poses computed for this frame
            xpos.append(d.xpos.copy())
            xquat.append(d.xquat.copy())
            seen.append(eps.obs[0].copy())

        def logged(obs: np.ndarray) -> np.ndarray:
            a = np.asarray(act(obs), dtype=np.float64).reshape(-1)
            acts.append(a)
            return a

        eps = play(sim, logged, limit=limit, watch=[keep])
        return Recording(sim.model(0), float(sim.control_dt), np.array(xpos), np.array(xquat), np.array(seen),
                         np.array(acts).reshape(len(acts), sim.nu), np.array(goal), float(task_cfg.goal_radius),
                         eps.outcomes[0], float(eps.returns[0]))
    finally:
        sim.close()
