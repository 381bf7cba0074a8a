"""The walking task: reach the goal on foot, with a bounded reward that only walking maximises.

The default task (``task.kind: walk``).  The seed's task (``task.kind: seed``,
``goal_reach.py``) paid 25 per metre of approach and ended on head or torso contact
only, so a tall body could bank a 1-2 m lunge, topple onto its legs and lie there above
every lesson's pass mark.  Here the reward per step is bounded, standing earns nothing,
and an unhealthy body ends its episode.

Observation (egocentric: no world x or y; ``observation_structure(plan)`` gives the slices of any
body plan; the indices below are the quadruped's, 140 in all):

| index   | meaning                                                             | unit   |
|---------|---------------------------------------------------------------------|--------|
| 0       | torso height over the terrain / that at reset                       | 1      |
| 1-3     | torso linear velocity, torso frame                                  | m/s    |
| 4-6     | torso angular velocity, torso frame                                 | rad/s  |
| 7-9     | gravity direction, torso frame (0, 0, -1 when level)                | unit   |
| 10      | horizontal distance to the goal, at most ``goal_obs_max`` (if > 0)  | m      |
| 11-12   | sin, cos of the goal's bearing from the heading (+ = to the left)   | 1      |
| 13-45   | hinge angles from the rest pose, 11 parts x (x, y, z)               | rad    |
| 46-78   | hinge velocities                                                    | rad/s  |
| 79-111  | the previous action                                                 | [-1, 1]|
| 112-115 | lower leg touches floor: FL, FR, BL, BR                             | 0 or 1 |
| 116-139 | the body's genome, log-scale normalised to [-1, 1] (8 sections x 3) | 1      |
| 140-151 | only with ``task.height_scan``: terrain height at ``SCAN_POINTS``   | m      |
|         | (heading frame: x forward, y left, about the torso), less that      |        |
|         | under the torso                                                     |        |

Reward per step = the sum of ``info["reward_terms"]``, each a raw term times its weight
in ``task.rewards`` (``WEIGHTS`` gives the defaults):

- ``walk`` = speed_match * facing, in [0, 1]: ML-Agents Crawler's form.  With v the torso's
  horizontal velocity over the control step and g the unit vector to the goal,
  speed_match = (1 - (min(|v - v* g|, v*) / v*)^2)^2 (1 at v = v* g, 0 when standing or
  moving away) and facing = (cos(bearing) + 1) / 2.  Only approach pays, and a lunge faster
  than 2 v* pays nothing, so its sum over an episode is bounded by about
  1.19 * (distance walked) / (v* dt).
- ``arrival`` = 1 on the step the torso comes within the goal radius (ends the episode).
- ``action`` = -mean(a^2) over the 33 action components.
- ``fall`` = -1 on the step the body becomes unhealthy (ends the episode): head or torso on
  the floor, the torso tilted beyond ``max_tilt_deg``, or lower over the terrain under it than
  ``min_height_frac`` of that at reset.  Small: that the episode ends is the loss.  A step whose
  simulation diverged (it truncates the episode; every other term is 0) costs the same: else a body
  that breaks the physics at once scores 0, above every early walker, and the search breeds for it.
- ``healthy`` = 1 on every step that ends healthy.  Weight 0 by default: a per-step bonus makes
  standing still pay more than walking once episodes are long enough.
- ``retreat`` = -max(0, -v . g) / v*: moving away from the goal costs in proportion.  ``walk`` pays at most
  32/27 (1.185) v . g / v* for approach, so with weight >= 1.185 (the default 1.2) no motion pays more than
  the net distance walked: a torso rocking to and fro on the spot (the biped's exploit, docs/WALKING.md)
  earns nothing.  A run saved before this term existed reads it as weight 0.

These six are computed in the compiled kernel (``step_outcome``).  A term added with
``@reward_term(name, weight)`` is a numpy function of the step (``StepContext`` -> (N,) raw values)
evaluated after it, with its weight under ``task.rewards.<name>``; its weighted value goes into
``info["reward_terms"]`` and the reward, after the six.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from numba import njit

from ..body.genome import Genome
from ..body.plan import BodyPlan
from .goal_reach import floor_contacts

#: The compiled terms, in the kernel's column order.
REWARD_TERMS = ("walk", "arrival", "action", "fall", "healthy", "retreat")
#: Default weight of every reward term, plug-in ones included (``task.rewards`` overrides any of them).
WEIGHTS: dict[str, float] = {"walk": 1.0, "arrival": 10.0, "action": 0.01, "fall": 10.0, "healthy": 0.0,
                             "retreat": 1.2}

_J0 = 13

#: m, the height scan's points (``task.height_scan``) in the heading frame about the torso: x forward, y left.
#: 4 x 3 at 0.5 m, from half a metre behind to a metre ahead: about a stride of the default legs either way.
SCAN_POINTS = np.array([(x, y) for x in (-0.5, 0.0, 0.5, 1.0) for y in (-0.5, 0.0, 0.5)])


def observation_structure(plan: BodyPlan, height_scan: bool = False) -> dict[str, slice]:
    """name -> slice of the observation of a body of ``plan`` (the Gymnasium ``observation_structure`` idea)."""
    nj, nf = plan.n_joints, len(plan.feet)
    scan = {"height_scan": slice(observation_size(plan), observation_size(plan, True))} if height_scan else {}
    return {
        "height": slice(0, 1),
        "velocity": slice(1, 4),
        "angular_velocity": slice(4, 7),
        "gravity": slice(7, 10),
        "goal_distance": slice(10, 11),
        "goal_bearing": slice(11, 13),
        "joint_pos": slice(_J0, _J0 + nj),
        "joint_vel": slice(_J0 + nj, _J0 + 2 * nj),
        "last_action": slice(_J0 + 2 * nj, _J0 + 3 * nj),
        "foot_contact": slice(_J0 + 3 * nj, _J0 + 3 * nj + nf),
        "genome": slice(_J0 + 3 * nj + nf, observation_size(plan)),
        **scan,
    }


def observation_size(plan: BodyPlan, height_scan: bool = False) -> int:
    """Length of the observation of a body of ``plan`` (140 for the quadruped; 152 with the height scan)."""
    return _J0 + 3 * plan.n_joints + len(plan.feet) + plan.genome_size + (len(SCAN_POINTS) if height_scan else 0)


def scan_heights(world, data, qpos: np.ndarray, ground: np.ndarray, out: np.ndarray) -> None:
    """The height scans of N envs into out (N, len(SCAN_POINTS)): the terrain height (m) at each of ``SCAN_POINTS``,
    turned by the torso's heading and placed at its x, y, less ``ground`` (N,) (the height under the torso).
    qpos: (N, >= 7) free joint first; data: the envs' ``world.terrain_data`` rows (None on flat ground)."""
    w, x, y, z = qpos[:, 3:4], qpos[:, 4:5], qpos[:, 5:6], qpos[:, 6:7]
    fx, fy = 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z)  # the torso's x axis, horizontal part
    hn = np.hypot(fx, fy)
    up = hn < 1e-9  # the torso's x axis vertical: no heading, take the world's x
    fx, fy = np.where(up, 1.0, fx / np.where(up, 1.0, hn)), np.where(up, 0.0, fy / np.where(up, 1.0, hn))
    px = qpos[:, 0:1] + fx * SCAN_POINTS[:, 0] - fy * SCAN_POINTS[:, 1]
    py = qpos[:, 1:2] + fy * SCAN_POINTS[:, 0] + fx * SCAN_POINTS[:, 1]
    out[:] = world.heights_rows(data, px, py) - ground[:, None]


