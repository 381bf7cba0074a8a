"""PPO (stable-baselines3) for one shared policy over the population, round by round.

One round = one rollout of ``round_steps / population`` steps in each of the P envs (``rollout.collect``), then
one PPO update (SB3's ``train``), so the trainer can swap bodies between rounds.  The settings are
``config.PPOConfig``, the observation and reward scaling ``normalise.FastVecNormalize``, the SB3 internals this
relies on ``sb3_adapter``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.logger import Logger

from ..errors import UserError
from . import sb3_adapter
from .config import PPOConfig
from .normalise import FastVecNormalize, load_vecnormalize
from .rollout import collect


class Learner:
    """A PPO policy shared by all envs of a FastVecNormalize-wrapped population VecEnv."""

    def __init__(self, env: FastVecNormalize, cfg: PPOConfig, steps_per_env: int, seed: int,
                 tb_dir: str | Path | None = None, total_steps: int | None = None,
                 genome: tuple[int, int] | None = None, mirror: tuple[np.ndarray, ...] | None = None):
        """``total_steps``: the run's, over which ``cfg.anneal_lr`` lowers the learning rate (required with it);
        ``genome``: the observation's genome columns (start, stop), which ``cfg.genome_film`` reads; ``mirror``:
        (observation perm, sign, action perm, sign), the body's left-right mirror, which ``cfg.mirror_coef`` needs."""
        if cfg.anneal_lr and not total_steps:
            raise ValueError("ppo.anneal_lr needs the run's total_steps")
        self.cfg = cfg
        self.total_steps = total_steps if cfg.anneal_lr else None
        self.train_threads = max(cfg.torch_threads, cfg.train_threads)
        _warm_up_matmul(self.train_threads)
        # torch.distributions re-checks every Normal's parameters and samples on each minibatch; the numbers do
        # not depend on it, and a NaN is caught after each update instead (learn_round).
        torch.distributions.Distribution.set_default_validate_args(False)
        torch.set_num_threads(cfg.torch_threads)
        self.env = env
        self.model = sb3_adapter.new_ppo(env, cfg, steps_per_env, seed, tb_dir, genome, mirror)
        self.logger: Logger = self.model.logger

    def restart_episodes(self, obs: np.ndarray) -> None:
        """Tell SB3 every env just reset (after a body swap) and what they observe now."""
        sb3_adapter.set_rollout_start(self.model, obs, np.ones(self.env.num_envs, dtype=bool))

    def learn_round(self) -> dict[str, float]:
        """Collect one rollout (n_steps per env) and run one PPO update; returns SB3's train/ scalars."""
        m = self.model
        if sb3_adapter.rollout_start(m)[0] is None:
            self.restart_episodes(self.env.reset())
        self.collect()
        torch.set_num_threads(self.train_threads)  # the physics threads are idle during the update
        try:
            scalars = sb3_adapter.train(m, self.total_steps)
        finally:
            torch.set_num_threads(self.cfg.torch_threads)
        if not all(bool(torch.isfinite(p).all()) for p in m.policy.parameters()):
            raise UserError("training diverged: the PPO update made the policy's parameters non-finite "
                            f"(at step {m.num_timesteps:,}); what the run saved before this round is kept "
                            "(try a lower ppo.learning_rate)")
        return scalars

    def collect(self) -> None:
        """One rollout into SB3's buffer (``rollout.collect``)."""
        collect(self.model, self.env)

    @property
    def num_timesteps(self) -> int:
        return int(self.model.num_timesteps)

    def save(self, policy_zip: Path, vecnorm_pkl: Path) -> None:
        """Policy, optimizer and counters (zip), and the normalisation statistics (pickle)."""
        self.model.save(policy_zip)
        self.env.save(str(vecnorm_pkl))

    def load(self, policy_zip: Path, vecnorm_pkl: Path) -> None:
        """Restore what ``save`` wrote into this learner (same env shapes)."""
        sb3_adapter.restore(self.model, policy_zip)
        loaded = load_vecnormalize(vecnorm_pkl, self.env.venv)
        if self.env.norm_obs:  # SB3 keeps no observation statistics without observation normalisation
            self.env.obs_rms = loaded.obs_rms
        self.env.ret_rms = loaded.ret_rms


def _warm_up_matmul(threads: int) -> None:
    """One small matrix product and its backward pass with ``threads`` torch threads, now (results thrown away).

    Without it some processes computed the first update's gradients another way and stayed on it
    (docs/DECISIONS.md, "a warm-up matmul").
    """
    torch.set_num_threads(threads)
    a = torch.ones(1250, 256, requires_grad=True)
    torch.tanh(a @ torch.ones(256, 256)).sum().backward()
