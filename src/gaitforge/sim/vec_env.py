"""The population as one SB3 ``VecEnv``: env i is individual i's body; auto-resets; episode stats.

Per individual it keeps, for the current round, the returns of completed episodes and
the return of the episode in progress, so the trainer can score fitness (the last
completed episode's return) without reading SB3 internals.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from numba import njit
from stable_baselines3.common.vec_env import VecEnv

from ..body.builder import BodyConfig
from ..body.genome import Genome
from ..task.base import TaskConfig
from .backend import make_backend


@njit(cache=True)
def _tally(values, flags, partial_return, partial_length, done, reward32) -> bool:
    """One step's bookkeeping for N envs; True if any episode ended.

    values, flags: a StepResult's arrays (reward in values[:, 0]; terminated, truncated in flags[:, 2:4]).
    Out: partial_return += reward, partial_length += 1, done = terminated | truncated, reward32 = reward (float32).
    """
    anyd = False
    for i in range(values.shape[0]):
        partial_return[i] += values[i, 0]
        partial_length[i] += 1
        done[i] = flags[i, 2] or flags[i, 3]
        reward32[i] = np.float32(values[i, 0])
        anyd = anyd or done[i]
    return anyd


@dataclass
class EpisodeRecord:
    """One completed episode of one individual."""

    ret: float
    length: int
    reached: bool
    fell: bool
    unstable: bool
    progress: float = 0.0  #: m nearer the goal at the end than at the start


@dataclass
class RoundStats:
    """What each individual did in the current round (since the last ``set_bodies``)."""

    completed: list[list[EpisodeRecord]] = field(default_factory=list)
    partial_return: np.ndarray = field(default_factory=lambda: np.zeros(0))
    partial_length: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    def fitness(self, mode: str = "last_return") -> np.ndarray:
        """Per individual: 'last_return', the return of its last completed episode, or 'mean_return', the
        mean return of its completed episodes; the return of the one in progress if none completed."""
        if mode not in ("last_return", "mean_return"):
            raise ValueError(f"unknown fitness {mode!r}")
        pick = (lambda eps: eps[-1].ret) if mode == "last_return" else (lambda eps: float(np.mean([e.ret for e in eps])))
        return np.array([pick(eps) if eps else float(self.partial_return[i]) for i, eps in enumerate(self.completed)])

    def episodes(self) -> list[EpisodeRecord]:
        return [e for eps in self.completed for e in eps]

    def speed(self, control_dt: float, max_steps: int, partial_progress: np.ndarray) -> np.ndarray:
        """Per individual, m/s towards the goal: the mean over its completed episodes of the progress over the
        episode's time, a fall's episode counted at its full ``max_steps`` (a lunge that falls does not pay);
        the episode in progress (``partial_progress``) if none completed."""
        def one(e: EpisodeRecord) -> float:
            return e.progress / (max(e.length, max_steps if e.fell else 1) * control_dt)

        return np.array([float(np.mean([one(e) for e in eps])) if eps else
                         float(partial_progress[i]) / (max(int(self.partial_length[i]), 1) * control_dt)
                         for i, eps in enumerate(self.completed)])


class PopulationVecEnv(VecEnv):
    """P bodies, one SB3 env each, stepped as one batch over ``nthread`` physics threads."""

    def __init__(self, genomes: list[Genome], body: BodyConfig = BodyConfig(), task: TaskConfig | None = None,
                 nthread: int = 2, seed: int | None = None, world=None, arena=None, push=None):
        # Never drawn (training only), so its models skip the arena's textures: bodies build 2-3x faster.
        # arena: one that every lesson's goals fit in (None: the first task's, ``sim.batch.GoalReachBatch``).
        self.backend = make_backend(genomes, body, task, nthread=nthread, seed=seed, textures=False, world=world,
                                    arena=arena)
        self.backend.set_push(push)  # random shoves of the torsos (sim.push.PushConfig; None: none)
        self.render_mode = None
        obs_space = gym.spaces.Box(-np.inf, np.inf, (self.backend.obs_size,), np.float32)
        act_space = gym.spaces.Box(-1.0, 1.0, (self.backend.nu,), np.float32)
        super().__init__(len(genomes), obs_space, act_space)
        self._actions: np.ndarray | None = None
        self._new_round()

    # ------------------------------------------------------------------ population
    def set_bodies(self, genomes: list[Genome]) -> None:
        """Swap in the next generation's bodies (unchanged genomes keep their models); call ``reset`` next."""
        if len(genomes) != self.num_envs:
            raise ValueError(f"expected {self.num_envs} genomes, got {len(genomes)}")
        self.backend.set_bodies(genomes)

    def set_task(self, task: TaskConfig) -> None:
        self.backend.set_task(task)

    def rng_states(self) -> list[dict]:
        """The envs' reset generators' states (for checkpoints)."""
        return self.backend.rng_states()

    def set_rng_states(self, states: list[dict]) -> None:
        self.backend.set_rng_states(states)

    def _new_round(self) -> None:
        self.stats = RoundStats([[] for _ in range(self.num_envs)], np.zeros(self.num_envs),
                                np.zeros(self.num_envs, dtype=np.int64))

    # ------------------------------------------------------------------ VecEnv API
    def seed(self, seed: int | None = None) -> list[int | None]:
        """Reseed every env's reset generator now (env i draws from (seed, i)), not at the next reset."""
        self.backend.seed(seed)
        return [seed] * self.num_envs

    def reset(self) -> np.ndarray:
        obs = np.stack([self.backend.reset_env(i) for i in range(self.num_envs)])
        self._new_round()
        self.reset_infos = [{} for _ in range(self.num_envs)]
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self):
        r = self.backend.step(self._actions)
        st = self.stats
        n = self.num_envs
        done = np.empty(n, dtype=bool)
        reward = np.empty(n, dtype=np.float32)
        ended = _tally(r.values, r.flags, st.partial_return, st.partial_length, done, reward)
        obs = r.obs
        infos: list[dict[str, Any]] = [{} for _ in range(n)]
        for i in (np.flatnonzero(done) if ended else ()):
            rec = EpisodeRecord(float(st.partial_return[i]), int(st.partial_length[i]), bool(r.reached[i]),
                                bool(r.fell[i]), bool(r.unstable[i]), self.backend.goal_progress(i))
            st.completed[i].append(rec)
            infos[i] = {
                "terminal_observation": obs[i].copy(),
                "TimeLimit.truncated": bool(r.truncated[i]),
                "episode": {"r": rec.ret, "l": rec.length},
                "reached_goal": rec.reached, "fell": rec.fell, "unstable": rec.unstable,
            }
            obs[i] = self.backend.reset_env(i)
            st.partial_return[i] = 0.0
            st.partial_length[i] = 0
        return obs, reward, done, infos

    def close(self) -> None:
        self.backend.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        if attr_name == "render_mode":
            return [None] * self.num_envs
        raise AttributeError(attr_name)

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        raise AttributeError(attr_name)

    def env_method(self, method_name: str, *args, indices=None, **kwargs) -> list[Any]:
        raise AttributeError(method_name)

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False] * self.num_envs
