"""Genome scales -> capsule dimensions and rest placement (pure numpy, no MuJoCo).

Shared by the constraints (which reason in metres) and the model builder, so the
two can never disagree about where a part sits.

Placement at rest (world frame, x forward, z up, torso axis at height H):
- hips at (+-h_torso, +-r_torso, H - drop): the upper leg's top sphere just touches
  the torso from below, ``drop = sqrt(r_leg^2 + 2 r_torso r_leg)``;
- legs hang straight down; the lower leg's bottom sphere rests on the floor;
- neck leaves the torso's front cap at NECK_ANGLE_DEG, its rear sphere tangent to it;
- head continues along the neck direction, tangent to the neck, and lies horizontal;
- tail leaves the rear cap at TAIL_ANGLE_DEG, tangent to it, pointing back and up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import parts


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


def capsules(scales: np.ndarray) -> dict[str, Capsule]:
    """Capsule dimensions per section from an (8, 3) scale array (x, y, z per row)."""
    out = {}
    for i, sec in enumerate(parts.SECTIONS):
        sx, sy, sz = (float(v) for v in scales[i])
        out[sec] = Capsule(parts.DEFAULT_RADIUS[sec] * math.sqrt(sx * sz), parts.DEFAULT_HALF_LENGTH[sec] * sy)
    return out


def hip_drop(r_torso: float, r_leg: float) -> float:
    """Depth (m) of the hip (top sphere centre of an upper leg) below the torso axis."""
    return math.sqrt(r_leg**2 + 2.0 * r_torso * r_leg)


def leg_height(caps: dict[str, Capsule], pair: str) -> float:
    """Height (m) of the torso axis that a leg pair ('front' or 'back') holds standing straight."""
    up, lo, torso = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"], caps["torso"]
    return lo.r + 2.0 * lo.h + 2.0 * up.h + hip_drop(torso.r, up.r)


@dataclass(frozen=True)
class Placement:
    """Rest pose of every part: joint (body origin) position and capsule end points, world frame."""

    torso_height: float
    origin: dict[str, np.ndarray]  # joint position per part (torso: its centre)
    fromto: dict[str, tuple[np.ndarray, np.ndarray]]  # capsule axis end points per part
    radius: dict[str, float]


def _unit(deg: float, backward: bool = False) -> np.ndarray:
    a = math.radians(deg)
    return np.array([-math.cos(a) if backward else math.cos(a), 0.0, math.sin(a)])


def placement(scales: np.ndarray) -> Placement:
    """Where every part sits at rest for a (valid) genome; see the module docstring."""
    caps = capsules(scales)
    t = caps["torso"]
    height = max(leg_height(caps, "front"), leg_height(caps, "back"))
    origin: dict[str, np.ndarray] = {}
    fromto: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    radius: dict[str, float] = {}

    c = np.array([0.0, 0.0, height])
    origin["torso"] = c
    fromto["torso"] = (c + [-t.h, 0, 0], c + [t.h, 0, 0])
    radius["torso"] = t.r

    for leg, pair, sx, sy in parts.LEGS:
        up, lo = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"]
        hip = np.array([sx * t.h, sy * t.r, height - hip_drop(t.r, up.r)])
        knee = hip - [0, 0, 2.0 * up.h]
        foot = knee - [0, 0, 2.0 * lo.h]
        origin[f"{leg}_upper_leg"], fromto[f"{leg}_upper_leg"] = hip, (hip, knee)
        origin[f"{leg}_lower_leg"], fromto[f"{leg}_lower_leg"] = knee, (knee, foot)
        radius[f"{leg}_upper_leg"], radius[f"{leg}_lower_leg"] = up.r, lo.r

    n, hd, tl = caps["neck"], caps["head"], caps["tail"]
    u = _unit(parts.NECK_ANGLE_DEG)
    neck0 = c + [t.h, 0, 0] + (t.r + n.r) * u
    neck1 = neck0 + 2.0 * n.h * u
    head0 = neck1 + (n.r + hd.r) * u
    head1 = head0 + [2.0 * hd.h, 0, 0]
    v = _unit(parts.TAIL_ANGLE_DEG, backward=True)
    tail0 = c + [-t.h, 0, 0] + (t.r + tl.r) * v
    tail1 = tail0 + 2.0 * tl.h * v
    for name, a, b, r in (("neck", neck0, neck1, n.r), ("head", head0, head1, hd.r), ("tail", tail0, tail1, tl.r)):
        origin[name], fromto[name], radius[name] = a, (a, b), r
    return Placement(height, origin, fromto, radius)
