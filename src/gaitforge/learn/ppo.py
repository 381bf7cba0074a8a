"""PPO set-up (stable-baselines3) for one shared policy over the population, round by round.

One round = one rollout of ``round_steps / population`` steps in each of the P envs, then
one PPO update.  ``Learner`` fills SB3's own rollout buffer with a lean collection loop
(``collect``) and runs SB3's ``train``, so the trainer can swap bodies between rounds.
The SB3 internals it touches: ``_last_obs`` / ``_last_episode_starts`` (where the next
rollout starts), the rollout buffer's arrays, and the counters restored on ``load``.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import torch
from numba import njit
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger, configure
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from ..config import need
from ..errors import UserError


@dataclass
class PPOConfig:
    """PPO's hyperparameters and threads (run config section ``ppo``); why these values: docs/DECISIONS.md."""

    learning_rate: float = 3e-4  #: Adam's step size
    n_epochs: int = 3  #: passes over each round's rollout (3, not 5: as good over 6 seeds, the update ~40 % cheaper)
    minibatches: int = 4  #: per round's rollout (batch size = round_steps / minibatches)
    gamma: float = 0.99  #: discount per control step
    gae_lambda: float = 0.95  #: GAE's lambda
    clip_range: float = 0.2  #: PPO's ratio clip
    ent_coef: float = 0.0  #: entropy bonus weight
    vf_coef: float = 0.5  #: value loss weight
    max_grad_norm: float = 0.5  #: gradient norm clip
    #: hidden layers of policy and value nets (tanh); [128, 128]: as good as [256, 256], the update ~45 % cheaper
    net_arch: list[int] = field(default_factory=lambda: [128, 128])
    log_std_init: float = -2.0  #: initial log std of the action noise (std 0.14)
    normalize_obs: bool = True  #: VecNormalize observation statistics, part of the policy's state
    normalize_reward: bool = True  #: VecNormalize's reward scaling by a running return std
    torch_threads: int = 1  #: for inference during collection: 1 is as fast as 2 and leaves a core to the physics
    train_threads: int = 2  #: for the PPO update, while the physics threads are idle

    def validate(self, key: str, round_steps: int) -> None:
        """ConfigError naming ``key.field``; ``round_steps``: the rollout the minibatches split."""
        need(self.learning_rate > 0, f"{key}.learning_rate", self.learning_rate, "must be > 0")
        need(self.n_epochs >= 1, f"{key}.n_epochs", self.n_epochs, "must be >= 1")
        need(self.minibatches >= 1 and round_steps % self.minibatches == 0, f"{key}.minibatches", self.minibatches,
             f"must be >= 1 and divide round_steps ({round_steps})")
        need(round_steps // max(self.minibatches, 1) >= 2, f"{key}.minibatches", self.minibatches,
             "leaves minibatches of fewer than 2 samples")
        for k in ("gamma", "gae_lambda"):
            need(0 < getattr(self, k) <= 1, f"{key}.{k}", getattr(self, k), "must be in (0, 1]")
        need(self.clip_range > 0, f"{key}.clip_range", self.clip_range, "must be > 0")
        need(self.ent_coef >= 0 and self.vf_coef >= 0, f"{key}.ent_coef", self.ent_coef, "coefficients must be >= 0")
        need(self.max_grad_norm > 0, f"{key}.max_grad_norm", self.max_grad_norm, "must be > 0")
        need(isinstance(self.net_arch, list) and len(self.net_arch) >= 1
             and all(isinstance(x, int) and not isinstance(x, bool) and x >= 1 for x in self.net_arch),
             f"{key}.net_arch", self.net_arch, "must be a list of positive layer widths")
        need(self.torch_threads >= 1, f"{key}.torch_threads", self.torch_threads, "must be >= 1")
        need(self.train_threads >= 1, f"{key}.train_threads", self.train_threads, "must be >= 1")


def make_vec_normalize(venv: VecEnv, cfg: PPOConfig, gamma: float) -> VecNormalize:
    return FastVecNormalize(venv, norm_obs=cfg.normalize_obs, norm_reward=cfg.normalize_reward, gamma=gamma,
                            clip_obs=10.0)


