"""The walking task: reach the goal on foot, with a bounded reward that only walking maximises.

The default task (``task.kind: walk``).  The seed's task (``task.kind: seed``,
``seed_goal.py``) paid 25 per metre of approach and ended on head or torso contact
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
| then    | only with ``task.history`` H > 0: columns 0-9 and 13-115 (the body  | as     |
|         | less the goal and the genome) of each of the H previous control     | above  |
|         | steps, the latest first; at reset every step back is the reset's    |        |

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
- ``upright`` = -sin^2(tilt), the torso's tilt from upright (Playground's orientation cost, the squared
  horizontal part of gravity in the torso frame): 0 standing level, -0.59 at the 50 degrees that end an episode.
  Weight 0 by default; with it a gait keeps a margin from the tilt that counts as a fall.

Two more are plug-in terms of this module (below), weight 0 by default, as MuJoCo Playground's locomotion costs:

- ``ang_vel_xy`` = -(w_x^2 + w_y^2), the torso's roll and pitch rates squared (rad^2/s^2, torso frame): a swaying
  torso costs, a turning one does not.
- ``lin_vel_z`` = -v_z^2, the torso's vertical velocity squared (m^2/s^2): bobbing costs.

The seven above are computed in the compiled kernel (``step_outcome``), their weights in ``WalkConfig.rewards``.
A term added with ``@reward_term(name, weight)`` is a numpy function of the step (``StepContext`` -> (N,) raw
values) evaluated after it, with its weight under ``task.rewards.<name>``; its weighted value goes into
``info["reward_terms"]`` and the reward, after the seven.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, ClassVar, NamedTuple

import numpy as np
from numba import njit

from ..body.genome import Genome
from ..body.plan import BodyPlan
from ..config import ConfigError, need
from .base import History, Task, TaskConfig, finite_weight
from .common import EnvArrays, StepOut, end_step, floor_contacts, heading, torso_rotation

#: The compiled terms, in the kernel's column order.
REWARD_TERMS = ("walk", "arrival", "action", "fall", "healthy", "retreat", "upright")
#: Default weight of every reward term, plug-in ones included (``task.rewards`` overrides any of them).
WEIGHTS: dict[str, float] = {"walk": 1.0, "arrival": 10.0, "action": 0.01, "fall": 10.0, "healthy": 0.0,
                             "retreat": 1.2, "upright": 0.0}

_J0 = 13

#: m, the height scan's points (``task.height_scan``) in the heading frame about the torso: x forward, y left.
#: 4 x 3 at 0.5 m, from half a metre behind to a metre ahead: about a stride of the default legs either way.
SCAN_POINTS = np.array([(x, y) for x in (-0.5, 0.0, 0.5, 1.0) for y in (-0.5, 0.0, 0.5)])


def history_columns(plan: BodyPlan) -> np.ndarray:
    """The columns of the observation that ``task.history`` repeats for earlier steps: the body's own state and
    the previous action (height to gravity, hinges to foot contacts), not the goal or the genome."""
    nj, nf = plan.n_joints, len(plan.feet)
    return np.r_[0:10, _J0:_J0 + 3 * nj + nf].astype(np.int64)


def observation_structure(plan: BodyPlan, height_scan: bool = False, history: int = 0) -> dict[str, slice]:
    """name -> slice of the observation of a body of ``plan`` (the Gymnasium ``observation_structure`` idea)."""
    nj, nf = plan.n_joints, len(plan.feet)
    extra = {"height_scan": slice(observation_size(plan), observation_size(plan, True))} if height_scan else {}
    if history:
        extra["history"] = slice(observation_size(plan, height_scan), observation_size(plan, height_scan, history))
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
        **extra,
    }


def observation_mirror(plan: BodyPlan, height_scan: bool = False, history: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(perm, sign), each (observation_size,): the observation of a body's left-right mirror image (world y -> -y,
    the goal's too) is ``sign * obs[perm]`` (what ``ppo.mirror_coef`` trains towards).  Velocities and gravity flip
    their y, angular velocities their x and z (an axial vector), the bearing's sine flips, hinges and feet swap
    sides (``BodyPlan.joint_mirror``), the genome is its own image (left and right share a section), the height scan
    swaps its points at y and -y, and each step of the history is mirrored as the current one."""
    nj = plan.n_joints
    jperm, jsign = plan.joint_mirror()
    perm = np.arange(observation_size(plan, height_scan, history))
    sign = np.ones(len(perm))
    sign[[2, 4, 6, 8, 11]] = -1.0  # v_y, w_x, w_z, g_y, sin(bearing)
    for start in (_J0, _J0 + nj, _J0 + 2 * nj):  # hinge angles, velocities, the previous action
        perm[start:start + nj], sign[start:start + nj] = start + jperm, jsign
    f0 = _J0 + 3 * nj
    perm[f0:f0 + len(plan.feet)] = f0 + plan.feet_mirror()
    if height_scan:
        at = observation_size(plan)
        points = {tuple(p): k for k, p in enumerate(SCAN_POINTS.tolist())}
        perm[at:at + len(SCAN_POINTS)] = [at + points[(x, -y if y else y)] for x, y in SCAN_POINTS.tolist()]
    if history:
        cols = history_columns(plan)
        where = {int(c): k for k, c in enumerate(cols)}  # an observation column -> its place in a frame
        frame = np.array([where[int(perm[c])] for c in cols])
        at = observation_size(plan, height_scan)
        for h in range(history):
            base = at + h * len(cols)
            perm[base:base + len(cols)], sign[base:base + len(cols)] = base + frame, sign[cols]
    return perm, sign


