"""PPO set-up (stable-baselines3) for one shared policy over the population, round by round.

One round = one SB3 rollout of ``round_steps / population`` steps in each of the P envs,
then one PPO update.  ``Learner`` drives SB3's own ``collect_rollouts`` and ``train``
so the trainer can swap bodies between rounds; SB3's observation pointer
(``_last_obs``) is the one private field it touches, in ``restart_episodes``.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Callable

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Logger, configure
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from ..run.config import PPOSection


def make_vec_normalize(venv: VecEnv, cfg: PPOSection, gamma: float) -> VecNormalize:
    return VecNormalize(venv, norm_obs=cfg.normalize_obs, norm_reward=cfg.normalize_reward, gamma=gamma,
                        clip_obs=10.0)


class Learner:
    """A PPO policy shared by all envs of a VecNormalize-wrapped population VecEnv."""

    def __init__(self, env: VecNormalize, cfg: PPOSection, steps_per_env: int, seed: int,
                 tb_dir: str | Path | None = None):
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
        self.logger: Logger = configure(str(tb_dir), ["tensorboard"]) if tb_dir else configure(None, [])
        self.model.set_logger(self.logger)
        self._callback = _NoOp()
        self._callback.init_callback(self.model)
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
        m.policy.set_training_mode(False)
        m.collect_rollouts(self.env, self._callback, m.rollout_buffer, n_rollout_steps=m.n_steps)
        m._update_current_progress_remaining(m.num_timesteps, max(m.num_timesteps, 1))
        m.train()
        return {k: float(v) for k, v in self.logger.name_to_value.items() if k.startswith("train/")}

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
        self.env.obs_rms, self.env.ret_rms = loaded.obs_rms, loaded.ret_rms


class _NoOp(BaseCallback):
    def _on_step(self) -> bool:
        return True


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
