"""What every task shares: the arrays a backend hands its kernels, the torso's axes, floor contacts, goals.

A task's compiled kernels take the per-env arrays as one ``EnvArrays`` and write into one ``StepOut``
(numba takes NamedTuples of arrays): shapes carry a leading batch axis N.  Frames: world x forward,
y left, z up; quaternions (w, x, y, z) as MuJoCo's free joint keeps them (qpos[3:7]).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit


class EnvArrays(NamedTuple):
    """One control step's per-env arrays, leading axis N (views of the backend's own: kernels write some)."""

    qpos: np.ndarray  #: (N, nq) at the end of the step, free joint first (torso x, y, z, quaternion)
    qvel: np.ndarray  #: (N, nv)
    xy_before: np.ndarray  #: (N, 2) torso x, y at the step's start
    sens: np.ndarray  #: (N, nsensordata) contact sensors (an unstable env's read as 0)
    feet_adr: np.ndarray  #: (feet,) sensor addresses of the feet's floor contacts
    fall_adr: np.ndarray  #: (k,) sensor addresses of the fall parts' floor contacts
    goal: np.ndarray  #: (N, 2) m, world frame
    dist: np.ndarray  #: (N,) horizontal goal distance: the previous in, the new out
    ctrl: np.ndarray  #: (N, nu) the clipped action applied, each in [-1, 1]
    action_sq: np.ndarray  #: (N,) ctrl's sum of squares (numpy's einsum: its sum order is not ours to copy)
    unstable: np.ndarray  #: (N,) bool: the step diverged (such an env earns nothing and neither reaches nor falls)
    steps: np.ndarray  #: (N,) int64 control steps in the episode, += 1 by the outcome
    start_z: np.ndarray  #: (N,) m, torso height over the terrain at reset
    ground: np.ndarray  #: (N,) m, terrain height under each torso now (0 on the flat floor)
    last_action: np.ndarray  #: (N, nu) the previous action (a task that observes it writes ctrl here)
    features: np.ndarray  #: (N, k) the body's features a task observes (``Task.genome_features``)
    feet: np.ndarray  #: (N, feet) 0/1 floor contact, written by the outcome


class StepOut(NamedTuple):
    """What a task's outcome kernel writes for N envs."""

    obs: np.ndarray  #: (N, observation_size) float32
    values: np.ndarray  #: (N, 1 + terms): the reward, then each reward term (weighted) in the task's order
    flags: np.ndarray  #: (N, 4) bool: reached, fell, terminated, truncated


@njit(cache=True)
def torso_rotation(q):
    """The rotation matrix (r00, r01, r02, r10, r11, r12, r20, r21, r22) of a qpos row's torso quaternion
    q[3:7] = (w, x, y, z): columns are the torso's x (forward), y (left) and z (up) axes in world frame."""
    w, x, y, z = q[3], q[4], q[5], q[6]
    return (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
            2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
            2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y))


# Forward (x) and up (z) axes of a unit quaternion q = (w, x, y, z) are linear in the outer
# product q q^T (16 entries) plus a constant (``torso_rotation``'s first and last columns).
# One matmul does all N at once.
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


def heading(qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The horizontal unit heading (fx, fy), each (N, 1), of the torsos of qpos (N, >= 7); the world's x where the
    torso's x axis is vertical."""
    w, x, y, z = qpos[:, 3:4], qpos[:, 4:5], qpos[:, 5:6], qpos[:, 6:7]
    fx, fy = 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z)  # the torso's x axis, horizontal part
    hn = np.hypot(fx, fy)
    up = hn < 1e-9
    return np.where(up, 1.0, fx / np.where(up, 1.0, hn)), np.where(up, 0.0, fy / np.where(up, 1.0, hn))


@njit(cache=True)
def floor_contacts(sens, feet_adr, fall_adr, feet) -> bool:
    """One env's foot contacts into feet (feet,) 0/1 from its contact sensors sens (nsensordata,); True if a
    fall part (head or torso) touches the floor."""
    for k in range(feet_adr.shape[0]):
        feet[k] = 1.0 if sens[feet_adr[k]] > 0 else 0.0
    fell = False
    for k in range(fall_adr.shape[0]):
        if sens[fall_adr[k]] > 0:
            fell = True
    return fell


@njit(cache=True)
def end_step(env, out, i: int, reached: bool, fell: bool, ok: bool, max_steps: int) -> None:
    """Count env i's step and write its flags (reached, fell, terminated, truncated): the episode ends on arrival
    or a fall, and is cut at max_steps or on an unstable step (not ok) unless it ended."""
    env.steps[i] += 1
    terminated = reached or fell
    out.flags[i, 0] = reached
    out.flags[i, 1] = fell
    out.flags[i, 2] = terminated
    out.flags[i, 3] = (env.steps[i] >= max_steps or not ok) and not terminated


@njit(cache=True)
def goal_distance(q, gx: float, gy: float) -> float:
    """Horizontal torso-to-goal distance (m) of one env, from its qpos row."""
    dx = gx - q[0]
    dy = gy - q[1]
    return math.sqrt(dx * dx + dy * dy)


def sample_goal(cfg, start_xy: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A goal (2,) at the lesson's goal_distance from start_xy, within +-max_goal_angle of the +x axis."""
    ang = np.radians(rng.uniform(-cfg.max_goal_angle, cfg.max_goal_angle)) if cfg.max_goal_angle > 0 else 0.0
    return start_xy + cfg.goal_distance * np.array([np.cos(ang), np.sin(ang)])
