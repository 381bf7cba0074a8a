"""``amphibious``: ``water``'s pool, ``width`` m across, with land again on the far side, where the goal is."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import need_range
from .water import RAMP, Water, WaterParams, _smooth


@dataclass(frozen=True)
class AmphibiousParams(WaterParams):
    width: float = 6.0  #: m from the near water's edge to the far one (a 15 m lesson's goal lies beyond)

    def validate(self, key: str) -> None:
        super().validate(key)
        need_range(self, key, "width", 2 * RAMP, 30.0)


class Amphibious(Water):
    kind = "amphibious"
    about = "the pool, with land again on the far side where the goal is"
    Params = AmphibiousParams

    def pool(self, s: np.ndarray) -> np.ndarray:
        p = self.params
        return _smooth((s - p.shore) / RAMP) * _smooth((p.shore + p.width - s) / RAMP)


WORLD = Amphibious