# --------------------------------------------------------------------------- plug-in reward terms

@dataclass(frozen=True)
class StepContext:
    """What a plug-in term sees of one control step of N envs, after the compiled kernel (views, do not write)."""

    qpos: np.ndarray  #: (N, nq) at the end of the step (free joint first: torso x, y, z, quaternion w, x, y, z)
    qvel: np.ndarray  #: (N, nv)
    action: np.ndarray  #: (N, nu) the clipped action applied
    feet: np.ndarray  #: (N, feet) 0/1 floor contact
    reached: np.ndarray  #: (N,) bool
    fell: np.ndarray  #: (N,) bool
    unstable: np.ndarray  #: (N,) bool (the term is set to 0 there)
    control_dt: float  #: s per control step


#: Plug-in terms by name, evaluated after the compiled ones in this order: StepContext -> (N,) raw values.
PLUGIN_TERMS: dict[str, Callable[[StepContext], np.ndarray]] = {}


def reward_term(name: str, weight: float):
    """Decorator: add a reward term ``name`` (its raw value per env, signed) with default weight ``weight``.

    The term is then a key of ``task.rewards`` (``--set task.rewards.<name>=w``) and of ``info["reward_terms"]``.
    """
    if name in REWARD_TERMS or not name.isidentifier():
        raise ValueError(f"reward term name {name!r} is taken or not an identifier")

    def add(fn: Callable[[StepContext], np.ndarray]) -> Callable[[StepContext], np.ndarray]:
        PLUGIN_TERMS[name] = fn
        WEIGHTS[name] = float(weight)
        return fn
    return add


