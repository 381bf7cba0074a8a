"""One quadruped walking to a goal, as a Gymnasium env (registered as ``gaitforge/GoalReach-v0``).

A thin adapter over ``GoalReachBatch`` with N = 1, so the env and the population's
VecEnv run exactly the same physics and task code.  ``gym.make("gaitforge/GoalReach-v0", ...)``
goes through ``gaitforge.envs.make_goal_reach``, which reads presets, run directories and
genome files; this class takes the configs themselves.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from ..body.builder import BodyConfig
from ..body.genome import Genome
from ..task import goal_reach
from .batch import GoalReachBatch


class GoalReachEnv(gym.Env):
    """A quadruped (genome-defined proportions) walks to a goal on a flat arena.

    Observation: the task's (``task.kind``).  'walk': Box(140,) float32, egocentric, laid out in
    ``gaitforge.task.walk`` (``OBSERVATION_STRUCTURE``): height, body-frame velocities, gravity,
    goal distance and bearing, hinge angles and velocities, the previous action, foot contacts and
    the body's genome.  'seed': Box(92,) float32 in world frame (``gaitforge.task.goal_reach``).

    Action: Box(33,) in [-1, 1]: per actuated part (head, neck, tail, 8 leg parts) and axis, a
    torque (``joint_motor``, ``limb_torque``: times T * area / ref_area, N m) or a target angle
    (``pd_target``); see ``body.builder``.

    Reward: the sum of ``info["reward_terms"]`` (the task module lists them and their weights).

    Episode end: terminated on reaching the goal radius or on falling (head or torso on the floor;
    for 'walk' also a torso tilted or sunk past the task's limits); truncated after
    ``max_episode_steps`` or when the simulation goes unstable (``info["unstable"] = True``: NaN, a
    MuJoCo divergence reset, or speeds over 1e3).

    Args:
        genome: body proportions (default body if None); must be valid.
        torque_multiplier: the seed's T.
        actuation: 'joint_motor' or 'limb_torque'.
        goal_distance, max_goal_angle, goal_radius: the lesson (m, deg, m).
        max_episode_steps, frame_skip: episode length and control period (x 0.01 s).
        seed: seeds resets (also via ``reset(seed=...)``).
        render_mode: None or 'rgb_array' (offscreen, needs MUJOCO_GL=egl or osmesa without a screen).
        world: the world (``world.kinds.make_world``; None: flat).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(self, genome: Genome | None = None, torque_multiplier: float = 250.0,
                 actuation: str = "joint_motor", goal_distance: float = 15.0, max_goal_angle: float = 0.0,
                 goal_radius: float = 6.0, max_episode_steps: int = 500, frame_skip: int = 4,
                 seed: int | None = None, render_mode: str | None = None, width: int = 640, height: int = 480,
                 task: goal_reach.TaskConfig | None = None, body: BodyConfig | None = None, world=None):
        self.genome = genome or Genome.default()
        self.body_cfg = body or BodyConfig(actuation=actuation, torque_multiplier=torque_multiplier)
        self.task_cfg = task or goal_reach.TaskConfig(goal_distance=goal_distance, max_goal_angle=max_goal_angle,
                                             goal_radius=goal_radius, max_episode_steps=max_episode_steps,
                                             frame_skip=frame_skip)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self._size = (height, width)
        self._renderer = None
        self.batch = GoalReachBatch([self.genome], self.body_cfg, self.task_cfg, nthread=0, seed=seed, world=world)
        self.metadata = {**self.metadata, "render_fps": round(1.0 / (self.task_cfg.frame_skip * self.dt_physics))}
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self.batch.obs_size,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (self.batch.nu,), np.float32)
        self._episode_return = 0.0

    @property
    def dt_physics(self) -> float:
        return float(self.batch.models[0].opt.timestep)

    @property
    def dt(self) -> float:
        """Control period (s)."""
        return self.task_cfg.frame_skip * self.dt_physics

    @property
    def model(self):
        """The body's ``mujoco.MjModel``."""
        return self.batch.models[0]

    @property
    def data(self):
        """A ``mujoco.MjData`` at the env's current state (positions, velocities, forward kinematics done);
        a copy kept in step with the batch: writing to it does not move the simulation."""
        return self.batch.data(0)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.batch.seed(seed)
        obs = self.batch.reset_env(0)
        if self._renderer is not None and self.batch.world.terrain:
            self._renderer.refresh_hfields()  # this episode's terrain
        self._episode_return = 0.0
        return obs, {"goal": self.batch.goal[0].copy(), "distance": float(self.batch.dist[0])}

    def step(self, action):
        a = np.asarray(action, dtype=np.float64)
        if a.size != self.batch.nu:
            raise ValueError(f"action must hold {self.batch.nu} numbers (shape ({self.batch.nu},)), got shape {a.shape}")
        r = self.batch.step(a.reshape(1, -1))
        reward = float(r.reward[0])
        self._episode_return += reward
        info = {
            "reward_terms": {k: float(v[0]) for k, v in r.terms.items()},
            "reached_goal": bool(r.reached[0]), "fell": bool(r.fell[0]), "unstable": bool(r.unstable[0]),
            "distance": float(self.batch.dist[0]), "episode_return": self._episode_return,
        }
        return r.obs[0], reward, bool(r.terminated[0]), bool(r.truncated[0]), info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from ..render import Renderer  # imported lazily: needs an OpenGL backend
        if self._renderer is None:
            self._renderer = Renderer(self.model, *self._size)
        return self._renderer.frame(self.batch.data(0))

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self.batch.close()