def observation_size(plan: BodyPlan, height_scan: bool = False, history: int = 0) -> int:
    """Length of the observation of a body of ``plan`` (140 for the quadruped; 152 with the height scan; 113 more
    for each step of ``task.history``)."""
    return (_J0 + 3 * plan.n_joints + len(plan.feet) + plan.genome_size + (len(SCAN_POINTS) if height_scan else 0)
            + history * len(history_columns(plan)))


def scan_heights(world, data, qpos: np.ndarray, ground: np.ndarray, out: np.ndarray) -> None:
    """The height scans of N envs into out (N, len(SCAN_POINTS)): the terrain height (m) at each of ``SCAN_POINTS``,
    turned by the torso's heading and placed at its x, y, less ``ground`` (N,) (the height under the torso).
    qpos: (N, >= 7) free joint first; data: the envs' ``world.terrain_data`` rows (None on flat ground)."""
    fx, fy = heading(qpos)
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


@reward_term("ang_vel_xy", 0.0)
def ang_vel_xy(step: StepContext) -> np.ndarray:
    """-(w_x^2 + w_y^2): the torso's roll and pitch rates (its free joint's angular velocity, torso frame)."""
    return -(step.qvel[:, 3] ** 2 + step.qvel[:, 4] ** 2)


@reward_term("lin_vel_z", 0.0)
def lin_vel_z(step: StepContext) -> np.ndarray:
    """-v_z^2: the torso's vertical velocity (world frame)."""
    return -step.qvel[:, 2] ** 2


def plugin_weights(task) -> np.ndarray:
    """The weight of every plug-in term (``PLUGIN_TERMS`` order) under a ``WalkConfig``'s ``rewards``."""
    w = {**WEIGHTS, **dict(task.rewards)}
    return np.array([float(w[t]) for t in PLUGIN_TERMS], dtype=np.float64)


def add_plugin_terms(ctx: StepContext, weights: np.ndarray, values: np.ndarray) -> None:
    """values (N, 1 + len(reward_terms())): write each plug-in term's weighted value after the compiled
    ones and add it to the reward (column 0); 0 for unstable envs."""
    base = 1 + len(REWARD_TERMS)
    for k, fn in enumerate(PLUGIN_TERMS.values()):
        if weights[k] == 0.0:  # an unweighted term adds nothing: not evaluated
            values[:, base + k] = 0.0
            continue
        v = weights[k] * np.asarray(fn(ctx), dtype=np.float64)
        v = np.where(ctx.unstable, 0.0, v)
        values[:, base + k] = v
        values[:, 0] += v


# --------------------------------------------------------------------------- config