def remove_reward_term(name: str) -> None:
    """Forget a plug-in term (the compiled ones stay)."""
    if name in PLUGIN_TERMS:
        del PLUGIN_TERMS[name]
        del WEIGHTS[name]


def reward_terms() -> tuple[str, ...]:
    """Every term's name, in ``info["reward_terms"]`` order: the compiled ones, then the plug-ins."""
    return REWARD_TERMS + tuple(PLUGIN_TERMS)


def plugin_weights(task) -> np.ndarray:
    """The weight of every plug-in term (``PLUGIN_TERMS`` order) under a ``TaskConfig``'s ``rewards``."""
    w = {**WEIGHTS, **dict(task.rewards)}
    return np.array([float(w[t]) for t in PLUGIN_TERMS], dtype=np.float64)


def add_plugin_terms(ctx: StepContext, weights: np.ndarray, values: np.ndarray) -> None:
    """values (N, 1 + len(reward_terms())): write each plug-in term's weighted value after the compiled
    ones and add it to the reward (column 0); 0 for unstable envs."""
    base = 1 + len(REWARD_TERMS)
    for k, fn in enumerate(PLUGIN_TERMS.values()):
        v = weights[k] * np.asarray(fn(ctx), dtype=np.float64)
        v = np.where(ctx.unstable, 0.0, v)
        values[:, base + k] = v
        values[:, 0] += v

# The numbers the outcome kernel takes, in this order (``params``).
PARAMS = ("cos_max_tilt", "min_height_frac", "max_steps", "goal_radius", "target_speed", "control_dt",
          "frame_skip") + tuple(f"w_{t}" for t in REWARD_TERMS) + ("goal_obs_max",)
(_COS, _MINH, _MAXS, _RAD, _VSTAR, _CDT, _FSKIP, _WWALK, _WARR, _WACT, _WFALL, _WHEALTHY,
 _WRETREAT, _DMAX) = range(len(PARAMS))

def genome_features(genome: Genome) -> np.ndarray:
    """(genome_size,) the genome's scales on a log scale, its plan's bounds mapped to -1 and +1
    (the quadruped's scale 1 -> 1/3)."""
    low, high = genome.plan.scale_bounds
    log_lo, log_hi = math.log(low), math.log(high)
    x = np.log(np.asarray(genome.scales, dtype=np.float64).ravel())
    return (2.0 * (x - log_lo) / (log_hi - log_lo) - 1.0).astype(np.float64)


