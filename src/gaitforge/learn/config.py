"""PPO's settings: the run config's ``ppo`` section, its defaults those of the default run."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..config import need


@dataclass
class PPOConfig:
    """PPO's hyperparameters and threads (run config section ``ppo``); the defaults are the default run's and the
    seed presets set their own (``run.config``). Why these values: docs/DECISIONS.md."""

    learning_rate: float = 3e-4
    """Adam's step size"""
    anneal_lr: bool = False
    """the step size falls linearly from learning_rate towards 0 over the run's total_steps, as CleanRL's
    anneal_lr (each round's update at the share of the run still to come); off: constant"""
    n_epochs: int = 5
    """passes over each round's rollout"""
    minibatches: int = 8
    """minibatches per round's rollout (batch size = round_steps / minibatches)"""
    gamma: float = 0.99
    """discount per control step"""
    gae_lambda: float = 0.95
    """GAE's lambda"""
    clip_range: float = 0.2
    """PPO's ratio clip"""
    ent_coef: float = 0.0
    """entropy bonus weight"""
    vf_coef: float = 0.5
    """value loss weight"""
    max_grad_norm: float = 0.5
    """gradient norm clip"""
    net_arch: list[int] = field(default_factory=lambda: [128, 128])
    """hidden layer widths of the policy net and of the value net (tanh)"""
    genome_film: bool = False
    """the observed genome also scales and shifts every hidden unit of both nets (``learn.film``: FiLM from a
    code of the genome, zero at the start); off: a plain MLP, the genome only among its inputs"""
    mirror_coef: float = 0.0
    """weight of the left-right mirror loss (``learn.mirror``, Yu, Turk & Liu 2018): the policy's action for a body's
    mirror image should be the mirror image of its action; 0: off (SB3's update as it is)"""
    log_std_init: float = -1.0
    """initial log std of the action noise (std 0.37)"""
    normalize_obs: bool = True
    """scale observations by running statistics, which are part of the saved policy (``learn.normalise``)"""
    normalize_reward: bool = True
    """scale rewards by a running std of the discounted return"""
    torch_threads: int = 1
    """torch threads while collecting (the policy's forward pass), leaving the other cores to the physics"""
    train_threads: int = 2
    """torch threads for the PPO update, while the physics threads are idle"""

    def validate(self, key: str, round_steps: int) -> None:
        """ConfigError naming ``key.field``; ``round_steps``: the rollout the minibatches split."""
        need(self.learning_rate > 0, f"{key}.learning_rate", self.learning_rate, "must be > 0")
        need(isinstance(self.anneal_lr, bool), f"{key}.anneal_lr", self.anneal_lr, "must be true or false")
        need(isinstance(self.mirror_coef, (int, float)) and not isinstance(self.mirror_coef, bool)
             and 0 <= self.mirror_coef < float("inf"), f"{key}.mirror_coef", self.mirror_coef,
             "must be a number >= 0 (0: off)")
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
        need(isinstance(self.genome_film, bool), f"{key}.genome_film", self.genome_film, "must be true or false")
        need(self.torch_threads >= 1, f"{key}.torch_threads", self.torch_threads, "must be >= 1")
        need(self.train_threads >= 1, f"{key}.train_threads", self.train_threads, "must be >= 1")