@dataclass(frozen=True)
class WalkConfig(TaskConfig):
    """The walking task: the speed it pays most for, its reward weights, the height scan and the goal's bound."""

    kind: ClassVar[str] = "walk"
    target_speed: float = 1.0  #: m/s towards the goal that the walk term pays most for
    #: weight of each reward term (``WEIGHTS`` gives every term's default): (term, weight) pairs; the run config's
    #: ``task.rewards`` is their mapping
    rewards: tuple[tuple[str, float], ...] = ()
    #: observe the terrain's height at 12 points around the torso (``SCAN_POINTS``), less that under it
    #: (zeros on flat ground)
    height_scan: bool = False
    #: m, the largest goal distance the observation shows (0: no bound); a farther goal reads as this far
    #: (the last lesson's distance), so a goal 200 m away looks like the goals the policy trained on
    goal_obs_max: float = 25.0
    #: control steps back that the observation repeats the body's state and action for (``history_columns``, the
    #: latest first; 0: none), so the policy can tell how this body answers its actions (GenLoco's history)
    history: int = 0

    def check(self, key: str) -> None:
        super().check(key)
        need(isinstance(self.history, int) and not isinstance(self.history, bool) and 0 <= self.history <= 8,
             f"{key}.history", self.history, "must be a whole number of control steps in [0, 8]")
        need(self.target_speed > 0 and math.isfinite(self.target_speed), f"{key}.target_speed", self.target_speed,
             "must be > 0")
        need(isinstance(self.goal_obs_max, (int, float)) and not isinstance(self.goal_obs_max, bool)
             and math.isfinite(self.goal_obs_max) and self.goal_obs_max >= 0, f"{key}.goal_obs_max",
             self.goal_obs_max, "must be a distance in m >= 0 (0: the observed goal distance is not bounded)")
        for name, w in self.rewards:
            if name not in WEIGHTS:
                raise ConfigError(f"unknown reward term '{key}.rewards.{name}' (known: {', '.join(WEIGHTS)})")
            finite_weight(f"{key}.rewards.{name}", w)

    @classmethod
    def section_field(cls, name: str):
        """The run config's ``task`` section holds ``rewards`` as a mapping of every term's weight."""
        if name == "rewards":
            return dict, field(default_factory=lambda: dict(WEIGHTS))
        return super().section_field(name)

    @classmethod
    def from_section(cls, values: dict, **lesson) -> "WalkConfig":
        rewards = values.get("rewards", {})
        if not isinstance(rewards, dict):
            raise ConfigError(f"task.rewards={rewards!r}: must be a mapping of term: weight")
        return cls(**{**values, "rewards": tuple(sorted(rewards.items()))}, **lesson)


class WalkParams(NamedTuple):
    """The numbers the kernels take from a ``WalkConfig``."""

    cos_max_tilt: float  #: cos of max_tilt_deg; -2: no tilt rule
    min_height_frac: float
    max_steps: float
    goal_radius: float
    target_speed: float  #: v*, m/s
    control_dt: float  #: s per control step
    w_walk: float
    w_arrival: float
    w_action: float
    w_fall: float
    w_healthy: float
    w_retreat: float
    w_upright: float
    goal_obs_max: float  #: m; 0: no bound


def genome_features(genome: Genome) -> np.ndarray:
    """(genome_size,) the genome's scales on a log scale, its plan's bounds mapped to -1 and +1
    (the quadruped's scale 1 -> 1/3)."""
    low, high = genome.plan.scale_bounds
    log_lo, log_hi = math.log(low), math.log(high)
    x = np.log(np.asarray(genome.scales, dtype=np.float64).ravel())
    return (2.0 * (x - log_lo) / (log_hi - log_lo) - 1.0).astype(np.float64)


def make_params(task: WalkConfig, control_dt: float) -> WalkParams:
    """The kernels' numbers for ``task`` at a control period of control_dt s."""
    w = {**WEIGHTS, **dict(task.rewards)}
    cos_tilt = math.cos(math.radians(task.max_tilt_deg)) if task.max_tilt_deg < 180.0 else -2.0
    return WalkParams(float(cos_tilt), float(task.min_height_frac), float(task.max_episode_steps),
                      float(task.goal_radius), float(task.target_speed), float(control_dt),
                      *(float(w[t]) for t in REWARD_TERMS), float(task.goal_obs_max))


# --------------------------------------------------------------------------- kernels

@njit(cache=True)
def _observe_row(env, i: int, dmax: float, out) -> None:
    """Env i's observation (module table) into out (observation_size,) float32; dmax: the largest goal distance
    observed (m; 0: no bound)."""
    qpos, qvel, last_action, feet, features = env.qpos[i], env.qvel[i], env.last_action[i], env.feet[i], env.features[i]
    gx, gy = env.goal[i, 0], env.goal[i, 1]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = torso_rotation(qpos)  # columns: the torso's axes, world frame
    out[0] = (qpos[2] - env.ground[i]) / env.start_z[i]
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
def observe_rows(env, dmax: float, obs) -> None:
    """Observations of the envs of ``env`` (``EnvArrays``) into obs (n, observation_size) float32, the kernel's
    columns (not the height scan); dmax: the largest goal distance observed (``goal_obs_max``)."""
    for i in range(env.qpos.shape[0]):
        _observe_row(env, i, dmax, obs[i])


