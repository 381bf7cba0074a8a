"""A body-conditioned policy: the genome modulates every hidden layer (FiLM, Perez et al. 2018), ``ppo.genome_film``.

The plain MLP sees the genome only as a few input columns beside the proprioception, and the generalist learned
to ignore them (docs/GENERALISATION.md, the genome-blind ablation).  Here each net (policy and value, apart) also
encodes the observation's genome columns, and each hidden layer's pre-activation is scaled and shifted per unit
by that code, as in ModuMorph's contextual modulation (Xiong et al. 2023)::

    e   = tanh(W_e g + b_e)                         g: the normalised observation's genome columns
    h_l = tanh((W_l h_{l-1} + b_l) * (1 + gamma_l(e)) + beta_l(e))     gamma_l, beta_l: one linear map of e

The maps gamma_l, beta_l start at zero, so a new policy is the plain MLP of the same weights, and the genome's
influence is learned.  ``numpy_forward`` is the same maths in float32 numpy for the rollout (``policy.NumpyPolicy``).
"""

from __future__ import annotations

from typing import Callable

import numpy as np
import torch
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn

#: Width of the genome's code e.
CODE_WIDTH = 64


class FiLMNet(nn.Module):
    """``x (..., d) -> the last hidden layer (..., widths[-1])``, its layers modulated by ``x[..., genome]``."""

    def __init__(self, in_dim: int, widths: list[int], genome: tuple[int, int], code_width: int = CODE_WIDTH):
        super().__init__()
        self.genome = (int(genome[0]), int(genome[1]))
        self.encoder = nn.Linear(self.genome[1] - self.genome[0], code_width)
        self.layers = nn.ModuleList(nn.Linear(a, b) for a, b in zip([in_dim, *widths[:-1]], widths))
        self.films = nn.ModuleList(nn.Linear(code_width, 2 * b) for b in widths)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        e = torch.tanh(self.encoder(x[..., self.genome[0]:self.genome[1]]))
        for lin, film in zip(self.layers, self.films):
            gamma, beta = film(e).chunk(2, dim=-1)
            x = torch.tanh(lin(x) * (1.0 + gamma) + beta)
        return x

    def zero_films(self) -> None:
        """gamma = beta = 0 for every genome: the plain MLP of the same layers."""
        with torch.no_grad():
            for film in self.films:
                film.weight.zero_()
                film.bias.zero_()


class FiLMExtractor(nn.Module):
    """SB3's ``mlp_extractor`` slot: a FiLMNet for the policy and one for the value, each with its own code."""

    def __init__(self, feature_dim: int, widths: list[int], genome: tuple[int, int]):
        super().__init__()
        self.latent_dim_pi = self.latent_dim_vf = widths[-1]
        self.policy_net = FiLMNet(feature_dim, widths, genome)
        self.value_net = FiLMNet(feature_dim, widths, genome)

    def forward(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.policy_net(features), self.value_net(features)

    def forward_actor(self, features: torch.Tensor) -> torch.Tensor:
        return self.policy_net(features)

    def forward_critic(self, features: torch.Tensor) -> torch.Tensor:
        return self.value_net(features)


class FiLMPolicy(ActorCriticPolicy):
    """SB3's ActorCriticPolicy with a FiLMExtractor; ``genome``: the observation's genome columns (start, stop).
    Saved and loaded by SB3 as any policy (the columns are a constructor argument)."""

    def __init__(self, *args, genome: tuple[int, int], **kwargs):
        self.genome = (int(genome[0]), int(genome[1]))
        super().__init__(*args, **kwargs)

    def _build_mlp_extractor(self) -> None:
        if not isinstance(self.net_arch, list):
            raise ValueError("FiLMPolicy takes one list of hidden widths for both nets")
        self.mlp_extractor = FiLMExtractor(self.features_dim, list(self.net_arch), self.genome)

    def _build(self, lr_schedule) -> None:
        super()._build(lr_schedule)  # SB3's orthogonal init of every layer, then the optimiser
        self.mlp_extractor.policy_net.zero_films()
        self.mlp_extractor.value_net.zero_films()

    def _get_constructor_parameters(self) -> dict:
        return {**super()._get_constructor_parameters(), "genome": self.genome}


def _np(lin: nn.Linear) -> tuple[np.ndarray, np.ndarray]:
    return lin.weight.detach().numpy().T.copy(), lin.bias.detach().numpy().copy()


def numpy_forward(net: FiLMNet, head: nn.Linear) -> Callable[[np.ndarray], np.ndarray]:
    """``f(x (N, d) float32) -> head(net(x)) (N, out) float32``, a frozen numpy copy of the torch net."""
    g0, g1 = net.genome
    we, be = _np(net.encoder)
    layers = [(*_np(lin), *_np(film)) for lin, film in zip(net.layers, net.films)]
    wo, bo = _np(head)

    def f(x: np.ndarray) -> np.ndarray:
        e = x[:, g0:g1] @ we
        e += be
        np.tanh(e, out=e)
        for w, b, fw, fb in layers:
            gb = e @ fw
            gb += fb
            n = b.shape[0]
            h = x @ w
            h += b
            h *= 1.0 + gb[:, :n]
            h += gb[:, n:]
            np.tanh(h, out=h)
            x = h
        out = x @ wo
        out += bo
        return out

    return f
