"""``rough``: a heightfield of smooth random bumps, drawn afresh for every episode from its generator.

Heights are value noise: independent uniform values in [-1, 1] on a square lattice of ``scale`` m,
blended by smoothstep along x and y, times ``amplitude`` (m), so every height is within
+-amplitude.  The pad around the start is level (``base.PAD_RADIUS``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .base import TERRAIN_HALF, Params, TerrainWorld, need_range, pad_weight

MAX_AMPLITUDE = 0.3  #: m; about half the default leg's length: beyond it the task is climbing
SCALE_RANGE = (0.4, 20.0)  #: m; below 2 heightfield cells a bump is not resolved


@dataclass(frozen=True)
class RoughParams(Params):
    amplitude: float = 0.08  #: m, heights within +-amplitude of level
    scale: float = 1.0  #: m, lattice spacing of the independent bumps

    def validate(self, key: str) -> None:
        need_range(self, key, "amplitude", 0.0, MAX_AMPLITUDE)
        need_range(self, key, "scale", *SCALE_RANGE)


def _blend(x: np.ndarray, scale: float, k: int) -> np.ndarray:
    """(len(x), k) weights that smoothstep-interpolate lattice values (spacing scale, from -TERRAIN_HALF) at x."""
    u = (x + TERRAIN_HALF) / scale
    i = np.minimum(np.floor(u).astype(np.int64), k - 2)
    t = u - i
    w = t * t * (3.0 - 2.0 * t)
    out = np.zeros((x.size, k))
    rows = np.arange(x.size)
    out[rows, i] = 1.0 - w
    out[rows, i + 1] = w
    return out


class Rough(TerrainWorld):
    kind = "rough"
    about = "a heightfield of smooth random bumps, new every episode (seeded)"
    Params = RoughParams
    cell = 0.2

    def z_range(self) -> tuple[float, float]:
        return -self.params.amplitude, self.params.amplitude

    def heights(self, x, y, rng, start_xy, goal_xy) -> np.ndarray:
        p = self.params
        k = int(math.ceil(2 * TERRAIN_HALF / p.scale)) + 2
        lattice = rng.uniform(-1.0, 1.0, (k, k))
        h = _blend(y, p.scale, k) @ lattice @ _blend(x, p.scale, k).T
        return p.amplitude * h * pad_weight(x, y, start_xy)


WORLD = Rough