def make_params(task, control_dt: float) -> np.ndarray:
    """The kernel's parameter vector (``PARAMS`` order) for a ``TaskConfig`` of kind 'walk'."""
    w = {**WEIGHTS, **dict(task.rewards)}
    cos_tilt = math.cos(math.radians(task.max_tilt_deg)) if task.max_tilt_deg < 180.0 else -2.0
    return np.array([cos_tilt, task.min_height_frac, task.max_episode_steps, task.goal_radius, task.target_speed,
                     control_dt, task.frame_skip] + [float(w[t]) for t in REWARD_TERMS] + [task.goal_obs_max],
                    dtype=np.float64)


@njit(cache=True)
def _observe_row(qpos, qvel, feet, last_action, features, gx: float, gy: float, start_z: float, ground: float,
                 dmax: float, out) -> None:
    """One observation row (module table) into out (observation_size,) float32; ground: terrain height (m) under
    the torso; dmax: the largest goal distance observed (m; 0: no bound)."""
    w, x, y, z = qpos[3], qpos[4], qpos[5], qpos[6]
    # Torso rotation matrix R (columns: the torso's x, y, z axes in world frame).
    r00 = 1.0 - 2.0 * (y * y + z * z)
    r01 = 2.0 * (x * y - w * z)
    r02 = 2.0 * (x * z + w * y)
    r10 = 2.0 * (x * y + w * z)
    r11 = 1.0 - 2.0 * (x * x + z * z)
    r12 = 2.0 * (y * z - w * x)
    r20 = 2.0 * (x * z - w * y)
    r21 = 2.0 * (y * z + w * x)
    r22 = 1.0 - 2.0 * (x * x + y * y)
    out[0] = (qpos[2] - ground) / start_z
    vx, vy, vz = qvel[0], qvel[1], qvel[2]  # world frame (free joint)
    out[1] = r00 * vx + r10 * vy + r20 * vz
    out[2] = r01 * vx + r11 * vy + r21 * vz
    out[3] = r02 * vx + r12 * vy + r22 * vz
    out[4] = qvel[3]  # the free joint's angular velocity is in the body frame already
    out[5] = qvel[4]
    out[6] = qvel[5]
    out[7] = -r20
    out[8] = -r21
    out[9] = -r22
    dx, dy = gx - qpos[0], gy - qpos[1]
    d = math.sqrt(dx * dx + dy * dy)
    out[10] = min(d, dmax) if dmax > 0.0 else d  # a far goal reads as one at the edge of the training range
    hn = math.sqrt(r00 * r00 + r10 * r10)
    if hn > 1e-9 and d > 1e-9:
        fx, fy = r00 / hn, r10 / hn
        ux, uy = dx / d, dy / d
        out[11] = fx * uy - fy * ux
        out[12] = fx * ux + fy * uy
    else:
        out[11] = 0.0
        out[12] = 1.0
    nj = qpos.shape[0] - 7
    for k in range(nj):
        out[_J0 + k] = qpos[7 + k]
        out[_J0 + nj + k] = qvel[6 + k]
        out[_J0 + 2 * nj + k] = last_action[k]
    b = _J0 + 3 * nj
    for k in range(feet.shape[0]):
        out[b + k] = feet[k]
    b += feet.shape[0]
    for k in range(features.shape[0]):
        out[b + k] = features[k]


@njit(cache=True)
def observe_rows(qpos, qvel, feet, last_action, features, goal, start_z, ground, dmax, out) -> None:
    """Observations of N envs into out (N, observation_size) float32; ground (N,) terrain heights (m) under the
    torsos; dmax: the largest goal distance observed (``goal_obs_max``)."""
    for i in range(qpos.shape[0]):
        _observe_row(qpos[i], qvel[i], feet[i], last_action[i], features[i], goal[i, 0], goal[i, 1], start_z[i], ground[i],
                     dmax, out[i])


