"""A left-right mirror loss for the shared policy (``ppo.mirror_coef``), after Yu, Turk & Liu 2018 ("Learning
Symmetric and Low-Energy Locomotion"): every PPO minibatch also pays

    mirror_coef * mean over the batch and the action's components of (mu(s) - M_a mu(M_s s))^2

where mu is the policy's action mean, M_s the observation of the body's mirror image (``TaskKind.observation_mirror``)
and M_a the mirror of an action (``BodyPlan.joint_mirror``).  A body mirrored left for right is a body of the same
genome, so a policy for every body should do the mirror image of what it does: the loss asks for that on every
sampled state, both halves learned, as in Yu et al.

The policy sees normalised observations, so the observation's ``Mirror`` maps a normalised observation to the
normalised observation of its mirror image under the normaliser's statistics of the moment.  The update is SB3's
``PPO.train`` with that term added (``MirrorPPO.train``: the only change is marked); the saved policy is a plain SB3
policy, so eval, export and every reader load it as any other.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from stable_baselines3 import PPO
from stable_baselines3.common.utils import explained_variance


class Mirror:
    """``m(x (B, d)) -> sign * x[:, perm]``, the mirror images of observations or actions; ``perm``, ``sign``: the
    raw values' mirror.  With ``env``, the FastVecNormalize whose statistics normalised the observations x (read at
    each call), x and the result are normalised: the raw image of the raw observation, normalised again."""

    def __init__(self, perm: np.ndarray, sign: np.ndarray, env=None):
        self.perm = torch.as_tensor(np.asarray(perm, dtype=np.int64))
        self.sign = torch.as_tensor(np.asarray(sign, dtype=np.float32))
        self.env = env

    def __call__(self, x: torch.Tensor) -> torch.Tensor:
        env = self.env
        if env is None or not env.norm_obs:
            return self.sign * x[:, self.perm]
        r = env.obs_rms
        mean = torch.as_tensor(r.mean, dtype=torch.float32)
        scale = torch.as_tensor(np.sqrt(r.var + env.epsilon), dtype=torch.float32)
        raw = x[:, self.perm] * scale[self.perm] + mean[self.perm]  # the raw observation, mirrored and signed below
        return torch.clamp((self.sign * raw - mean) / scale, -env.clip_obs, env.clip_obs)


def mirror_maps(maps: tuple[np.ndarray, ...], env=None) -> tuple[Mirror, Mirror]:
    """(the observation's Mirror under ``env``'s statistics, the action's) of ``maps``: (observation perm, sign,
    action perm, sign), as ``RunConfig.mirror`` gives them."""
    return Mirror(maps[0], maps[1], env), Mirror(maps[2], maps[3])


def mirror_loss(policy, obs: torch.Tensor, obs_mirror: Mirror, act_mirror: Mirror) -> torch.Tensor:
    """mean((mu(s) - M_a mu(M_s s))^2) of an SB3 ActorCriticPolicy over observations ``obs`` (B, d)."""
    both = torch.cat([obs, obs_mirror(obs)])
    mu = policy.get_distribution(both).distribution.mean
    own, image = mu[:len(obs)], mu[len(obs):]
    return torch.mean((own - act_mirror(image)) ** 2)


class MirrorPPO(PPO):
    """SB3's PPO whose update also pays ``mirror_coef * mirror_loss``; ``mirror``: the observation's and the action's
    Mirror (``mirror_maps``), set after construction.  Saves as SB3's PPO (the maps are not saved: the learner sets
    them again)."""

    mirror_coef: float = 0.0
    mirror: tuple[Mirror, Mirror] | None = None

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "mirror", "mirror_coef"]

    def train(self) -> None:
        """SB3 2.9.2's ``PPO.train`` (no value clipping, no target KL, Box actions: what ``sb3_adapter.new_ppo``
        sets up), plus the mirror term."""
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)
        clip_range = self.clip_range(self._current_progress_remaining)
        entropy_losses, pg_losses, value_losses, clip_fractions, mirror_losses = [], [], [], [], []
        obs_mirror, act_mirror = self.mirror
        for _ in range(self.n_epochs):
            approx_kl_divs = []
            for rollout_data in self.rollout_buffer.get(self.batch_size):
                values, log_prob, entropy = self.policy.evaluate_actions(rollout_data.observations,
                                                                         rollout_data.actions)
                values = values.flatten()
                advantages = rollout_data.advantages
                if self.normalize_advantage and len(advantages) > 1:
                    advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
                ratio = torch.exp(log_prob - rollout_data.old_log_prob)
                policy_loss_1 = advantages * ratio
                policy_loss_2 = advantages * torch.clamp(ratio, 1 - clip_range, 1 + clip_range)
                policy_loss = -torch.min(policy_loss_1, policy_loss_2).mean()
                pg_losses.append(policy_loss.item())
                clip_fractions.append(torch.mean((torch.abs(ratio - 1) > clip_range).float()).item())
                value_loss = F.mse_loss(rollout_data.returns, values)
                value_losses.append(value_loss.item())
                entropy_loss = -torch.mean(-log_prob) if entropy is None else -torch.mean(entropy)
                entropy_losses.append(entropy_loss.item())
                # the one change from SB3: the mirror term
                sym = mirror_loss(self.policy, rollout_data.observations, obs_mirror, act_mirror)
                mirror_losses.append(sym.item())
                loss = (policy_loss + self.ent_coef * entropy_loss + self.vf_coef * value_loss
                        + self.mirror_coef * sym)
                with torch.no_grad():
                    log_ratio = log_prob - rollout_data.old_log_prob
                    approx_kl_divs.append(torch.mean((torch.exp(log_ratio) - 1) - log_ratio).cpu().numpy())
                self.policy.optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
                self.policy.optimizer.step()
            self._n_updates += 1
        explained_var = explained_variance(self.rollout_buffer.values.flatten(), self.rollout_buffer.returns.flatten())
        self.logger.record("train/entropy_loss", np.mean(entropy_losses))
        self.logger.record("train/policy_gradient_loss", np.mean(pg_losses))
        self.logger.record("train/value_loss", np.mean(value_losses))
        self.logger.record("train/mirror_loss", np.mean(mirror_losses))
        self.logger.record("train/approx_kl", np.mean(approx_kl_divs))
        self.logger.record("train/clip_fraction", np.mean(clip_fractions))
        self.logger.record("train/loss", loss.item())
        self.logger.record("train/explained_variance", explained_var)
        self.logger.record("train/std", torch.exp(self.policy.log_std).mean().item())
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/clip_range", clip_range)
