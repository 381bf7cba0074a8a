"""Every internal of stable-baselines3's PPO that gaitforge relies on, in one file: a new SB3 version is checked here
(and in ``normalise.FastVecNormalize``, which extends SB3's VecNormalize).

gaitforge runs SB3's PPO update (``train``) but not its ``learn`` loop: ``rollout.collect`` fills SB3's rollout
buffer itself, so this module sets up what ``learn`` would, moves the fields where the next rollout starts
(``_last_obs``, ``_last_episode_starts``), the step and update counters and the episode-info buffer, hands out
the buffer's arrays, and reads the MLP policy's layers for the numpy and torch copies of its forward pass.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger, configure
from stable_baselines3.common.utils import LinearSchedule
from stable_baselines3.common.vec_env import VecEnv

from .config import PPOConfig
from .film import FiLMExtractor, FiLMPolicy, numpy_forward
from .mirror import MirrorPPO, mirror_maps


def new_ppo(env: VecEnv, cfg: PPOConfig, steps_per_env: int, seed: int, tb_dir: str | Path | None,
            genome: tuple[int, int] | None = None, mirror: tuple[np.ndarray, ...] | None = None) -> PPO:
    """SB3's PPO with ``cfg``'s settings (a tanh MLP, or with ``cfg.genome_film`` the FiLM policy of the
    observation's genome columns ``genome`` (start, stop)), rollouts of ``steps_per_env`` per env, ready for
    rounds; logging to TensorBoard in ``tb_dir``, or nowhere.  With ``cfg.mirror_coef`` > 0 it is
    ``mirror.MirrorPPO``, ``mirror`` its maps: (observation perm, sign, action perm, sign)."""
    if cfg.mirror_coef > 0 and mirror is None:
        raise ValueError("ppo.mirror_coef needs the observation's and the action's mirror maps")
    n = env.num_envs * steps_per_env
    kwargs = {"net_arch": list(cfg.net_arch), "log_std_init": cfg.log_std_init, "activation_fn": torch.nn.Tanh}
    policy = "MlpPolicy"
    if cfg.genome_film:
        if genome is None:
            raise ValueError("ppo.genome_film needs the observation's genome columns")
        policy, kwargs["genome"] = FiLMPolicy, genome
    model = (MirrorPPO if cfg.mirror_coef > 0 else PPO)(
        policy, env, n_steps=steps_per_env,
        learning_rate=LinearSchedule(cfg.learning_rate, 0.0, 1.0) if cfg.anneal_lr else cfg.learning_rate,
        batch_size=n // cfg.minibatches, n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda,
        clip_range=cfg.clip_range, ent_coef=cfg.ent_coef, vf_coef=cfg.vf_coef,
        max_grad_norm=cfg.max_grad_norm, seed=seed, verbose=0, device="cpu",
        policy_kwargs=kwargs,
    )
    if cfg.mirror_coef > 0:
        model.mirror_coef = float(cfg.mirror_coef)
        model.mirror = mirror_maps(mirror, env)
    # No tb_dir: a Logger with no outputs (SB3's configure(None, []) would make an empty SB3-<time> folder in the
    # system temp directory on every call).
    model.set_logger(configure(str(tb_dir), ["tensorboard"]) if tb_dir else Logger(None, []))
    # What SB3's learn() would set up before its first rollout.
    model.ep_info_buffer = deque(maxlen=100)
    model.ep_success_buffer = deque(maxlen=100)
    return model


def rollout_start(model: PPO) -> tuple[np.ndarray | None, np.ndarray]:
    """(observations, episode starts) where the next rollout starts; observations None before the first."""
    return model._last_obs, model._last_episode_starts


def set_rollout_start(model: PPO, obs: np.ndarray, episode_starts: np.ndarray) -> None:
    model._last_obs, model._last_episode_starts = obs, episode_starts


def count_steps(model: PPO, n: int, infos: list[dict], dones: np.ndarray) -> None:
    """One vector step of ``n`` envs taken: the step counter, and the episode infos of the envs that are done."""
    model.num_timesteps += n
    if dones.any():
        model._update_info_buffer(infos, dones)


class RolloutArrays(NamedTuple):
    """SB3's rollout buffer's float32 arrays, (n_steps, n_envs) or (n_steps, n_envs, size), filled in place."""

    observations: np.ndarray
    actions: np.ndarray
    rewards: np.ndarray
    episode_starts: np.ndarray
    values: np.ndarray
    log_probs: np.ndarray
    advantages: np.ndarray


def empty_rollout(model: PPO) -> RolloutArrays:
    """The buffer emptied, its arrays to fill: ``finish_rollout`` then hands it to ``train``."""
    buf = model.rollout_buffer
    buf.reset()
    return RolloutArrays(buf.observations, buf.actions, buf.rewards, buf.episode_starts, buf.values,
                         buf.log_probs, buf.advantages)


def finish_rollout(model: PPO) -> None:
    """The buffer full: returns = advantages + values, as SB3's ``compute_returns_and_advantage`` leaves them."""
    buf = model.rollout_buffer
    buf.returns = buf.advantages + buf.values
    buf.pos, buf.full = model.n_steps, True


def train(model: PPO, total_steps: int | None = None) -> dict[str, float]:
    """SB3's PPO update on the full buffer; returns SB3's train/ scalars.  ``total_steps``: the run's, for a
    learning-rate schedule (the update takes the share of the run left when this round's rollout began); None:
    the schedule's end value (a constant rate's only one)."""
    if total_steps is None:
        model._update_current_progress_remaining(model.num_timesteps, max(model.num_timesteps, 1))
    else:
        started = model.num_timesteps - model.n_steps * model.n_envs
        model._update_current_progress_remaining(max(started, 0), max(total_steps, 1))
    model.train()
    return {k: float(v) for k, v in model.logger.name_to_value.items() if k.startswith("train/")}


def restore(model: PPO, policy_zip: str | Path) -> None:
    """A saved policy.zip's parameters, optimiser state and counters into ``model`` (same shapes)."""
    from stable_baselines3.common.save_util import load_from_zip_file

    model.set_parameters(str(policy_zip), exact_match=True, device="cpu")
    data, _, _ = load_from_zip_file(str(policy_zip), device="cpu")
    model.num_timesteps = int(data["num_timesteps"])
    model._n_updates = int(data.get("_n_updates", 0))


def load_ppo(policy_zip: str | Path) -> PPO:
    """A saved policy.zip as SB3's PPO, on the CPU."""
    return PPO.load(str(policy_zip), device="cpu")


Layers = list[tuple[np.ndarray, np.ndarray]]


def mlp_layers(policy) -> tuple[Layers, Layers, np.ndarray]:
    """(action net, value net, log std) of an SB3 MlpPolicy with tanh layers and separate nets, as float32 numpy:
    each net a list of (weight (in, out), bias (out,)), tanh between them."""

    def layers(seq) -> Layers:
        out = []
        for mod in seq:
            if isinstance(mod, torch.nn.Linear):
                out.append((mod.weight.detach().numpy().T.copy(), mod.bias.detach().numpy().copy()))
            elif not isinstance(mod, torch.nn.Tanh):
                raise TypeError(f"unsupported layer {mod!r} in the policy")
        return out

    ext = policy.mlp_extractor
    return (layers(ext.policy_net) + layers([policy.action_net]), layers(ext.value_net) + layers([policy.value_net]),
            policy.log_std.detach().numpy())


NumpyNet = Callable[[np.ndarray], np.ndarray]


def numpy_nets(policy) -> tuple[NumpyNet, NumpyNet, np.ndarray] | None:
    """(action mean, value, log std) of a FiLMPolicy as float32 numpy: ``mean(x (N, d)) -> (N, nu)``,
    ``value(x) -> (N, 1)``; None for any other policy (``mlp_layers`` reads those)."""
    ext = policy.mlp_extractor
    if not isinstance(ext, FiLMExtractor):
        return None
    return (numpy_forward(ext.policy_net, policy.action_net), numpy_forward(ext.value_net, policy.value_net),
            policy.log_std.detach().numpy())


def action_mean_module(policy) -> torch.nn.Module:
    """The torch module ``x (N, d) -> the Gaussian's mean (N, nu)`` of an SB3 MlpPolicy (its own layers)."""
    return torch.nn.Sequential(policy.mlp_extractor.policy_net, policy.action_net)