class Learner:
    """A PPO policy shared by all envs of a VecNormalize-wrapped population VecEnv."""

    def __init__(self, env: VecNormalize, cfg: PPOConfig, steps_per_env: int, seed: int,
                 tb_dir: str | Path | None = None):
        self.cfg = cfg
        self.train_threads = max(cfg.torch_threads, cfg.train_threads)
        _warm_up_matmul(self.train_threads)
        # torch.distributions re-checks every Normal's parameters and samples on each minibatch
        # (~4 % of the update); the numbers do not depend on it, and a NaN is caught after each
        # update instead (learn_round).
        torch.distributions.Distribution.set_default_validate_args(False)
        torch.set_num_threads(cfg.torch_threads)
        self.env = env
        n = env.num_envs * steps_per_env
        self.model = PPO(
            "MlpPolicy", env, learning_rate=cfg.learning_rate, n_steps=steps_per_env,
            batch_size=n // cfg.minibatches, n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda,
            clip_range=cfg.clip_range, ent_coef=cfg.ent_coef, vf_coef=cfg.vf_coef,
            max_grad_norm=cfg.max_grad_norm, seed=seed, verbose=0, device="cpu",
            policy_kwargs={"net_arch": list(cfg.net_arch), "log_std_init": cfg.log_std_init,
                           "activation_fn": torch.nn.Tanh},
        )
        # No tb_dir: a Logger with no outputs.  (SB3's configure(None, []) would make an empty
        # SB3-<time> folder in the system temp directory on every call.)
        self.logger: Logger = configure(str(tb_dir), ["tensorboard"]) if tb_dir else Logger(None, [])
        self.model.set_logger(self.logger)
        # What SB3's learn() would set up before its first rollout.
        self.model.ep_info_buffer = deque(maxlen=100)
        self.model.ep_success_buffer = deque(maxlen=100)

    def restart_episodes(self, obs: np.ndarray) -> None:
        """Tell SB3 every env just reset (after a body swap) and what they observe now."""
        self.model._last_obs = obs
        self.model._last_episode_starts = np.ones(self.env.num_envs, dtype=bool)

    def learn_round(self) -> dict[str, float]:
        """Collect one rollout (n_steps per env) and run one PPO update; returns SB3's train/ scalars."""
        m = self.model
        if m._last_obs is None:
            self.restart_episodes(self.env.reset())
        self.collect()
        m._update_current_progress_remaining(m.num_timesteps, max(m.num_timesteps, 1))
        torch.set_num_threads(self.train_threads)  # the physics threads are idle during the update
        try:
            m.train()
        finally:
            torch.set_num_threads(self.cfg.torch_threads)
        if not all(bool(torch.isfinite(p).all()) for p in m.policy.parameters()):
            raise UserError("training diverged: the PPO update made the policy's parameters non-finite "
                            f"(at step {m.num_timesteps:,}); what the run saved before this round is kept "
                            "(try a lower ppo.learning_rate)")
        return {k: float(v) for k, v in self.logger.name_to_value.items() if k.startswith("train/")}

    def collect(self) -> None:
        """SB3's ``collect_rollouts`` for our Gaussian MLP policy, with the forward pass in numpy.

        Same buffer contents and the same time-limit bootstrapping (rewards of truncated
        episodes get gamma * V(terminal obs)), but the policy, frozen during collection, runs
        as a few float32 numpy matmuls on the batch of P observations (~60-85 us for both nets
        against ~500 us for SB3's torch forward at this size): action = mean + std * N(0, 1) from
        numpy's global generator (checkpointed with the run), log-prob summed over the 33 dimensions.
        Only the action net runs inside the loop: the rollout's noise is drawn at once, and the reward
        scaling, the values, the truncation bootstraps, the log-probs and GAE are computed after it, step
        by step on the same batches: every buffer array is bit for bit that of a per-step loop (tested),
        and the work moved out of the loop no longer runs on caches the physics call has just emptied
        (~2x the warm cost inside it).
        ``tests/learn/test_ppo.py`` checks log-probs and values against SB3's ``evaluate_actions``.
        """
        m, env, policy, buf = self.model, self.env, self.model.policy, self.model.rollout_buffer
        policy.set_training_mode(False)
        buf.reset()
        net = _NumpyPolicy(policy)
        noise = np.random.standard_normal((m.n_steps, env.num_envs, net.std.shape[0])).astype(np.float32)
        truncated = []  # (step, envs, their terminal observations): bootstrapped after the loop
        ended = np.zeros((m.n_steps, env.num_envs), dtype=bool)
        env.scale_in_step = False  # the rewards are scaled after the loop (the same numbers)
        try:
            self._rollout(net, noise, truncated, ended)
        finally:
            env.scale_in_step = True
        env.scale_rewards(buf.rewards, ended)
        # The value net after the loop, on each step's observations as they were batched (the same
        # numbers as in the loop; there it ran on cold caches after every physics call).
        for k in range(m.n_steps):
            buf.values[k] = net.value(buf.observations[k])
        for k, idx, term in truncated:
            buf.rewards[k, idx] += m.gamma * net.value(term.astype(np.float32))
        buf.pos, buf.full = m.n_steps, True
        buf.log_probs[:] = net.lp_const - 0.5 * np.einsum("tij,tij->ti", noise, noise)
        last = net.value(np.asarray(m._last_obs, dtype=np.float32))
        # SB3's compute_returns_and_advantage, compiled (~5 ms of numpy calls a round): the same float32 numbers.
        _gae(buf.rewards, buf.values, buf.episode_starts, last, ended[-1], buf.gamma, buf.gae_lambda, buf.advantages)
        buf.returns = buf.advantages + buf.values

    def _rollout(self, net: "_NumpyPolicy", noise: np.ndarray, truncated: list, ended: np.ndarray) -> None:
        """The stepping loop of ``collect``: actions from the action net, raw rewards, observations,
        actions and episode starts into the buffer; where the next rollout starts into the model."""
        m, env, buf = self.model, self.env, self.model.rollout_buffer
        obs, starts = m._last_obs, m._last_episode_starts
        for k in range(m.n_steps):
            o = np.asarray(obs, dtype=np.float32)
            a = net.mean(o) + net.std * noise[k]
            # a goes into the buffer as drawn; the env clips what it applies to [-1, 1] (NaN -> 0)
            new_obs, rewards, dones, infos = env.step(a)
            m.num_timesteps += env.num_envs
            if dones.any():
                m._update_info_buffer(infos, dones)
                idx = [i for i in np.flatnonzero(dones)
                       if infos[i].get("TimeLimit.truncated", False) and infos[i].get("terminal_observation") is not None]
                if idx:
                    truncated.append((k, idx, np.stack([infos[i]["terminal_observation"] for i in idx])))
            _store_step(buf.observations, buf.actions, buf.rewards, buf.episode_starts, k, o, a, rewards, starts)
            ended[k] = dones
            obs, starts = new_obs, dones
        m._last_obs, m._last_episode_starts = obs, starts

    @property
    def num_timesteps(self) -> int:
        return int(self.model.num_timesteps)

    def save(self, policy_zip: Path, vecnorm_pkl: Path) -> None:
        """Policy, optimizer and counters (zip), and the normalisation statistics (pickle)."""
        self.model.save(policy_zip)
        self.env.save(str(vecnorm_pkl))

    def load(self, policy_zip: Path, vecnorm_pkl: Path) -> None:
        """Restore what ``save`` wrote into this learner (same env shapes)."""
        self.model.set_parameters(str(policy_zip), exact_match=True, device="cpu")
        from stable_baselines3.common.save_util import load_from_zip_file

        data, _, _ = load_from_zip_file(str(policy_zip), device="cpu")
        self.model.num_timesteps = int(data["num_timesteps"])
        self.model._n_updates = int(data.get("_n_updates", 0))
        loaded = VecNormalize.load(str(vecnorm_pkl), self.env.venv)
        if self.env.norm_obs:  # SB3 keeps no observation statistics without observation normalisation
            self.env.obs_rms = loaded.obs_rms
        self.env.ret_rms = loaded.ret_rms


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
def _store_step(observations, actions, rewards, episode_starts, k: int, obs, action, reward, start) -> None:
    """Step k of N envs into the rollout buffer's (n_steps, N, ...) float32 arrays, as SB3's ``add`` stores it."""
    for i in range(obs.shape[0]):
        observations[k, i, :] = obs[i, :]
        actions[k, i, :] = action[i, :]
        rewards[k, i] = reward[i]
        episode_starts[k, i] = np.float32(1.0) if start[i] else np.float32(0.0)


