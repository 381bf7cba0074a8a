"""``amphibious``: ``water``'s pool, ``width`` m across, with land again on the far side, where the goal is.

The far bank rises out of the pool over ``bank`` m (the near one falls over ``water``'s 2 m), ending at the far
water's edge ``shore + width`` m from the start.  Unlike ``water``, the world is graded: a lesson's ``relief``
scales the pool's depth, and so the far bank's rise (the curriculum can start with a shallow crossing)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .base import need, need_range
from .water import RAMP, Water, WaterParams, _smooth


@dataclass(frozen=True)
class AmphibiousParams(WaterParams):
    width: float = 6.0  #: m from the near water's edge to the far one (a 15 m lesson's goal lies beyond)
    bank: float = RAMP  #: m of run of the far bank, up out of the pool (its grade: depth / bank on average)

    def validate(self, key: str) -> None:
        super().validate(key)
        need_range(self, key, "width", 2 * RAMP, 30.0)
        need_range(self, key, "bank", 0.5, 28.0)
        need(self.width >= RAMP + self.bank, f"{key}.width", self.width,
             f"must hold both banks: >= {RAMP} + bank ({self.bank})")


class Amphibious(Water):
    kind = "amphibious"
    about = "the pool, with land again on the far side where the goal is"
    Params = AmphibiousParams
    graded = True  # the far bank is the crossing's difficulty: a lesson's relief scales the pool, its bank with it

    def pool(self, s: np.ndarray) -> np.ndarray:
        p = self.params
        return _smooth((s - p.shore) / RAMP) * _smooth((p.shore + p.width - s) / p.bank)


WORLD = Amphibious
