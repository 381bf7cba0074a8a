"""The goal-reaching task as pure, batched functions (N environments at once).

Nothing here steps physics: the simulator hands over joint positions and velocities
and the floor-contact sensors; these functions turn them into observations, reward
terms and episode ends.  Shapes carry a leading batch axis N.  The per-step work is
compiled with numba (``step_outcome``: one pass over the N envs, where numpy took ~70
calls on small arrays, ~0.1 ms a step at N = 10); its numbers are those of the numpy
code it replaced, bit for bit on a 60 k-step training run.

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
  (both off by default, as in the seed: see ``TaskConfig``).

Scores on the seed's scale (default weights, goal 15 m away, 6 m radius, 20 s limit):
standing still earns about -0.01 * 500 * mean(a^2), between 0 and -5; falling at once
earns about -100; lunging 2 m and falling about -50; walking straight to the goal earns
25 * 9 + 100 = 325.  A mean return above 0 needs most episodes to end upright and ahead.
With a 50 penalty a 2 m lunge-and-fall scored about 0 and passed lesson 1 at 100 % falls
(measured); 100 also stopped the falls sooner (73 % falls at 145 k steps, against 99 % at 275 k with 50).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from ..body.plan import BodyPlan

REWARD_TERMS = ("progress", "goal", "torque", "fall")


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


TASK_KINDS = ("walk", "seed")


@dataclass(frozen=True)
class TaskConfig:
    """One lesson of the goal-reaching task plus the reward weights and episode limits.

    ``kind`` picks the reward, observation and health rules: 'walk' (``task.walk``, the
    default preset's) or 'seed' (this module's, the seed's presets).  ``progress_scale``,
    ``goal_bonus``, ``fall_penalty`` and ``torque_cost`` weigh the seed's terms;
    ``rewards`` and ``target_speed`` the walking task's.
    """

    goal_distance: float = 15.0  #: m from the start to the goal
    max_goal_angle: float = 0.0  #: deg; the goal is drawn uniformly within +-this of the forward axis
    goal_radius: float = 6.0  #: m; arriving within it ends the episode with the bonus
    max_episode_steps: int = 500  #: control steps before truncation (20 s at 25 Hz)
    frame_skip: int = 4  #: physics steps per control step
    progress_scale: float = 25.0  #: reward per m of approach
    goal_bonus: float = 100.0
    fall_penalty: float = 100.0  #: 4 m of progress: a lunge-and-fall cannot pass a 0 threshold
    torque_cost: float = 0.01
    reset_noise: float = 0.02  #: uniform noise (rad, rad/s) on hinge angles and velocities at reset
    #: deg; a torso whose up axis tilts further than this from the world's up has fallen (180 = never).
    #: The seed counted only head or torso contact: long-legged bodies then learned to tip over onto
    #: their legs (torso pitched 60-90 deg, off the floor), bank the progress and lie still.
    max_tilt_deg: float = 180.0
    #: a torso lower than this fraction of its height at reset has fallen (0 = never): tilting alone
    #: left the exploit of lunging and then sinking onto the legs (torso at 0.33 of its height, measured)
    min_height_frac: float = 0.0
    kind: str = "seed"  #: 'walk' or 'seed'
    target_speed: float = 1.0  #: walk: m/s, the speed the walk term pays most for
    rewards: tuple[tuple[str, float], ...] = ()  #: walk: (term, weight) pairs over walk.WEIGHTS
    relief: float = 1.0  #: the lesson's share of a graded world's relief (curriculum.Lesson.relief)
    relief_spread: float = 0.0  #: each episode's relief is uniform in [relief - relief_spread, relief]
    height_scan: bool = False  #: walk: observe the terrain's heights around the torso (walk.SCAN_POINTS)
    #: walk: m, the largest goal distance the observation shows (0: none); a farther goal reads as this far
    goal_obs_max: float = 0.0

    def at_full_relief(self) -> "TaskConfig":
        """This task in the world as configured: relief 1, no spread (what eval and the worlds page show)."""
        return replace(self, relief=1.0, relief_spread=0.0)

    def __post_init__(self) -> None:
        checks = {
            "goal_distance": self.goal_distance > 0, "goal_radius": self.goal_radius > 0,
            "max_goal_angle": 0 <= self.max_goal_angle <= 180, "max_episode_steps": self.max_episode_steps >= 1,
            "frame_skip": self.frame_skip >= 1, "torque_cost": self.torque_cost >= 0,
            "goal_bonus": self.goal_bonus >= 0, "fall_penalty": self.fall_penalty >= 0,
            "reset_noise": self.reset_noise >= 0, "max_tilt_deg": 0 < self.max_tilt_deg <= 180,
            "min_height_frac": 0 <= self.min_height_frac < 1, "relief": 0 <= self.relief <= 1,
            "relief_spread": 0 <= self.relief_spread <= self.relief,
            "goal_obs_max": self.goal_obs_max >= 0 and math.isfinite(self.goal_obs_max),
        }
        for k, ok in checks.items():
            if not ok:
                raise ValueError(f"task.{k} out of range: {getattr(self, k)!r}")
        if self.kind not in TASK_KINDS:
            raise ValueError(f"task.kind must be one of {list(TASK_KINDS)}, got {self.kind!r}")
        if self.height_scan and self.kind != "walk":
            raise ValueError("task.height_scan needs task.kind 'walk' (the seed's observation has no scan)")
        if not (self.target_speed > 0 and math.isfinite(self.target_speed)):
            raise ValueError(f"task.target_speed out of range: {self.target_speed!r}")
        from .walk import WEIGHTS
        for name, w in self.rewards:
            if name not in WEIGHTS:
                raise ValueError(f"task.rewards.{name}: unknown reward term (known: {', '.join(WEIGHTS)})")
            if not (w >= 0 and math.isfinite(w)):
                raise ValueError(f"task.rewards.{name}={w!r}: a weight must be a finite number >= 0")

    def with_lesson(self, distance: float, angle: float, radius: float) -> "TaskConfig":
        from dataclasses import replace
        return replace(self, goal_distance=float(distance), max_goal_angle=float(angle), goal_radius=float(radius))


# Forward (x) and up (z) axes of a unit quaternion q = (w, x, y, z) are linear in the outer
# product q q^T (16 entries) plus a constant: fwd = (1 - 2(y^2 + z^2), 2(xy + wz), 2(xz - wy)),
# up = (2(xz + wy), 2(yz - wx), 1 - 2(x^2 + y^2)).  One matmul does all N at once.
_AXES_MAP = np.zeros((16, 6))
_AXES_CONST = np.array([1.0, 0, 0, 0, 0, 1.0])
for _col, _terms in enumerate((
        [(2, 2, -2), (3, 3, -2)], [(1, 2, 2), (0, 3, 2)], [(1, 3, 2), (0, 2, -2)],
        [(1, 3, 2), (0, 2, 2)], [(2, 3, 2), (0, 1, -2)], [(1, 1, -2), (2, 2, -2)])):
    for _i, _j, _c in _terms:
        _AXES_MAP[4 * _i + _j, _col] = _c


def quat_axes(quat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward (x) and up (z) axes in world frame of (N, 4) unit quaternions (w, x, y, z)."""
    fu = (quat[:, :, None] * quat[:, None, :]).reshape(-1, 16) @ _AXES_MAP + _AXES_CONST
    return fu[:, 0:3], fu[:, 3:6]


@njit(cache=True)
def _observe_row(qpos, qvel, feet, gx: float, gy: float, dist: float, out) -> None:
    """One observation row (see the module table) into out (observation_size,) float32; dist = horizontal goal distance."""
    out[0] = qpos[0]
    out[1] = qpos[1]
    out[2] = qpos[2]
    for k in range(6):
        out[3 + k] = qvel[k]
    out[9] = gx
    out[10] = gy
    out[11] = 0.0
    # Forward (x) and up (z) axes of the torso quaternion (w, x, y, z).
    w, x, y, z = qpos[3], qpos[4], qpos[5], qpos[6]
    out[12] = 1.0 - 2.0 * (y * y + z * z)
    out[13] = 2.0 * (x * y + w * z)
    out[14] = 2.0 * (x * z - w * y)
    out[15] = 2.0 * (x * z + w * y)
    out[16] = 2.0 * (y * z - w * x)
    out[17] = 1.0 - 2.0 * (x * x + y * y)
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
def _goal_distance(qpos, gx: float, gy: float) -> float:
    """Horizontal torso-to-goal distance (m) of one env, from its qpos (nq,)."""
    dx = gx - qpos[0]
    dy = gy - qpos[1]
    return math.sqrt(dx * dx + dy * dy)


@njit(cache=True)
def _observe(qpos, qvel, feet, goal, out) -> None:
    for i in range(qpos.shape[0]):
        _observe_row(qpos[i], qvel[i], feet[i], goal[i, 0], goal[i, 1], _goal_distance(qpos[i], goal[i, 0], goal[i, 1]),
                     out[i])


def observe(qpos: np.ndarray, qvel: np.ndarray, feet: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Observations (N, observation_size) float32; see the module table.  qpos (N, 7 + hinges), qvel
    (N, 6 + hinges), feet (N, feet) 0/1, goal (N, 2)."""
    out = np.empty((qpos.shape[0], 22 + 2 * (qpos.shape[1] - 7) + feet.shape[1]), dtype=np.float32)
    _observe(qpos, qvel, feet, goal, out)
    return out


@njit(cache=True)
def floor_contacts(sens, feet_adr, fall_adr, feet) -> bool:
    """One env's foot contacts into feet (4,) 0/1 from its contact sensors sens (nsensordata,); True if a
    fall part (head or torso) touches the floor."""
    for k in range(feet_adr.shape[0]):
        feet[k] = 1.0 if sens[feet_adr[k]] > 0 else 0.0
    fell = False
    for k in range(fall_adr.shape[0]):
        if sens[fall_adr[k]] > 0:
            fell = True
    return fell


@njit(cache=True)
def step_outcome(qpos, qvel, sens, feet_adr, fall_adr, goal, dist, action_sq, unstable, steps, start_z,
                 cos_max_tilt: float, min_height_frac: float, max_steps: int, progress_scale: float,
                 goal_radius: float, goal_bonus: float, fall_penalty: float, torque_cost: float,
                 feet, obs, reward, terms, flags) -> None:
    """Everything one control step decides, for N envs at once, after the physics moved them.

    In: qpos (N, nq), qvel (N, nv) at the end of the step; sens (N, nsensordata) contact sensors;
    feet_adr (4,), fall_adr (k,) sensor addresses; goal (N, 2); action_sq (N,) the sum of the squared
    actions over their nu dimensions, each in [-1, 1] (numpy's einsum: its sum order is not ours to copy);
    unstable (N,) bool (those earn nothing and neither reach nor fall); start_z (N,) torso
    height at reset.  cos_max_tilt > -1 and min_height_frac > 0 switch the posture rules on;
    torque_cost is per action dimension (the task's torque_cost / nu).
    In and out: dist (N,), the goal distance (previous in, new out); steps (N,) += 1.
    Out: feet (N, feet) 0/1; obs (N, observation_size) float32; reward (N,); terms (N, 4) in REWARD_TERMS
    order; flags (N, 4) bool: reached, fell, terminated, truncated.
    One compiled pass instead of ~70 numpy calls on (N, ~90) arrays (~0.1 ms a step at N = 10).
    """
    for i in range(qpos.shape[0]):
        fell = floor_contacts(sens[i], feet_adr, fall_adr, feet[i])
        if cos_max_tilt > -1.0:  # up_z = cos(tilt) for a unit quaternion
            qx, qy = qpos[i, 4], qpos[i, 5]
            if 1.0 - 2.0 * (qx * qx + qy * qy) < cos_max_tilt:
                fell = True
        if min_height_frac > 0.0 and qpos[i, 2] < min_height_frac * start_z[i]:
            fell = True
        d = _goal_distance(qpos[i], goal[i, 0], goal[i, 1])
        progress = 0.0
        torque = 0.0
        ok = not unstable[i]
        if ok:
            progress = progress_scale * (dist[i] - d)
            torque = -torque_cost * action_sq[i]
        else:
            fell = False
        dist[i] = d
        reached = ok and not fell and d <= goal_radius
        bonus = goal_bonus if reached else 0.0
        penalty = -fall_penalty if fell else 0.0
        terms[i, 0] = progress
        terms[i, 1] = bonus
        terms[i, 2] = torque
        terms[i, 3] = penalty
        reward[i] = progress + bonus + torque + penalty
        steps[i] += 1
        terminated = reached or fell
        flags[i, 0] = reached
        flags[i, 1] = fell
        flags[i, 2] = terminated
        flags[i, 3] = (steps[i] >= max_steps or not ok) and not terminated
        _observe_row(qpos[i], qvel[i], feet[i], goal[i, 0], goal[i, 1], d, obs[i])


def sample_goal(cfg: TaskConfig, start_xy: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A goal (2,) at goal_distance from start_xy, within +-max_goal_angle of the +x axis."""
    ang = np.radians(rng.uniform(-cfg.max_goal_angle, cfg.max_goal_angle)) if cfg.max_goal_angle > 0 else 0.0
    return start_xy + cfg.goal_distance * np.array([np.cos(ang), np.sin(ang)])