def _warm_up_matmul(threads: int) -> None:
    """One small matrix product and its backward pass with ``threads`` torch threads, now (results thrown away).

    Without it a few % of processes computed the first update's gradients another way and stayed on
    it (docs/DECISIONS.md, "a warm-up matmul").
    """
    torch.set_num_threads(threads)
    a = torch.ones(1250, 256, requires_grad=True)
    torch.tanh(a @ torch.ones(256, 256)).sum().backward()


class _NumpyPolicy:
    """A frozen float32 numpy copy of an SB3 MlpPolicy (tanh layers, separate pi and vf nets).

    ``__call__(obs (N, d)) -> (action mean (N, 33), value (N,))``.
    """

    def __init__(self, policy) -> None:
        def layers(seq):
            out = []
            for mod in seq:
                if isinstance(mod, torch.nn.Linear):
                    out.append((mod.weight.detach().numpy().T.copy(), mod.bias.detach().numpy().copy()))
                elif not isinstance(mod, torch.nn.Tanh):
                    raise TypeError(f"unsupported layer {mod!r} in the policy")
            return out

        ext = policy.mlp_extractor
        self.pi = layers(ext.policy_net) + layers([policy.action_net])
        self.vf = layers(ext.value_net) + layers([policy.value_net])
        log_std = policy.log_std.detach().numpy().astype(np.float64)
        self.std = np.exp(log_std).astype(np.float32)
        self.lp_const = float(-(log_std.sum() + 0.5 * math.log(2 * math.pi) * log_std.size))

    @staticmethod
    def _mlp(x: np.ndarray, layers) -> np.ndarray:
        for w, b in layers[:-1]:
            x = x @ w
            x += b
            np.tanh(x, out=x)
        w, b = layers[-1]
        x = x @ w
        x += b
        return x

    def mean(self, obs: np.ndarray) -> np.ndarray:
        """Action means (N, 33) of observations (N, d)."""
        return self._mlp(obs, self.pi)

    def value(self, obs: np.ndarray) -> np.ndarray:
        """Values (N,) of observations (N, d)."""
        return self._mlp(obs, self.vf)[:, 0]

    def __call__(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.mean(obs), self.value(obs)


class FastVecNormalize(VecNormalize):
    """SB3's VecNormalize with the same statistics and formulas, minus its per-step overheads.

    SB3 deep-copies every observation before normalising it and uses ``np.var``; at P = 10
    that was ~0.2 ms a step, as long as the policy's forward pass.  Pickles and loads like
    VecNormalize (``load_policy`` reads its ``obs_rms``).
    """

    #: False while ``Learner.collect`` runs: ``step_wait`` then returns the raw rewards (float32) and
    #: leaves the running returns alone, and ``scale_rewards`` replays them after the rollout.
    scale_in_step = True

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        self.old_obs, self.old_reward = obs, rewards
        if self.norm_obs and isinstance(obs, np.ndarray) and obs.ndim == 2:
            r = self.obs_rms
            # One compiled pass: the batch's moments, SB3's merge (new arrays, as SB3 assigns them)
            # and the normalisation with the updated statistics; bit-identical to the numpy path.
            out = np.empty(obs.shape, dtype=np.float32)
            if self.training:
                mean, var = np.empty_like(r.mean), np.empty_like(r.var)
                r.count = _update_normalize(obs, r.mean, r.var, float(r.count), mean, var, self.epsilon,
                                            self.clip_obs, out)
                r.mean, r.var = mean, var
            else:
                _normalize(obs, r.mean, r.var, self.epsilon, self.clip_obs, out)
            obs = out
        else:
            if self.training and self.norm_obs:
                _update_rms(self.obs_rms, obs)
            obs = self.normalize_obs(obs)
        if self.scale_in_step:
            out = np.empty((1,) + rewards.shape, dtype=np.float32)
            self.scale_rewards(rewards[None], dones[None], out)
            out = out[0]
        else:
            out = rewards
        for i in (np.flatnonzero(dones) if dones.any() else ()):
            if "terminal_observation" in infos[i]:
                infos[i]["terminal_observation"] = self.normalize_obs(infos[i]["terminal_observation"])
        return obs, out, dones, infos

    def scale_rewards(self, rewards: np.ndarray, dones: np.ndarray, out: np.ndarray | None = None) -> None:
        """SB3's reward handling over T steps: raw rewards (T, N) and their dones (T, N) in, out (T, N)
        float32 (default: rewards, in place) = the rewards as T calls of SB3's ``step_wait`` return them;
        the running returns and their statistics move on over the T steps.  ``step_wait`` calls it with
        T = 1; ``Learner.collect`` once per rollout, on the raw rewards it kept while ``scale_in_step``
        was False.

        In four passes instead of T rounds of ~20 numpy calls (~10 ms a round of 500 steps): the
        running returns (compiled), each step's batch moments as ``_update_rms`` takes them (numpy's
        row sums and dot products), SB3's merges in sequence (compiled), the scaling (compiled).
        """
        out = rewards if out is None else out
        t, n = rewards.shape
        rms = self.ret_rms
        if self.training:
            ret = np.empty((t, n))
            _running_returns(self.returns, self.gamma, rewards, dones, ret)
            bmean = np.add.reduce(ret, axis=1) / n
            d = ret - bmean[:, None]
            bvar = np.array([np.dot(row, row) for row in d]) / n
            var_after = np.empty(t)
            mean, var, count = _merge_steps(float(rms.mean), float(rms.var), float(rms.count), bmean, bvar, n,
                                            var_after)
            rms.mean, rms.var, rms.count = np.float64(mean), np.float64(var), count
        else:
            self.returns[dones.any(axis=0)] = 0  # SB3 restarts ended returns, training or not
            var_after = np.full(t, float(rms.var))
        if self.norm_reward:
            _scale_steps(rewards, var_after, self.epsilon, self.clip_reward, out)
        else:
            out[:] = rewards

    def normalize_obs(self, obs):
        if not self.norm_obs or not isinstance(obs, np.ndarray):
            return super().normalize_obs(obs)
        r = self.obs_rms
        out = np.empty(obs.shape, dtype=np.float32)
        _normalize(obs.reshape(-1, obs.shape[-1]), r.mean, r.var, self.epsilon, self.clip_obs,
                   out.reshape(-1, obs.shape[-1]))
        return out

    def normalize_reward(self, reward: np.ndarray) -> np.ndarray:
        if self.norm_reward:
            reward = _clip(reward / np.sqrt(self.ret_rms.var + self.epsilon), self.clip_reward)
        return reward.astype(np.float32)


def _clip(x: np.ndarray, c: float) -> np.ndarray:
    """``np.clip(x, -c, c)`` in place (the same numbers, NaN kept), without np.clip's Python wrapper."""
    np.maximum(x, -c, out=x)
    return np.minimum(x, c, out=x)


def _update_rms(rms, arr: np.ndarray) -> None:
    """RunningMeanStd.update with a cheaper variance (same moments, same parallel-merge formula)."""
    arr = np.asarray(arr, dtype=np.float64)
    n = arr.shape[0]
    mean = np.add.reduce(arr, axis=0) / n  # what arr.mean(axis=0) computes, minus its Python wrapper
    d = arr - mean
    var = (np.einsum("i...,i...->...", d, d) / n) if arr.ndim > 1 else np.dot(d, d) / n
    rms.update_from_moments(mean, var, n)


@njit(cache=True)
def _normalize(obs, mean, var, eps: float, clip: float, out) -> None:
    """out (N, D) float32 = clip((obs - mean) / sqrt(var + eps), -clip, clip): VecNormalize's numbers."""
    n, dim = obs.shape
    for j in range(dim):
        s = math.sqrt(var[j] + eps)
        for i in range(n):
            x = (np.float64(obs[i, j]) - mean[j]) / s
            out[i, j] = min(max(x, -clip), clip)  # NaN stays NaN, as with np.maximum / np.minimum


@njit(cache=True)
def _update_normalize(obs, mean, var, count: float, new_mean, new_var, eps: float, clip: float, out) -> float:
    """RunningMeanStd.update(obs (N, D)) into new_mean/new_var, then ``_normalize`` with them; returns the new count.

    The batch moments as ``_update_rms`` computes them (sums in row order), merged with SB3's
    ``update_from_moments`` formulas term by term: the same float64 numbers (tested).
    """
    n, dim = obs.shape
    for j in range(dim):
        s = np.float64(obs[0, j])
        for i in range(1, n):
            s += np.float64(obs[i, j])
        bmean = s / n
        acc = 0.0
        for i in range(n):
            d = np.float64(obs[i, j]) - bmean
            acc += d * d
        new_mean[j], new_var[j] = _merge(mean[j], var[j], count, bmean, acc / n, n)
    _normalize(obs, new_mean, new_var, eps, clip, out)
    return n + count


@njit(cache=True)
def _merge(mean: float, var: float, count: float, bmean: float, bvar: float, n: int) -> tuple[float, float]:
    """SB3's ``RunningMeanStd.update_from_moments`` for one statistic, term by term: (new mean, new var)."""
    delta = bmean - mean
    tot = count + n
    new_mean = mean + delta * n / tot
    m_2 = var * count + bvar * n + delta * delta * count * n / (count + n)
    return new_mean, m_2 / (count + n)


@njit(cache=True)
def _running_returns(returns, gamma: float, rewards, dones, out) -> None:
    """VecNormalize's running returns over T steps: out[k] = returns after step k's discount (T, N);
    returns (N,) moves on in place, restarting at 0 after an env's episode ended."""
    for k in range(rewards.shape[0]):
        for i in range(rewards.shape[1]):
            returns[i] = returns[i] * gamma + np.float64(rewards[k, i])
            out[k, i] = returns[i]
            if dones[k, i]:
                returns[i] = 0.0


@njit(cache=True)
def _merge_steps(mean: float, var: float, count: float, bmean, bvar, n: int, var_after) -> tuple[float, float, float]:
    """T successive ``_merge`` calls (one per step's batch moments); var_after (T,) out: the variance
    after each; returns the final (mean, var, count)."""
    for k in range(bmean.shape[0]):
        mean, var = _merge(mean, var, count, bmean[k], bvar[k], n)
        count = n + count
        var_after[k] = var
    return mean, var, count


@njit(cache=True)
def _scale_steps(rewards, var_after, eps: float, clip: float, out) -> None:
    """out (T, N) float32 = clip(rewards / sqrt(var_after[k] + eps), -clip, clip) in float64: VecNormalize's
    normalize_reward with step k's return variance."""
    for k in range(rewards.shape[0]):
        s = math.sqrt(var_after[k] + eps)
        for i in range(rewards.shape[1]):
            out[k, i] = np.float32(min(max(np.float64(rewards[k, i]) / s, -clip), clip))


def deterministic_actions(policy, normalizer: VecNormalize) -> Callable[[np.ndarray], np.ndarray]:
    """``act(obs (N, obs)) -> actions (N, nu)`` float64: the policy's mean on normalised observations, clipped to
    [-1, 1] (SB3's deterministic action), from the live policy and normaliser; neither is changed."""
    net = _NumpyPolicy(policy)

    def act(obs: np.ndarray) -> np.ndarray:
        o = normalizer.normalize_obs(np.asarray(obs, dtype=np.float32))
        return np.clip(net.mean(o), -1.0, 1.0).astype(np.float64)

    return act


def load_policy(policy_zip: str | Path, vecnorm_pkl: str | Path | None) -> Callable[[np.ndarray], np.ndarray]:
    """A deterministic policy ``act(obs (92,) or (N, 92)) -> action (33,) or (N, 33)`` from saved files."""
    model = PPO.load(str(policy_zip), device="cpu")
    rms = None
    if vecnorm_pkl is not None and Path(vecnorm_pkl).exists():
        import pickle

        with open(vecnorm_pkl, "rb") as f:
            vn = pickle.load(f)
        rms = (vn.obs_rms, vn.clip_obs, vn.epsilon) if vn.norm_obs else None

    def act(obs: np.ndarray) -> np.ndarray:
        o = np.asarray(obs, dtype=np.float32)
        if rms is not None:
            r, clip, eps = rms
            o = np.clip((o - r.mean) / np.sqrt(r.var + eps), -clip, clip).astype(np.float32)
        a, _ = model.predict(o, deterministic=True)
        return a

    return act
