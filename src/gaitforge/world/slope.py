"""``slope``: the ground rises at ``grade`` (rise over run) toward the episode's goal, from the level pad
around the start; beside and behind the start it stays level.  The goal stands on the slope."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .base import PAD_RADIUS, TERRAIN_HALF, Params, TerrainWorld, along, need_range

MAX_GRADE = 0.5  #: rise over run (27 deg): well inside the walking task's 50 deg tilt limit
_FAR = 2 * math.sqrt(2) * TERRAIN_HALF  #: m, farther than any grid point from any start on the grid


@dataclass(frozen=True)
class SlopeParams(Params):
    grade: float = 0.1  #: rise over run toward the goal (0.1: 5.7 deg; 1.5 m up over a 15 m lesson)

    def validate(self, key: str) -> None:
        need_range(self, key, "grade", 0.0, MAX_GRADE)


class Slope(TerrainWorld):
    kind = "slope"
    about = "the ground rises toward the goal at a set grade"
    Params = SlopeParams
    cell = 0.25

    def z_range(self) -> tuple[float, float]:
        return 0.0, self.params.grade * _FAR

    def heights(self, x, y, rng, start_xy, goal_xy) -> np.ndarray:
        return self.params.grade * np.maximum(along(x, y, start_xy, goal_xy) - PAD_RADIUS, 0.0)


WORLD = Slope