@njit(cache=True)
def step_outcome(env, p, out) -> None:
    """Everything one control step decides, for N envs, after the physics moved them.

    env: ``EnvArrays`` (dist and steps in and out, last_action = ctrl, feet out); p: ``WalkParams``;
    out: ``StepOut`` with values (N, >= 1 + len(REWARD_TERMS)): the reward, then the weighted terms (columns
    after them are the plug-ins').
    """
    vstar = p.target_speed
    nu = env.ctrl.shape[1]
    for i in range(env.qpos.shape[0]):
        q = env.qpos[i]
        fell = floor_contacts(env.sens[i], env.feet_adr, env.fall_adr, env.feet[i])
        r00, _, _, r10, _, _, _, _, r22 = torso_rotation(q)
        if p.cos_max_tilt > -1.0 and r22 < p.cos_max_tilt:
            fell = True
        if p.min_height_frac > 0.0 and q[2] - env.ground[i] < p.min_height_frac * env.start_z[i]:
            fell = True
        dx, dy = env.goal[i, 0] - q[0], env.goal[i, 1] - q[1]
        d = math.sqrt(dx * dx + dy * dy)
        ok = not env.unstable[i]
        if not ok:
            fell = False
        walk = 0.0
        retreat = 0.0
        if ok and d > 1e-9:
            ux, uy = dx / d, dy / d
            vx = (q[0] - env.xy_before[i, 0]) / p.control_dt
            vy = (q[1] - env.xy_before[i, 1]) / p.control_dt
            ex, ey = vx - vstar * ux, vy - vstar * uy
            err = min(math.sqrt(ex * ex + ey * ey), vstar) / vstar
            match = (1.0 - err * err) ** 2
            fn = math.sqrt(r00 * r00 + r10 * r10)
            facing = 0.5 * ((r00 * ux + r10 * uy) / fn + 1.0) if fn > 1e-9 else 0.0
            walk = match * facing
            retreat = max(0.0, -(vx * ux + vy * uy)) / vstar
        env.dist[i] = d
        reached = ok and not fell and d <= p.goal_radius
        t_walk = p.w_walk * walk
        t_arr = p.w_arrival if reached else 0.0
        t_act = -p.w_action * env.action_sq[i] / nu if ok else 0.0
        t_fall = -p.w_fall if (fell or not ok) else 0.0  # a diverged simulation costs what a fall does
        t_healthy = p.w_healthy if (ok and not fell) else 0.0
        t_retreat = -p.w_retreat * retreat
        t_upright = -p.w_upright * (1.0 - r22 * r22) if ok else 0.0
        v = out.values
        v[i, 1] = t_walk
        v[i, 2] = t_arr
        v[i, 3] = t_act
        v[i, 4] = t_fall
        v[i, 5] = t_healthy
        v[i, 6] = t_retreat
        v[i, 7] = t_upright
        # upright last: at weight 0 it adds -0.0, so runs without it sum to the same bits
        v[i, 0] = t_walk + t_arr + t_act + t_fall + t_healthy + t_retreat + t_upright
        end_step(env, out, i, reached, fell, ok, p.max_steps)
        for k in range(nu):
            env.last_action[i, k] = env.ctrl[i, k]
        _observe_row(env, i, p.goal_obs_max, out.obs[i])


# --------------------------------------------------------------------------- the task

class Walk(Task):
    """The walking task: egocentric observation with the body's genome, a bounded reward that walking maximises."""

    name = "walk"
    Config = WalkConfig

    def reward_terms(self) -> tuple[str, ...]:
        return reward_terms()

    def observation_size(self, plan, cfg: WalkConfig) -> int:
        return observation_size(plan, cfg.height_scan, cfg.history)

    def observation_structure(self, plan, cfg: WalkConfig) -> dict[str, slice]:
        return observation_structure(plan, cfg.height_scan, cfg.history)

    def params(self, cfg: WalkConfig, control_dt: float, nu: int) -> WalkParams:
        return make_params(cfg, control_dt)

    def observe(self, env: EnvArrays, params: WalkParams, obs: np.ndarray) -> None:
        observe_rows(env, params.goal_obs_max, obs)

    def outcome(self, env: EnvArrays, params: WalkParams, out: StepOut) -> None:
        step_outcome(env, params, out)

    def genome_features(self, genomes: list) -> np.ndarray:
        return np.array([genome_features(g) for g in genomes])

    def scan_at(self, plan, cfg: WalkConfig) -> int | None:
        return observation_size(plan) if cfg.height_scan else None

    def observation_mirror(self, plan, cfg: WalkConfig) -> tuple[np.ndarray, np.ndarray]:
        return observation_mirror(plan, cfg.height_scan, cfg.history)

    def history(self, plan, cfg: WalkConfig) -> History | None:
        return (History(observation_size(plan, cfg.height_scan), history_columns(plan), cfg.history) if cfg.history
                else None)

    def plugin_weights(self, cfg: WalkConfig) -> np.ndarray:
        return plugin_weights(cfg)

    def add_plugin_terms(self, env: EnvArrays, flags: np.ndarray, control_dt: float, weights: np.ndarray,
                         values: np.ndarray) -> None:
        ctx = StepContext(env.qpos, env.qvel, env.ctrl, env.feet, flags[:, 0], flags[:, 1], flags[:, 4], control_dt)
        add_plugin_terms(ctx, weights, values)


TASK = Walk()
