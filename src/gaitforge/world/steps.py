"""``steps``: a flight of ledges toward the episode's goal: each ``tread`` m it rises ``height`` m, from the
level pad around the start; beside and behind the start it stays level.  The goal stands on a step."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .base import PAD_RADIUS, TERRAIN_HALF, Params, TerrainWorld, along, need_range

MAX_HEIGHT = 0.3  #: m per step; about half the default leg's length
TREAD_RANGE = (0.4, 20.0)  #: m; below 2 heightfield cells a step is not resolved
_FAR = 2 * math.sqrt(2) * TERRAIN_HALF


@dataclass(frozen=True)
class StepsParams(Params):
    height: float = 0.05  #: m, rise of each step
    tread: float = 1.5  #: m, run of each step toward the goal

    def validate(self, key: str) -> None:
        need_range(self, key, "height", 0.0, MAX_HEIGHT)
        need_range(self, key, "tread", *TREAD_RANGE)


class Steps(TerrainWorld):
    kind = "steps"
    about = "ledges of a set height toward the goal"
    Params = StepsParams
    cell = 0.1  #: sharp risers: each spans one 10 cm cell

    def z_range(self) -> tuple[float, float]:
        return 0.0, self.params.height * math.ceil(_FAR / self.params.tread)

    def heights(self, x, y, rng, start_xy, goal_xy) -> np.ndarray:
        p = self.params
        return p.height * np.floor(np.maximum(along(x, y, start_xy, goal_xy) - PAD_RADIUS, 0.0) / p.tread)


WORLD = Steps
