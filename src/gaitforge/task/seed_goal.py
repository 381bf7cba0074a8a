"""The seed's task (``task.kind: seed``): reach the goal, paid per metre of approach, as pure batched functions.

Nothing here steps physics: the simulator hands over joint positions and velocities
and the floor-contact sensors; these functions turn them into observations, reward
terms and episode ends.  Shapes carry a leading batch axis N.  The per-step work is
compiled with numba (``step_outcome``: one pass over the N envs); its numbers are those of the
numpy code it replaced, bit for bit.

Observation layout (``observation_structure(plan)``; the quadruped's 92 floats below), world frame
x forward / y left / z up unless said:

| index  | meaning                                            | unit     |
|--------|----------------------------------------------------|----------|
| 0-2    | torso position                                     | m        |
| 3-5    | torso linear velocity                              | m/s      |
| 6-8    | torso angular velocity, in the torso's own frame   | rad/s    |
| 9-11   | goal position (z = 0)                              | m        |
| 12-14  | forward vector (torso x axis)                      | unit     |
| 15-17  | up vector (torso z axis)                           | unit     |
| 18-20  | horizontal direction from torso to goal            | unit     |
| 21     | horizontal distance to goal                        | m        |
| 22-54  | hinge angles, 11 parts x (x, y, z), the plan's actuated_parts order | rad |
| 55-87  | hinge velocities, same order                       | rad/s    |
| 88-91  | lower leg touches floor: FL, FR, BL, BR            | 0 or 1   |

Reward per step = sum of the terms in ``info["reward_terms"]``:

- ``progress`` = progress_scale * (previous distance - distance)   (25 per m by default)
- ``goal``     = goal_bonus on the step the torso is within goal_radius (ends the episode)
- ``torque``   = -torque_cost * mean(action^2), on the unscaled action in [-1, 1]
- ``fall``     = -fall_penalty on the step head or torso touches the floor (ends the episode;
  a fall on the same step as arrival counts as a fall, without the bonus)   (100 by default).
  With ``max_tilt_deg`` below 180, a torso tilted further than that from upright is a fall too,
  and with ``min_height_frac`` above 0 a torso lower than that fraction of its height at reset
  (both off by default, as in the seed: see ``base.TaskConfig``).

Scores on the seed's scale (default weights, goal 15 m away, 6 m radius, 20 s limit):
standing still earns about -0.01 * 500 * mean(a^2), between 0 and -5; falling at once
earns about -100; lunging 2 m and falling about -50; walking straight to the goal earns
25 * 9 + 100 = 325.  A mean return above 0 needs most episodes to end upright and ahead; with a fall penalty of 50 a
2 m lunge-and-fall scored about 0 and passed lesson 1 falling every time.
"""


from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, NamedTuple

import numpy as np
from numba import njit

from ..body.plan import BodyPlan
from ..config import need
from .base import Task, TaskConfig
from .common import EnvArrays, StepOut, end_step, floor_contacts, goal_distance, torso_rotation

REWARD_TERMS = ("progress", "goal", "torque", "fall")


@dataclass(frozen=True)
class SeedGoalConfig(TaskConfig):
    """The seed's task: its reward weights, and the seed's episode limit and health rule (no tilt or height rule)."""

    kind: ClassVar[str] = "seed"
    max_episode_steps: int = 500  #: 20 s at 25 Hz
    max_tilt_deg: float = 180.0
    min_height_frac: float = 0.0
    progress_scale: float = 25.0  #: reward per metre of approach
    goal_bonus: float = 100.0  #: reward on arrival
    #: when head or torso touches the floor: 4 m of progress, so a lunge-and-fall cannot pass a 0 mark
    fall_penalty: float = 100.0
    torque_cost: float = 0.01  #: penalty weight on mean(action^2)

    def check(self, key: str) -> None:
        super().check(key)
        for k in ("goal_bonus", "fall_penalty", "torque_cost", "progress_scale"):
            need(getattr(self, k) >= 0, f"{key}.{k}", getattr(self, k), "must be >= 0")


class SeedParams(NamedTuple):
    """The numbers ``step_outcome`` takes from a ``SeedGoalConfig``."""

    cos_max_tilt: float  #: cos of max_tilt_deg; -2: no tilt rule
    min_height_frac: float
    max_steps: int
    progress_scale: float
    goal_radius: float
    goal_bonus: float
    fall_penalty: float
    torque_cost: float  #: per action dimension: the config's torque_cost / nu


def observation_size(plan: BodyPlan) -> int:
    """Length of the observation of a body of ``plan`` (92 for the quadruped)."""
    return 22 + 2 * plan.n_joints + len(plan.feet)


def observation_structure(plan: BodyPlan) -> dict[str, slice]:
    """name -> slice of the observation vector (the Gymnasium ``observation_structure`` idea)."""
    nj = plan.n_joints
    return {
        "torso_pos": slice(0, 3),
        "torso_vel": slice(3, 6),
        "torso_angvel": slice(6, 9),
        "goal_pos": slice(9, 12),
        "forward": slice(12, 15),
        "up": slice(15, 18),
        "goal_dir": slice(18, 21),
        "goal_dist": slice(21, 22),
        "joint_pos": slice(22, 22 + nj),
        "joint_vel": slice(22 + nj, 22 + 2 * nj),
        "foot_contact": slice(22 + 2 * nj, observation_size(plan)),
    }


