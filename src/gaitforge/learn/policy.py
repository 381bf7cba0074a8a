"""A policy's deterministic actions: of a run's saved files (every reader) and of the live policy (the trainer).

``load_policy(policy.zip, vecnormalize.pkl)`` is the one loader: eval, gait, play, map, export and the studies
read a run's policy through it (``report.runs.RunData.load_policy`` picks the files).  Both paths give
``act(obs) -> clip(mean of the policy's Gaussian on the normalised obs, -1, 1)``, SB3's deterministic action.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Callable

import numpy as np
from stable_baselines3.common.vec_env import VecNormalize

from . import sb3_adapter
from .normalise import ObsNormaliser


class NumpyPolicy:
    """A frozen float32 numpy copy of an SB3 MlpPolicy (tanh layers, separate pi and vf nets) or of a
    ``film.FiLMPolicy``.

    ``__call__(obs (N, d)) -> (action mean (N, nu), value (N,))``; ``std`` (nu,) float32 and ``lp_const``, the
    Gaussian's log-density at its mean, for sampling and log-probs.
    """

    def __init__(self, policy) -> None:
        film = sb3_adapter.numpy_nets(policy)
        if film is None:
            self.pi, self.vf, log_std = sb3_adapter.mlp_layers(policy)
            self._pi = lambda x: self._mlp(x, self.pi)
            self._vf = lambda x: self._mlp(x, self.vf)
        else:
            self._pi, self._vf, log_std = film
        log_std = log_std.astype(np.float64)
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
        """Action means (N, nu) of observations (N, d)."""
        return self._pi(obs)

    def value(self, obs: np.ndarray) -> np.ndarray:
        """Values (N,) of observations (N, d)."""
        return self._vf(obs)[:, 0]

    def __call__(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.mean(obs), self.value(obs)


def deterministic_actions(policy, normalizer: VecNormalize) -> Callable[[np.ndarray], np.ndarray]:
    """``act(obs (N, obs)) -> actions (N, nu)`` float64: the policy's mean on normalised observations, clipped to
    [-1, 1] (SB3's deterministic action), from the live policy and normaliser; neither is changed."""
    net = NumpyPolicy(policy)

    def act(obs: np.ndarray) -> np.ndarray:
        o = normalizer.normalize_obs(np.asarray(obs, dtype=np.float32))
        return np.clip(net.mean(o), -1.0, 1.0).astype(np.float64)

    return act


class SavedPolicy:
    """A run's saved policy and its observation normaliser (None: the run did not normalise observations).

    Called, ``act(obs (d,) or (N, d)) -> action (nu,) or (N, nu)``: SB3's deterministic action (``predict``) on
    the normalised observation.
    """

    def __init__(self, model, normaliser: ObsNormaliser | None):
        self.model, self.normaliser = model, normaliser
        self.obs_size = int(model.observation_space.shape[0])
        self.nu = int(model.action_space.shape[0])

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        o = np.asarray(obs, dtype=np.float32)
        if self.normaliser is not None:
            o = self.normaliser(o)
        a, _ = self.model.predict(o, deterministic=True)
        return a

    def torch_module(self):
        """A torch module ``obs (N, d) float32 -> action (N, nu) float32``, the same deterministic action: the
        normaliser, the Gaussian's mean and the clip to the action space."""
        import torch

        low = torch.from_numpy(np.asarray(self.model.action_space.low, np.float32))
        high = torch.from_numpy(np.asarray(self.model.action_space.high, np.float32))
        norm = self.normaliser.torch_module() if self.normaliser is not None else torch.nn.Identity()
        mean = sb3_adapter.action_mean_module(self.model.policy)

        class Deterministic(torch.nn.Module):
            def __init__(self):
                super().__init__()
                self.norm, self.mean = norm, mean
                self.register_buffer("low", low)
                self.register_buffer("high", high)

            def forward(self, obs):
                return torch.minimum(torch.maximum(self.mean(self.norm(obs)), self.low), self.high)

        return Deterministic().eval()


def load_policy(policy_zip: str | Path, vecnorm_pkl: str | Path | None) -> SavedPolicy:
    """The saved policy of ``policy_zip`` with the observation statistics of ``vecnorm_pkl`` (None or no such
    file: raw observations)."""
    return SavedPolicy(sb3_adapter.load_ppo(policy_zip), ObsNormaliser.load(vecnorm_pkl))
