"""One quadruped walking to a goal, as a Gymnasium env (registered as ``gaitforge/GoalReach-v0``).

A thin adapter over the backend (``sim.backend``, MuJoCo's ``GoalReachBatch``) with N = 1, so the env and the population's
VecEnv run exactly the same physics and task code.  ``gym.make("gaitforge/GoalReach-v0", ...)``
goes through ``gaitforge.envs.make_goal_reach``, which reads presets (the default run's task and body by
default), run directories and genome files; this class takes the configs themselves, and has no defaults for
them: ``GoalReachEnv(task=..., body=...)``.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from ..body.builder import BodyConfig
from ..body.genome import Genome
from ..task.base import TaskConfig
from .backend import make_backend


class GoalReachEnv(gym.Env):
    """A body (a plan's genome-defined proportions; the quadruped by default) walks to a goal on a flat arena.

    Observation: the task's (``task.kind``, ``task.kinds``).  'walk': Box(140,) float32 for the quadruped, egocentric,
    laid out in ``gaitforge.task.walk`` (``observation_structure(plan)``): height, body-frame velocities,
    gravity, goal distance and bearing, hinge angles and velocities, the previous action, foot contacts
    and the body's genome, then with ``task.height_scan`` 12 terrain heights around the torso (152 in all), then
    with ``task.history`` H the body's columns of the H previous control steps (113 each).
    'seed': Box(92,) float32 in world frame (``gaitforge.task.seed_goal``).

    Action: Box(plan.action_size,) in [-1, 1] (33 for the quadruped): per actuated part (head, neck,
    tail, 8 leg parts) and axis, a
    torque (``joint_motor``, ``limb_torque``: times T * area / ref_area, N m), a target angle
    (``pd_target``, and ``muscle`` with a stretch reflex, ``body.muscle_reflex_kp`` > 0) or the pull of the
    hinge's agonist (a > 0) or antagonist (a < 0) muscle above its resting tone (``muscle``); see
    ``body.builder``.

    Reward: the sum of ``info["reward_terms"]`` (the task module lists them and their weights).

    Episode end: terminated on reaching the goal radius or on falling (head or torso on the floor;
    for 'walk' also a torso tilted or sunk past the task's limits); truncated after
    ``max_episode_steps`` or when the simulation goes unstable (``info["unstable"] = True``: NaN, a
    MuJoCo divergence reset, or speeds over 1e3).

    Args:
        task: the task's config (a ``task.kinds`` kind's ``Config``: the lesson, episode limits, weights).
        body: how the genome becomes a creature (``body.builder.BodyConfig``: plan, actuation, T).
        genome: body proportions (the default body of ``body.plan`` if None); must be valid.
        seed: seeds resets (also via ``reset(seed=...)``).
        render_mode: None or 'rgb_array' (offscreen, needs MUJOCO_GL=egl or osmesa without a screen).
        world: the world (``world.kinds.make_world``; None: flat).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(self, *, task: TaskConfig, body: BodyConfig, genome: Genome | None = None, seed: int | None = None,
                 render_mode: str | None = None, width: int = 640, height: int = 480, world=None):
        self.body_cfg = body
        self.genome = genome or Genome.default(self.body_cfg.body_plan())
        self.task_cfg = task
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self._size = (height, width)
        self._renderer = None
        self.backend = make_backend([self.genome], self.body_cfg, self.task_cfg, nthread=0, seed=seed, world=world)
        self.metadata = {**self.metadata, "render_fps": round(1.0 / (self.task_cfg.frame_skip * self.dt_physics))}
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self.backend.obs_size,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (self.backend.nu,), np.float32)
        self._episode_return = 0.0

    @property
    def dt_physics(self) -> float:
        return float(self.backend.model(0).opt.timestep)

    @property
    def dt(self) -> float:
        """Control period (s)."""
        return self.task_cfg.frame_skip * self.dt_physics

    @property
    def model(self):
        """The body's ``mujoco.MjModel``."""
        return self.backend.model(0)

    @property
    def data(self):
        """A ``mujoco.MjData`` at the env's current state (positions, velocities, forward kinematics done);
        a copy kept in step with the batch: writing to it does not move the simulation."""
        return self.backend.data(0)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.backend.seed(seed)
        obs = self.backend.reset_env(0)
        if self._renderer is not None and self.backend.world.terrain:
            self._renderer.refresh_hfields()  # this episode's terrain
        self._episode_return = 0.0
        return obs, {"goal": self.backend.goal_position(0), "distance": self.backend.goal_distance(0)}

    def step(self, action):
        a = np.asarray(action, dtype=np.float64)
        if a.size != self.backend.nu:
            raise ValueError(f"action must hold {self.backend.nu} numbers (shape ({self.backend.nu},)), got shape {a.shape}")
        r = self.backend.step(a.reshape(1, -1))
        reward = float(r.reward[0])
        self._episode_return += reward
        info = {
            "reward_terms": {k: float(v[0]) for k, v in r.terms.items()},
            "reached_goal": bool(r.reached[0]), "fell": bool(r.fell[0]), "unstable": bool(r.unstable[0]),
            "distance": self.backend.goal_distance(0), "episode_return": self._episode_return,
        }
        return r.obs[0], reward, bool(r.terminated[0]), bool(r.truncated[0]), info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from ..render import Renderer  # imported lazily: needs an OpenGL backend
        if self._renderer is None:
            self._renderer = Renderer(self.model, *self._size)
        return self._renderer.frame(self.backend.data(0))

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.backend.close()
