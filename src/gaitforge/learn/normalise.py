"""The observation normaliser, one formula for training, reading and export; and the training-time VecNormalize.

    x = clip((obs - mean) / sqrt(var + eps), -clip, clip)    in float64, as SB3's VecNormalize computes it, then float32

``FastVecNormalize`` (training) keeps the running statistics and applies it with the compiled kernel
``_normalize``; ``ObsNormaliser`` is it with the statistics of a saved ``vecnormalize.pkl`` frozen (every reader
of a run's policy), and ``ObsNormaliser.torch_module`` is the same maths as a torch module (the ONNX graph).
``load_vecnormalize`` reads the pickle, of this version or an older one.
"""

from __future__ import annotations

import math
import pickle
from pathlib import Path

import numpy as np
from numba import njit
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from .config import PPOConfig

#: Observations are clipped to +-this many standard deviations.
CLIP_OBS = 10.0


class ObsNormaliser:
    """Frozen observation statistics: ``norm(obs (..., d)) -> float32 (..., d)``, the formula of the module docstring."""

    def __init__(self, mean: np.ndarray, var: np.ndarray, eps: float, clip: float):
        self.mean = np.asarray(mean, dtype=np.float64)
        self.var = np.asarray(var, dtype=np.float64)
        self.eps, self.clip = float(eps), float(clip)

    @classmethod
    def of(cls, vn: VecNormalize) -> "ObsNormaliser | None":
        """The statistics of a VecNormalize as they are now; None when it does not normalise observations."""
        return cls(vn.obs_rms.mean, vn.obs_rms.var, vn.epsilon, vn.clip_obs) if vn.norm_obs else None

    @classmethod
    def load(cls, vecnorm_pkl: str | Path | None) -> "ObsNormaliser | None":
        """The statistics saved in ``vecnorm_pkl``; None when there is no such file or it normalised nothing."""
        if vecnorm_pkl is None or not Path(vecnorm_pkl).exists():
            return None
        return cls.of(load_vecnormalize(vecnorm_pkl))

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs)
        out = np.empty(obs.shape, dtype=np.float32)
        d = obs.shape[-1]
        _normalize(obs.reshape(-1, d), self.mean, self.var, self.eps, self.clip, out.reshape(-1, d))
        return out

    def torch_module(self):
        """A torch module ``obs (N, d) float32 -> (N, d) float32`` computing the same numbers (float64 inside)."""
        import torch

        norm = self

        class Normalise(torch.nn.Module):
            def __init__(self):
                super().__init__()
                self.register_buffer("mean", torch.from_numpy(norm.mean.copy()))
                self.register_buffer("std", torch.from_numpy(np.sqrt(norm.var + norm.eps)))
                self.clip = norm.clip

            def forward(self, obs):
                return torch.clamp((obs.double() - self.mean) / self.std, -self.clip, self.clip).float()

        return Normalise()


class _Unpickler(pickle.Unpickler):
    """Reads the training wrapper under the module path older runs pickled it with (``gaitforge.learn.ppo``)."""

    def find_class(self, module: str, name: str):
        if (module, name) == ("gaitforge.learn.ppo", "FastVecNormalize"):
            return FastVecNormalize
        return super().find_class(module, name)


def load_vecnormalize(vecnorm_pkl: str | Path, venv: VecEnv | None = None) -> VecNormalize:
    """A saved ``vecnormalize.pkl`` (SB3's ``VecNormalize.load``, which also reads older runs' files), on ``venv``
    if given (else with no env: its statistics only)."""
    with open(vecnorm_pkl, "rb") as f:
        vn = _Unpickler(f).load()
    if venv is not None:
        vn.set_venv(venv)
    return vn


def make_vec_normalize(venv: VecEnv, cfg: PPOConfig, gamma: float) -> "FastVecNormalize":
    """The training wrapper of ``venv`` as ``cfg`` switches observation and reward scaling on or off."""
    return FastVecNormalize(venv, norm_obs=cfg.normalize_obs, norm_reward=cfg.normalize_reward, gamma=gamma,
                            clip_obs=CLIP_OBS)


class FastVecNormalize(VecNormalize):
    """SB3's VecNormalize with the same statistics and formulas, without its per-step copies and ``np.var``.

    Saves as SB3's own VecNormalize (the same state), so SB3 alone loads the file.
    """

    #: False while ``rollout.collect`` runs: ``step_wait`` then returns the raw rewards (float32) and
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
                r.count, r.mean, r.var = _update_normalize(obs, r.mean, r.var, float(r.count), self.epsilon,
                                                           self.clip_obs, out)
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
        T = 1; ``rollout.collect`` once per rollout, on the raw rewards it kept while ``scale_in_step``
        was False.

        In four passes instead of T rounds of numpy calls: the running returns (compiled), each step's
        batch moments as ``_update_rms`` takes them (numpy's row sums and dot products), SB3's merges in
        sequence (compiled), the scaling (compiled).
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

    def save(self, save_path) -> None:
        """Pickle the state as a plain VecNormalize (no env, no running returns, as SB3 pickles it)."""
        plain = VecNormalize.__new__(VecNormalize)
        plain.__dict__.update({k: v for k, v in self.__dict__.items() if k != "scale_in_step"})
        with open(save_path, "wb") as f:
            pickle.dump(plain, f)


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
def _update_normalize(obs, mean, var, count: float, eps: float, clip: float, out):
    """RunningMeanStd.update(obs (N, D)), then ``_normalize`` into out with the new statistics; returns
    (count, mean, var) after the update, the statistics as new arrays (as SB3 assigns them).

    The batch moments as ``_update_rms`` computes them (sums in row order), merged with SB3's
    ``update_from_moments`` formulas term by term: the same float64 numbers (tested).
    """
    n, dim = obs.shape
    new_mean, new_var = np.empty_like(mean), np.empty_like(var)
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
    return n + count, new_mean, new_var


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
