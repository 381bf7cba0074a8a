"""Capsules and rest poses in metres (pure numpy, no MuJoCo): what a plan's ``capsules`` and ``placement`` give.

Shared by a plan's constraints (which reason in metres) and the model builder, so the two can never
disagree about where a part sits.  World frame: x forward, y left, z up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Capsule:
    """One capsule: radius r and cylinder half-length h (m)."""

    r: float
    h: float

    @property
    def volume(self) -> float:
        """Volume (m^3): cylinder plus two hemispherical caps."""
        return math.pi * self.r**2 * 2.0 * self.h + 4.0 / 3.0 * math.pi * self.r**3

    @property
    def area(self) -> float:
        """Cross-sectional area (m^2) of the cylinder."""
        return math.pi * self.r**2


@dataclass(frozen=True)
class Placement:
    """Rest pose of every part: joint (body origin) position and capsule end points, world frame."""

    torso_height: float  # m, the root part's centre above the floor
    origin: dict[str, np.ndarray]  # joint position per part (the root: its centre)
    fromto: dict[str, tuple[np.ndarray, np.ndarray]]  # capsule axis end points per part
    radius: dict[str, float]


def unit_direction(deg: float, backward: bool = False) -> np.ndarray:
    """The unit vector in the x-z plane `deg` above horizontal, pointing forward (+x) or backward."""
    a = math.radians(deg)
    return np.array([-math.cos(a) if backward else math.cos(a), 0.0, math.sin(a)])
