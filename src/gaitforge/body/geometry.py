"""Capsules and rest poses in metres (pure numpy, no MuJoCo): what a plan's ``capsules`` and ``placement`` give.

Shared by a plan's constraints (which reason in metres) and the model builder, so the two can never
disagree about where a part sits.  World frame: x forward, y left, z up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: m, the radius (and half the length) of a folded part's capsule (``Placement.folded``)
FOLDED_RADIUS = 1e-3


@dataclass(frozen=True)
class Capsule:
    """One capsule: radius r and cylinder half-length h (m); a tapered one (``body.tapered``) also has a far-end radius.

    ``r`` is the radius at the near end (the part's joint, the first point of its ``fromto``), ``r_far`` at
    the other end (default: r, a plain capsule).  A tapered capsule is the convex hull of the two end
    spheres, 2 h apart.
    """

    r: float
    h: float
    r_far: float = None  # type: ignore[assignment]  # None: r

    def __post_init__(self) -> None:
        if self.r_far is None:
            object.__setattr__(self, "r_far", self.r)

    @property
    def tapered(self) -> bool:
        return self.r_far != self.r

    @property
    def r_max(self) -> float:
        """The larger end radius (m): what clearances reason with."""
        return max(self.r, self.r_far)

    @property
    def volume(self) -> float:
        """Volume (m^3): cylinder plus two hemispherical caps; tapered, the convex hull of the two end spheres."""
        if not self.tapered:
            return math.pi * self.r**2 * 2.0 * self.h + 4.0 / 3.0 * math.pi * self.r**3
        return round_cone_volume(self.r, self.r_far, 2.0 * self.h)

    @property
    def area(self) -> float:
        """Cross-sectional area (m^2) of the cylinder; tapered, pi r r_far (the same genes, the same area)."""
        if not self.tapered:
            return math.pi * self.r**2
        return math.pi * self.r * self.r_far


def round_cone_volume(r1: float, r2: float, length: float) -> float:
    """Volume (m^3) of the convex hull of two spheres of radii r1, r2 whose centres are ``length`` apart."""
    big, small = max(r1, r2), min(r1, r2)
    if length <= big - small:  # one sphere holds the other
        return 4.0 / 3.0 * math.pi * big**3
    s = (big - small) / length  # sine of the cone's half-angle
    c2 = 1.0 - s * s
    h1, h2 = big * (1.0 + s), small * (1.0 - s)  # heights of the two exposed spherical caps
    caps = math.pi * h1**2 * (3.0 * big - h1) / 3.0 + math.pi * h2**2 * (3.0 * small - h2) / 3.0
    frustum = math.pi * length * c2 * c2 * (big**2 + big * small + small**2) / 3.0
    return caps + frustum


def round_cone_vertices(a: np.ndarray, b: np.ndarray, ra: float, rb: float, rings: int = 12,
                        segments: int = 32) -> np.ndarray:
    """Points whose convex hull is (nearly) the convex hull of the spheres (a, ra) and (b, rb): (n, 3).

    Each sphere contributes its exposed cap, the part of it outside the tangent cone: ``rings`` circles of
    ``segments`` points from the cap's rim (the tangent circle, where the cone meets it) towards its pole, plus
    the pole: 2 (rings segments + 1) = 770 points by default, whatever the taper.  The count is fixed so that
    every genome's mesh, hull and collision tree have one size: a batch steps only models of one mjData layout.
    The hull is inscribed in the exact shape (every point lies on a sphere): its volume is ~1-2 % less.
    """
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    axis = b - a
    length = float(np.linalg.norm(axis))
    w = axis / length if length > 0 else np.array([0.0, 0.0, 1.0])
    u = np.cross(w, [1.0, 0.0, 0.0] if abs(w[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(w, u)
    s = float(np.clip((ra - rb) / length, -1.0, 1.0)) if length > 0 else 0.0
    theta = math.asin(s)  # the cone's half-angle, > 0 when it narrows from a to b
    phi = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
    ring = np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v  # (segments, 3) unit radial directions
    out = []
    for centre, r, pole, rim in ((a, ra, -w, math.pi / 2 + theta), (b, rb, w, math.pi / 2 - theta)):
        # polar angle from the cap's pole: 0 at the pole, `rim` at the tangent circle
        for k in range(rings, 0, -1):
            t = rim * k / rings
            out.append(centre + r * (math.cos(t) * pole + math.sin(t) * ring))
        out.append((centre + r * pole)[None, :])
    return np.concatenate(out)


def round_cone_faces(rings: int = 12, segments: int = 32) -> np.ndarray:
    """The triangles (F, 3) over ``round_cone_vertices``' points, outward, F = 4 rings segments whatever the shape.

    Cap a's rings (rim first) and pole, then cap b's; strips between rings, fans at the poles, a band between
    the two rims.  Given explicitly so that every genome's mesh has one face count, hence one collision tree
    (MuJoCo sizes mjData's ``bvh_active`` by it); collisions and mass use the points' convex hull.
    """
    s, r = segments, rings
    i = np.arange(s)
    j = (i + 1) % s
    pole_a, off_b = r * s, r * s + 1
    pole_b = off_b + r * s
    tris = []
    for k in range(r - 1):  # cap a: ring k (nearer the rim, towards b) and k + 1 (towards a's pole)
        lo, hi = k * s, (k + 1) * s
        tris += [np.stack([lo + i, hi + i, lo + j], 1), np.stack([hi + i, hi + j, lo + j], 1)]
    tris.append(np.stack([np.full(s, pole_a), (r - 1) * s + j, (r - 1) * s + i], 1))
    a_rim, b_rim = i, off_b + i
    tris += [np.stack([a_rim, j, b_rim], 1), np.stack([j, off_b + j, b_rim], 1)]
    for k in range(r - 1):  # cap b: ring k and k + 1 (towards b's pole)
        lo, hi = off_b + k * s, off_b + (k + 1) * s
        tris += [np.stack([lo + i, lo + j, hi + i], 1), np.stack([lo + j, hi + j, hi + i], 1)]
    tris.append(np.stack([np.full(s, pole_b), off_b + (r - 1) * s + i, off_b + (r - 1) * s + j], 1))
    return np.concatenate(tris).astype(np.int32)


@dataclass(frozen=True)
class Placement:
    """Rest pose of every part: joint (body origin) position and capsule end points, world frame."""

    torso_height: float  # m, the root part's centre above the floor
    origin: dict[str, np.ndarray]  # joint position per part (the root: its centre)
    fromto: dict[str, tuple[np.ndarray, np.ndarray]]  # capsule axis end points per part
    radius: dict[str, float]  # capsule radius per part: at its near end (its joint, fromto's first point)
    #: tapered bodies: the radius at the far end (fromto's second point); None: ``radius`` (plain capsules)
    far_radius: dict[str, float] | None = None
    #: parts this genome folds away (a plan whose part count is a gene, ``BodyPlan.foldable``): each is given a
    #: ``FOLDED_RADIUS`` capsule inside an unfolded part, and the builder makes it contact-free, invisible, nearly
    #: massless, its hinges locked and its actuators without effect
    folded: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        if self.far_radius is None:
            object.__setattr__(self, "far_radius", self.radius)


def unit_direction(deg: float, backward: bool = False) -> np.ndarray:
    """The unit vector in the x-z plane `deg` above horizontal, pointing forward (+x) or backward."""
    a = math.radians(deg)
    return np.array([-math.cos(a) if backward else math.cos(a), 0.0, math.sin(a)])