@njit(cache=True)
def step_outcome(qpos, qvel, xy_before, sens, feet_adr, fall_adr, goal, dist, ctrl, action_sq, unstable, steps,
                 start_z, ground, last_action, features, params, feet, obs, values, flags) -> None:
    """Everything one control step decides, for N envs, after the physics moved them.

    In: qpos (N, nq), qvel (N, nv) at the end of the step; xy_before (N, 2) torso position at its
    start; sens (N, nsensordata); ctrl (N, nu) the clipped action; action_sq (N,) its sum of
    squares; unstable (N,) bool; start_z (N,) torso height above the terrain at reset; ground (N,) terrain
    height (m) under each torso now (0 on the flat floor); features (N, genome_size);
    params (``PARAMS``).  In and out: dist (N,) goal distance; steps (N,) += 1; last_action (N, nu)
    = ctrl.  Out: feet (N, feet); obs (N, observation_size) float32; values (N, >= 1 + len(REWARD_TERMS)):
    reward, then the weighted terms (columns after them are the plug-ins'); flags (N, 4) bool: reached,
    fell, terminated, truncated.
    """
    vstar = params[_VSTAR]
    nu = ctrl.shape[1]
    for i in range(qpos.shape[0]):
        fell = floor_contacts(sens[i], feet_adr, fall_adr, feet[i])
        qw, qx, qy, qz = qpos[i, 3], qpos[i, 4], qpos[i, 5], qpos[i, 6]
        if params[_COS] > -1.0 and 1.0 - 2.0 * (qx * qx + qy * qy) < params[_COS]:
            fell = True
        if params[_MINH] > 0.0 and qpos[i, 2] - ground[i] < params[_MINH] * start_z[i]:
            fell = True
        dx, dy = goal[i, 0] - qpos[i, 0], goal[i, 1] - qpos[i, 1]
        d = math.sqrt(dx * dx + dy * dy)
        ok = not unstable[i]
        if not ok:
            fell = False
        walk = 0.0
        retreat = 0.0
        if ok and d > 1e-9:
            ux, uy = dx / d, dy / d
            vx = (qpos[i, 0] - xy_before[i, 0]) / params[_CDT]
            vy = (qpos[i, 1] - xy_before[i, 1]) / params[_CDT]
            ex, ey = vx - vstar * ux, vy - vstar * uy
            err = min(math.sqrt(ex * ex + ey * ey), vstar) / vstar
            match = (1.0 - err * err) ** 2
            fx = 1.0 - 2.0 * (qy * qy + qz * qz)
            fy = 2.0 * (qx * qy + qw * qz)
            fn = math.sqrt(fx * fx + fy * fy)
            facing = 0.5 * ((fx * ux + fy * uy) / fn + 1.0) if fn > 1e-9 else 0.0
            walk = match * facing
            retreat = max(0.0, -(vx * ux + vy * uy)) / vstar
        dist[i] = d
        reached = ok and not fell and d <= params[_RAD]
        t_walk = params[_WWALK] * walk
        t_arr = params[_WARR] if reached else 0.0
        t_act = -params[_WACT] * action_sq[i] / nu if ok else 0.0
        t_fall = -params[_WFALL] if (fell or not ok) else 0.0  # a diverged simulation costs what a fall does
        t_healthy = params[_WHEALTHY] if (ok and not fell) else 0.0
        t_retreat = -params[_WRETREAT] * retreat
        values[i, 1] = t_walk
        values[i, 2] = t_arr
        values[i, 3] = t_act
        values[i, 4] = t_fall
        values[i, 5] = t_healthy
        values[i, 6] = t_retreat
        values[i, 0] = t_walk + t_arr + t_act + t_fall + t_healthy + t_retreat
        steps[i] += 1
        terminated = reached or fell
        flags[i, 0] = reached
        flags[i, 1] = fell
        flags[i, 2] = terminated
        flags[i, 3] = (steps[i] >= params[_MAXS] or not ok) and not terminated
        for k in range(nu):
            last_action[i, k] = ctrl[i, k]
        _observe_row(qpos[i], qvel[i], feet[i], last_action[i], features[i], goal[i, 0], goal[i, 1], start_z[i], ground[i],
                     params[_DMAX], obs[i])