@njit(cache=True)
def _observe_row(env, i: int, dist: float, out) -> None:
    """Env i's observation (see the module table) into out (observation_size,) float32; dist = its goal distance."""
    qpos, qvel, feet = env.qpos[i], env.qvel[i], env.feet[i]
    gx, gy = env.goal[i, 0], env.goal[i, 1]
    out[0] = qpos[0]
    out[1] = qpos[1]
    out[2] = qpos[2]
    for k in range(6):
        out[3 + k] = qvel[k]
    out[9] = gx
    out[10] = gy
    out[11] = 0.0
    r00, _, r02, r10, _, r12, r20, _, r22 = torso_rotation(qpos)
    out[12] = r00  # forward: the torso's x axis
    out[13] = r10
    out[14] = r20
    out[15] = r02  # up: its z axis
    out[16] = r12
    out[17] = r22
    r = max(dist, 1e-9)
    out[18] = (gx - qpos[0]) / r
    out[19] = (gy - qpos[1]) / r
    out[20] = 0.0
    out[21] = dist
    nj = qpos.shape[0] - 7
    for k in range(nj):
        out[22 + k] = qpos[7 + k]
        out[22 + nj + k] = qvel[6 + k]
    for k in range(feet.shape[0]):
        out[22 + 2 * nj + k] = feet[k]


@njit(cache=True)
def observe(env, obs) -> None:
    """Observations (n, observation_size) float32 of the envs of ``env`` into obs."""
    for i in range(env.qpos.shape[0]):
        _observe_row(env, i, goal_distance(env.qpos[i], env.goal[i, 0], env.goal[i, 1]), obs[i])


@njit(cache=True)
def step_outcome(env, p, out) -> None:
    """Everything one control step decides, for N envs at once, after the physics moved them.

    env: ``EnvArrays`` (dist and steps in and out, feet out); p: ``SeedParams``; out: ``StepOut`` with
    values (N, 5): the reward, then the terms in REWARD_TERMS order.  cos_max_tilt > -1 and
    min_height_frac > 0 switch the posture rules on.
    """
    for i in range(env.qpos.shape[0]):
        q = env.qpos[i]
        fell = floor_contacts(env.sens[i], env.feet_adr, env.fall_adr, env.feet[i])
        if p.cos_max_tilt > -1.0 and torso_rotation(q)[8] < p.cos_max_tilt:  # up_z = cos(tilt)
            fell = True
        if p.min_height_frac > 0.0 and q[2] < p.min_height_frac * env.start_z[i]:
            fell = True
        d = goal_distance(q, env.goal[i, 0], env.goal[i, 1])
        progress = 0.0
        torque = 0.0
        ok = not env.unstable[i]
        if ok:
            progress = p.progress_scale * (env.dist[i] - d)
            torque = -p.torque_cost * env.action_sq[i]
        else:
            fell = False
        env.dist[i] = d
        reached = ok and not fell and d <= p.goal_radius
        bonus = p.goal_bonus if reached else 0.0
        penalty = -p.fall_penalty if fell else 0.0
        out.values[i, 1] = progress
        out.values[i, 2] = bonus
        out.values[i, 3] = torque
        out.values[i, 4] = penalty
        out.values[i, 0] = progress + bonus + torque + penalty
        end_step(env, out, i, reached, fell, ok, p.max_steps)
        _observe_row(env, i, d, out.obs[i])


class SeedGoal(Task):
    """The seed's task: world-frame observation, reward per metre of approach, falls on head or torso contact."""

    name = "seed"
    Config = SeedGoalConfig
    whole_episodes = False

    def allows(self, world) -> bool:
        return not (world.terrain or world.medium)  # it measures height from, and falls on, a dry flat floor

    def reward_terms(self) -> tuple[str, ...]:
        return REWARD_TERMS

    def observation_size(self, plan, cfg) -> int:
        return observation_size(plan)

    def observation_structure(self, plan, cfg) -> dict[str, slice]:
        return observation_structure(plan)

    def params(self, cfg: SeedGoalConfig, control_dt: float, nu: int) -> SeedParams:
        cos_tilt = float(np.cos(np.radians(cfg.max_tilt_deg))) if cfg.max_tilt_deg < 180.0 else -2.0
        return SeedParams(cos_tilt, float(cfg.min_height_frac), int(cfg.max_episode_steps), float(cfg.progress_scale),
                          float(cfg.goal_radius), float(cfg.goal_bonus), float(cfg.fall_penalty),
                          float(cfg.torque_cost) / nu)

    def observe(self, env: EnvArrays, params, obs: np.ndarray) -> None:
        observe(env, obs)

    def outcome(self, env: EnvArrays, params, out: StepOut) -> None:
        step_outcome(env, params, out)


TASK = SeedGoal()
