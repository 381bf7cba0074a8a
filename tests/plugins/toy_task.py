"""A toy task from outside the package: stand tall (``task.kind: toy_task:TASK``, or ``stand`` once imported).

Each step pays ``height_weight`` times the torso's height over the terrain as a share of its height at reset,
less ``action_weight`` times mean(a^2); head or torso on the floor ends the episode.  No goal is ever
reached.  Observation: that height share, the torso's up z (cos of its tilt), hinge angles and velocities,
foot contacts.  The whole task is this file: its config, observation, outcome kernel and reward terms, and
the ``register`` call at the end.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, NamedTuple

from numba import njit

from gaitforge.config import need
from gaitforge.task.base import Task, TaskConfig
from gaitforge.task.common import end_step, floor_contacts, goal_distance, torso_rotation
from gaitforge.task.kinds import register

REWARD_TERMS = ("height", "action")


@dataclass(frozen=True)
class StandConfig(TaskConfig):
    kind: ClassVar[str] = "stand"
    height_weight: float = 1.0  #: reward per step for standing at the height of the reset
    action_weight: float = 0.01  #: penalty weight on mean(action^2)

    def check(self, key: str) -> None:
        super().check(key)
        for k in ("height_weight", "action_weight"):
            need(getattr(self, k) >= 0, f"{key}.{k}", getattr(self, k), "must be >= 0")


class StandParams(NamedTuple):
    max_steps: float
    height_weight: float
    action_weight: float


@njit
def _observe_row(env, i, out):
    q, v, feet = env.qpos[i], env.qvel[i], env.feet[i]
    out[0] = (q[2] - env.ground[i]) / env.start_z[i]
    out[1] = torso_rotation(q)[8]
    nj = q.shape[0] - 7
    for k in range(nj):
        out[2 + k] = q[7 + k]
        out[2 + nj + k] = v[6 + k]
    for k in range(feet.shape[0]):
        out[2 + 2 * nj + k] = feet[k]


@njit
def observe(env, obs):
    for i in range(env.qpos.shape[0]):
        _observe_row(env, i, obs[i])


@njit
def step_outcome(env, p, out):
    nu = env.ctrl.shape[1]
    for i in range(env.qpos.shape[0]):
        q = env.qpos[i]
        fell = floor_contacts(env.sens[i], env.feet_adr, env.fall_adr, env.feet[i])
        ok = not env.unstable[i]
        if not ok:
            fell = False
        height = p.height_weight * (q[2] - env.ground[i]) / env.start_z[i] if ok and not fell else 0.0
        action = -p.action_weight * env.action_sq[i] / nu if ok else 0.0
        out.values[i, 1] = height
        out.values[i, 2] = action
        out.values[i, 0] = height + action
        env.dist[i] = goal_distance(q, env.goal[i, 0], env.goal[i, 1])
        end_step(env, out, i, False, fell, ok, p.max_steps)
        _observe_row(env, i, out.obs[i])


class Stand(Task):
    name = "stand"
    Config = StandConfig

    def reward_terms(self):
        return REWARD_TERMS

    def observation_size(self, plan, cfg):
        return 2 + 2 * plan.n_joints + len(plan.feet)

    def observation_structure(self, plan, cfg):
        nj = plan.n_joints
        return {"height": slice(0, 1), "up_z": slice(1, 2), "joint_pos": slice(2, 2 + nj),
                "joint_vel": slice(2 + nj, 2 + 2 * nj), "foot_contact": slice(2 + 2 * nj, 2 + 2 * nj + len(plan.feet))}

    def params(self, cfg, control_dt, nu):
        return StandParams(float(cfg.max_episode_steps), float(cfg.height_weight), float(cfg.action_weight))

    def observe(self, env, params, obs):
        observe(env, obs)

    def outcome(self, env, params, out):
        step_outcome(env, params, out)


TASK = register(Stand())
