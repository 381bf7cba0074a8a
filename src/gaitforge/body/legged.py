"""Legged body plans from one recipe: a horizontal torso with a neck, head and tail, and N pairs of two-part legs.

``legged_plan("quadruped", ("front", "back"))`` is the seed's body; ``("front", "middle", "back")`` the
hexapod.  Frames: MuJoCo world, x forward, y left, z up, metres.  Every part is a capsule, sized from its
genome section's (sx, sy, sz) scales, Unity-style (y: the capsule's long axis):

    radius      r = r0 * sqrt(sx * sz)   (cross-section area pi r0^2 sx sz, exactly
                                          the area of the scaled ellipse)
    half-length h = h0 * sy              (of the cylindrical part)

so every scale changes the collision shape and the mass (density * volume).  Left and right legs of a
pair share their sections, so they stay mirrored.

Placement at rest (torso axis at height H): leg pair i of n hangs from x = h_torso (1 - 2 i / (n - 1)) (the
first pair at the front end, the last at the rear end, the others evenly between), y = +-r_torso, at
depth ``hip_drop`` below the axis (the upper leg's top sphere just touches the torso from below); legs
hang straight down, the lower leg's bottom sphere on the floor.  The neck leaves the torso's front cap at
``neck_angle_deg``, tangent to it; the head continues along it and lies horizontal; the tail leaves the
rear cap at ``tail_angle_deg``, pointing back and up.

Tapered (``body.tapered``, ``BodyPlan.variant``): every callable takes ``tapered=True``; a capsule's near end
(the torso's rear, a leg's top, the neck's and tail's torso end, the head's neck end) has radius r0 sx and its
far end r0 sz.  The placement and the constraints then use the radius each one touches: the lower leg's far
(bottom) radius stands on the floor, the upper leg's near (top) one hangs from the torso, the neck from the
torso's front (far) sphere, the tail from its rear (near) one, the head from the neck's far one; the hips and
every clearance and width use the torso's and the legs' larger radius (``Capsule.r_max``).  Untapered, each
of these is the one radius: the same numbers as before tapering existed.

Constraints, by name (a genome that breaks one is repaired or rejected, never simulated):
- ``equal_leg_length``: every leg pair holds the torso at the same height (within 1e-6 m);
- ``matching_leg_cross_section``: an upper leg has the same x and z scales as the lower leg below it;
- ``head_neck_tail_within_torso_width``: head, neck and tail are no wider than the torso;
- ``torso_holds_legs``: the torso is wide enough that left and right legs keep ``CLEARANCE`` between them,
  long enough that neighbouring pairs do too, and the legs hold it ``CLEARANCE`` off the floor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from .geometry import Capsule, Placement, unit_direction
from .plan import BodyPlan, capsules_from

#: Clearance (m) kept between non-jointed parts at rest, used by the constraints.
CLEARANCE = 0.02
CONSTRAINTS = (
    "equal_leg_length",
    "matching_leg_cross_section",
    "head_neck_tail_within_torso_width",
    "torso_holds_legs",
)
#: Per-axis joint limits (deg) as (roll about x, pitch about y, yaw about z), per part kind.
JOINT_RANGE_DEG = {
    "neck": ((-20, 20), (-45, 45), (-45, 45)),
    "head": ((-20, 20), (-30, 30), (-30, 30)),
    "tail": ((-30, 30), (-45, 45), (-45, 45)),
    "upper_leg": ((-30, 30), (-60, 60), (-30, 30)),
    "lower_leg": ((-15, 15), (-75, 75), (-15, 15)),
}
PART_COLOR = {
    "torso": [0.85, 0.45, 0.25, 1], "neck": [0.9, 0.6, 0.3, 1], "head": [0.95, 0.7, 0.35, 1],
    "tail": [0.7, 0.4, 0.3, 1], "upper_leg": [0.35, 0.55, 0.8, 1], "lower_leg": [0.25, 0.4, 0.65, 1],
}
SIDES = (("left", +1), ("right", -1))
_TOL = 1e-6


def joint_kind(part: str) -> str:
    """The joint-limit family of a part ('neck', 'head', 'tail', 'upper_leg', 'lower_leg')."""
    for kind in ("upper_leg", "lower_leg"):
        if part.endswith(kind):
            return kind
    return part


def hip_drop(r_torso: float, r_leg: float) -> float:
    """Depth (m) of the hip (top sphere centre of an upper leg) below the torso axis."""
    return math.sqrt(r_leg**2 + 2.0 * r_torso * r_leg)


@dataclass(frozen=True)
class Legged:
    """The recipe's numbers for one plan; its methods are the plan's capsules, placement, violations, repair."""

    pairs: tuple[str, ...]  #: leg pair names, front to back ('front', 'back')
    radius: Mapping[str, float]  #: default capsule radius r0 per section (m)
    half_length: Mapping[str, float]  #: default cylinder half-length h0 per section (m)
    scale_min: float = 1.0 / 9.0
    scale_max: float = 3.0
    neck_angle_deg: float = 45.0  #: neck rises from the torso's front at this angle above horizontal
    tail_angle_deg: float = 20.0  #: tail leaves the torso's rear at this angle above horizontal

    @property
    def sections(self) -> tuple[str, ...]:
        legs = tuple(f"{p}_{seg}" for p in self.pairs for seg in ("upper_leg", "lower_leg"))
        return ("head", "neck", "torso", "tail") + legs

    @property
    def legs(self) -> tuple[tuple[str, str, float, int], ...]:
        """(leg name, pair, hip x as a fraction of the torso's half-length, y sign) per leg, front to back."""
        n = len(self.pairs)
        return tuple((f"{p}_{side}", p, 1.0 - 2.0 * i / (n - 1), sy)
                     for i, p in enumerate(self.pairs) for side, sy in SIDES)

    @property
    def part_section(self) -> dict[str, str]:
        out = {"torso": "torso", "neck": "neck", "head": "head", "tail": "tail"}
        for leg, pair, _, _ in self.legs:
            out[f"{leg}_upper_leg"] = f"{pair}_upper_leg"
            out[f"{leg}_lower_leg"] = f"{pair}_lower_leg"
        return out

    @property
    def parent(self) -> dict[str, str]:
        out = {"neck": "torso", "head": "neck", "tail": "torso"}
        for leg, _, _, _ in self.legs:
            out[f"{leg}_upper_leg"] = "torso"
            out[f"{leg}_lower_leg"] = f"{leg}_upper_leg"
        return out

    @property
    def feet(self) -> tuple[str, ...]:
        return tuple(f"{leg}_lower_leg" for leg, _, _, _ in self.legs)

    def index(self, section: str) -> int:
        return self.sections.index(section)

    # ----------------------------------------------------------------------- geometry
    def capsules(self, scales: np.ndarray, tapered: bool = False) -> dict[str, Capsule]:
        """Capsule dimensions per section from a (sections, 3) scale array (x, y, z per row)."""
        return capsules_from(scales, self.sections, self.radius, self.half_length, tapered)

    def leg_height(self, caps: dict[str, Capsule], pair: str) -> float:
        """Height (m) of the torso axis that a leg pair holds standing straight."""
        up, lo, torso = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"], caps["torso"]
        return lo.r_far + 2.0 * lo.h + 2.0 * up.h + hip_drop(torso.r_max, up.r)

    def placement(self, scales: np.ndarray, tapered: bool = False) -> Placement:
        """Where every part sits at rest for a (valid) genome; see the module docstring."""
        caps = self.capsules(scales, tapered)
        t = caps["torso"]
        height = max(self.leg_height(caps, p) for p in self.pairs)
        origin: dict[str, np.ndarray] = {}
        fromto: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        radius: dict[str, float] = {}
        far: dict[str, float] = {}

        c = np.array([0.0, 0.0, height])
        origin["torso"] = c
        fromto["torso"] = (c + [-t.h, 0, 0], c + [t.h, 0, 0])
        radius["torso"], far["torso"] = t.r, t.r_far

        for leg, pair, fx, sy in self.legs:
            up, lo = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"]
            hip = np.array([fx * t.h, sy * t.r_max, height - hip_drop(t.r_max, up.r)])
            knee = hip - [0, 0, 2.0 * up.h]
            foot = knee - [0, 0, 2.0 * lo.h]
            origin[f"{leg}_upper_leg"], fromto[f"{leg}_upper_leg"] = hip, (hip, knee)
            origin[f"{leg}_lower_leg"], fromto[f"{leg}_lower_leg"] = knee, (knee, foot)
            radius[f"{leg}_upper_leg"], radius[f"{leg}_lower_leg"] = up.r, lo.r
            far[f"{leg}_upper_leg"], far[f"{leg}_lower_leg"] = up.r_far, lo.r_far

        n, hd, tl = caps["neck"], caps["head"], caps["tail"]
        u = unit_direction(self.neck_angle_deg)
        neck0 = c + [t.h, 0, 0] + (t.r_far + n.r) * u
        neck1 = neck0 + 2.0 * n.h * u
        head0 = neck1 + (n.r_far + hd.r) * u
        head1 = head0 + [2.0 * hd.h, 0, 0]
        v = unit_direction(self.tail_angle_deg, backward=True)
        tail0 = c + [-t.h, 0, 0] + (t.r + tl.r) * v
        tail1 = tail0 + 2.0 * tl.h * v
        for name, a, b, cap in (("neck", neck0, neck1, n), ("head", head0, head1, hd), ("tail", tail0, tail1, tl)):
            origin[name], fromto[name], radius[name], far[name] = a, (a, b), cap.r, cap.r_far
        return Placement(height, origin, fromto, radius, far)

    # ----------------------------------------------------------------------- constraints
    def violations(self, s: np.ndarray, tapered: bool = False) -> list[str]:
        """Names of the constraints that scales s (all > 0) break, in CONSTRAINTS order."""
        out = []
        caps = self.capsules(s, tapered)
        heights = [self.leg_height(caps, p) for p in self.pairs]
        if max(heights) - min(heights) > _TOL:
            out.append("equal_leg_length")
        for pair in self.pairs:
            up, lo = s[self.index(f"{pair}_upper_leg")], s[self.index(f"{pair}_lower_leg")]
            if abs(up[0] - lo[0]) > 1e-9 or abs(up[2] - lo[2]) > 1e-9:
                out.append("matching_leg_cross_section")
                break
        rt = caps["torso"].r_max
        if any(caps[p].r_max > rt + 1e-9 for p in ("head", "neck", "tail")):
            out.append("head_neck_tail_within_torso_width")
        if not self._torso_holds_legs(caps):
            out.append("torso_holds_legs")
        return out

    def _hip_spacing_need(self, caps: dict[str, Capsule]) -> float:
        """The widest neighbouring pair of upper legs: r_i + r_(i+1) (m)."""
        r = [caps[f"{p}_upper_leg"].r_max for p in self.pairs]
        return max(a + b for a, b in zip(r, r[1:]))

    def _torso_holds_legs(self, caps: dict[str, Capsule]) -> bool:
        t = caps["torso"]
        legs = [caps[f"{p}_{seg}"].r_max for seg in ("upper_leg", "lower_leg") for p in self.pairs]
        wide = t.r_max + 1e-9 >= max(legs) + CLEARANCE / 2
        long = 2 * t.h / (len(self.pairs) - 1) + 1e-9 >= self._hip_spacing_need(caps) + CLEARANCE
        lowest = min(self.leg_height(caps, p) for p in self.pairs)
        off_floor = lowest - t.r_max + 1e-9 >= CLEARANCE
        return wide and long and off_floor

    # ----------------------------------------------------------------------- repair
    def _scale_radius(self, row: np.ndarray, factor: float, tapered: bool = False) -> None:
        """Scale a capsule's radius by `factor` through its x and z scales, in place, within bounds
        (tapered: each end's radius, x and z each times `factor`)."""
        lo, hi = self.scale_min, self.scale_max
        if tapered:
            row[0], row[2] = np.clip(row[0] * factor, lo, hi), np.clip(row[2] * factor, lo, hi)
            return
        target = row[0] * row[2] * factor**2  # r ~ sqrt(sx * sz)
        row[0] = np.clip(row[0] * factor, lo, hi)
        row[2] = np.clip(target / row[0], lo, hi)
        row[0] = np.clip(target / row[2], lo, hi)

    def _set_leg_length(self, s: np.ndarray, pair: str, length: float) -> None:
        """Give a leg pair the total cylinder length `length` (m), keeping the upper:lower ratio."""
        lo, hi = self.scale_min, self.scale_max
        iu, il = self.index(f"{pair}_upper_leg"), self.index(f"{pair}_lower_leg")
        hu, hl = self.half_length[f"{pair}_upper_leg"], self.half_length[f"{pair}_lower_leg"]
        cur = 2 * (hu * s[iu, 1] + hl * s[il, 1])
        f = length / cur
        s[iu, 1] = np.clip(s[iu, 1] * f, lo, hi)
        s[il, 1] = np.clip((length / 2 - hu * s[iu, 1]) / hl, lo, hi)
        s[iu, 1] = np.clip((length / 2 - hl * s[il, 1]) / hu, lo, hi)

    def repair(self, scales: np.ndarray, tapered: bool = False) -> np.ndarray:
        """Map any scales to valid ones, deterministically, changing as little as it can.

        Steps, in order (each keeps what the earlier ones fixed):
        1. clip every scale into the bounds;
        2. upper and lower leg of a pair take the geometric mean of their x and of their z scales;
        3. grow the torso's radius (x, z) and length (y) until it holds the legs;
        4. shrink head, neck and tail radii (x, z) to at most the torso's;
        5. set every leg pair's length (y) so they hold the torso at the same height, the mean of their
           heights, raised if needed to keep the torso off the floor.
        Tapered, the radii in these steps are the larger end's (the lower leg's height its far end's).
        """
        s = np.clip(np.array(scales, dtype=np.float64), self.scale_min, self.scale_max)
        for pair in self.pairs:
            iu, il = self.index(f"{pair}_upper_leg"), self.index(f"{pair}_lower_leg")
            for ax in (0, 2):
                g = math.sqrt(s[iu, ax] * s[il, ax])
                s[iu, ax] = s[il, ax] = g

        caps = self.capsules(s, tapered)
        it = self.index("torso")
        r_need = max(caps[f"{p}_upper_leg"].r_max for p in self.pairs) + CLEARANCE / 2 + 1e-9
        if caps["torso"].r_max < r_need:
            self._scale_radius(s[it], r_need / caps["torso"].r_max, tapered)
        h_need = (self._hip_spacing_need(caps) + CLEARANCE) * (len(self.pairs) - 1) / 2 + 1e-9
        if caps["torso"].h < h_need:
            s[it, 1] = min(self.scale_max, h_need / self.half_length["torso"])

        caps = self.capsules(s, tapered)
        for part in ("head", "neck", "tail"):
            if caps[part].r_max > caps["torso"].r_max:
                self._scale_radius(s[self.index(part)], caps["torso"].r_max / caps[part].r_max * (1 - 1e-12), tapered)

        caps = self.capsules(s, tapered)
        rt = caps["torso"].r_max

        def offset(pair: str) -> float:  # height that is not cylinder length
            return caps[f"{pair}_lower_leg"].r_far + hip_drop(rt, caps[f"{pair}_upper_leg"].r)

        def length_range(pair: str) -> tuple[float, float]:
            h = self.half_length[f"{pair}_upper_leg"] + self.half_length[f"{pair}_lower_leg"]
            return 2 * h * self.scale_min, 2 * h * self.scale_max

        heights = [self.leg_height(caps, p) for p in self.pairs]
        target = max(sum(heights) / len(heights), rt + CLEARANCE + 1e-6)
        lo = max(offset(p) + length_range(p)[0] for p in self.pairs)
        hi = min(offset(p) + length_range(p)[1] for p in self.pairs)
        target = float(np.clip(target, lo, hi))
        for pair in self.pairs:
            self._set_leg_length(s, pair, target - offset(pair))
        return s

    # ----------------------------------------------------------------------- the plan
    def plan(self, name: str, density: float = 1000.0) -> BodyPlan:
        """The BodyPlan of this recipe, called ``name`` (head or torso on the floor is a fall)."""
        parts = tuple(self.part_section)
        actuated = parts[1:]
        return BodyPlan(
            name=name, parts=parts, parent=self.parent, part_section=self.part_section, sections=self.sections,
            scale_bounds=(self.scale_min, self.scale_max), feet=self.feet, fall_parts=("torso", "head"),
            joint_range_deg={p: JOINT_RANGE_DEG[joint_kind(p)] for p in actuated},
            capsules=self.capsules, placement=self.placement, constraints=CONSTRAINTS,
            violations=self.violations, repair=self.repair,
            colors={p: PART_COLOR.get(joint_kind(p), PART_COLOR["torso"]) for p in parts}, density=density)
