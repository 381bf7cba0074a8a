"""One PPO rollout into SB3's buffer: SB3's ``collect_rollouts`` for our Gaussian MLP policy, in numpy.

The same buffer contents and the same time-limit bootstrapping (rewards of truncated episodes get
gamma * V(terminal obs)), but the policy, frozen during collection, runs as a few float32 numpy matmuls on the
batch of observations (``policy.NumpyPolicy``): action = mean + std * N(0, 1) from numpy's global generator
(checkpointed with the run), the whole rollout's noise drawn at once.  Only the action net runs inside the
stepping loop; the reward scaling, the values, the truncation bootstraps, the log-probs and GAE are computed
after it, on the same batches, so they do not run on caches the physics call has just emptied.  Every buffer
array is bit for bit that of a per-step loop (``tests/learn/test_rollout.py``).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from stable_baselines3 import PPO
from threadpoolctl import threadpool_limits

from . import sb3_adapter
from .normalise import FastVecNormalize
from .policy import NumpyPolicy


def collect(model: PPO, env: FastVecNormalize) -> None:
    """Fill ``model``'s rollout buffer with ``model.n_steps`` steps of each env of ``env``, from where the last
    rollout (or ``sb3_adapter.set_rollout_start``) left them, and leave where this one ends.

    numpy's BLAS runs on one thread here, whatever the machine: on more threads some products of a wide layer sum
    in another order (so the run would depend on the core count), and beside another run they crawl."""
    with threadpool_limits(1, user_api="blas"):
        _collect(model, env)


def _collect(model: PPO, env: FastVecNormalize) -> None:
    model.policy.set_training_mode(False)
    buf = sb3_adapter.empty_rollout(model)
    net = NumpyPolicy(model.policy)
    noise = np.random.standard_normal((model.n_steps, env.num_envs, net.std.shape[0])).astype(np.float32)
    truncated = []  # (step, envs, their terminal observations): bootstrapped after the loop
    ended = np.zeros((model.n_steps, env.num_envs), dtype=bool)
    env.scale_in_step = False  # the rewards are scaled after the loop (the same numbers)
    try:
        _step_loop(model, env, buf, net, noise, truncated, ended)
    finally:
        env.scale_in_step = True
    env.scale_rewards(buf.rewards, ended)
    # The value net on each step's observations as they were batched (the same numbers as inside the loop).
    for k in range(model.n_steps):
        buf.values[k] = net.value(buf.observations[k])
    for k, idx, term in truncated:
        buf.rewards[k, idx] += model.gamma * net.value(term.astype(np.float32))
    buf.log_probs[:] = net.lp_const - 0.5 * np.einsum("tij,tij->ti", noise, noise)
    last_obs, _ = sb3_adapter.rollout_start(model)
    last = net.value(np.asarray(last_obs, dtype=np.float32))
    # SB3's compute_returns_and_advantage, compiled: the same float32 numbers.
    _gae(buf.rewards, buf.values, buf.episode_starts, last, ended[-1], model.gamma, model.gae_lambda,
         buf.advantages)
    sb3_adapter.finish_rollout(model)


def _step_loop(model: PPO, env: FastVecNormalize, buf: sb3_adapter.RolloutArrays, net: NumpyPolicy,
               noise: np.ndarray, truncated: list, ended: np.ndarray) -> None:
    """The stepping loop of ``collect``: actions from the action net, raw rewards, observations, actions and
    episode starts into the buffer; each step's dones into ``ended``; where the next rollout starts into the model."""
    obs, starts = sb3_adapter.rollout_start(model)
    for k in range(model.n_steps):
        o = np.asarray(obs, dtype=np.float32)
        a = net.mean(o) + net.std * noise[k]
        # a goes into the buffer as drawn; the env clips what it applies to [-1, 1] (NaN -> 0)
        new_obs, rewards, dones, infos = env.step(a)
        sb3_adapter.count_steps(model, env.num_envs, infos, dones)
        if dones.any():
            idx = [i for i in np.flatnonzero(dones)
                   if infos[i].get("TimeLimit.truncated", False) and infos[i].get("terminal_observation") is not None]
            if idx:
                truncated.append((k, idx, np.stack([infos[i]["terminal_observation"] for i in idx])))
        _store_step(buf, k, o, a, rewards, starts)
        ended[k] = dones
        obs, starts = new_obs, dones
    sb3_adapter.set_rollout_start(model, obs, starts)


@njit(cache=True)
def _gae(rewards, values, episode_starts, last_values, last_dones, gamma: float, gae_lambda: float, advantages) -> None:
    """GAE(lambda) advantages (T, N) float32 of a rollout, as SB3's ``compute_returns_and_advantage``
    computes them: float32 arithmetic with gamma and gamma * lambda rounded to float32, its order."""
    g, gl, one = np.float32(gamma), np.float32(gamma * gae_lambda), np.float32(1.0)
    n_steps, n = rewards.shape
    last = np.zeros(n, dtype=np.float32)
    for t in range(n_steps - 1, -1, -1):
        for i in range(n):
            if t == n_steps - 1:
                nnt = one - (one if last_dones[i] else np.float32(0.0))
                nv = last_values[i]
            else:
                nnt = one - episode_starts[t + 1, i]
                nv = values[t + 1, i]
            delta = rewards[t, i] + g * nv * nnt - values[t, i]
            last[i] = delta + gl * nnt * last[i]
            advantages[t, i] = last[i]


@njit(cache=True)
def _store_step(buf, k: int, obs, action, reward, start) -> None:
    """Step k of N envs into the rollout buffer's (n_steps, N, ...) float32 arrays (``RolloutArrays``), as SB3's
    ``add`` stores it."""
    for i in range(obs.shape[0]):
        buf.observations[k, i, :] = obs[i, :]
        buf.actions[k, i, :] = action[i, :]
        buf.rewards[k, i] = reward[i]
        buf.episode_starts[k, i] = np.float32(1.0) if start[i] else np.float32(0.0)
