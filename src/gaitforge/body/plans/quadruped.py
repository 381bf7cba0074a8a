"""The quadruped: its 12 parts, their default sizes and rest placement, its genome's constraints and repair.

Frames: MuJoCo world, x forward, y left, z up, metres.  Every part is a capsule.
A part's genome scales are (sx, sy, sz) in the part's own axes, Unity-style:
y is the capsule's long axis, x the lateral (left-right) axis, z the remaining
cross axis.  The capsule built from them has

    radius      r = r0 * sqrt(sx * sz)   (cross-section area pi r0^2 sx sz, exactly
                                          the area of the scaled ellipse)
    half-length h = h0 * sy              (of the cylindrical part)

so every scale changes the collision shape and the mass (density * volume).

Default body (all scales 1): a ~2.3 m nose-to-tail, ~1.0 m tall quadruped of
about 170 kg at the density of water.  At this size a good gait covers 1-2 m/s,
so the seed's curriculum (goals 15-55 m away, reached within 6 m) asks for
walks of 9-49 m: several to about twenty body lengths.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import Capsule, Placement, unit_direction
from ..plan import BodyPlan, capsules_from, register

#: The 8 genome sections, in genome row order.  Left/right legs share a section.
SECTIONS: tuple[str, ...] = (
    "head",
    "neck",
    "torso",
    "tail",
    "front_upper_leg",
    "front_lower_leg",
    "back_upper_leg",
    "back_lower_leg",
)
SECTION_INDEX = {name: i for i, name in enumerate(SECTIONS)}

#: The 4 legs: (name prefix, section prefix, x sign, y sign).
LEGS: tuple[tuple[str, str, int, int], ...] = (
    ("front_left", "front", +1, +1),
    ("front_right", "front", +1, -1),
    ("back_left", "back", -1, +1),
    ("back_right", "back", -1, -1),
)

#: The 12 parts, torso first, each mapped to its genome section.
PART_SECTION: dict[str, str] = {"torso": "torso", "neck": "neck", "head": "head", "tail": "tail"}
for _leg, _sec, _, _ in LEGS:
    PART_SECTION[f"{_leg}_upper_leg"] = f"{_sec}_upper_leg"
    PART_SECTION[f"{_leg}_lower_leg"] = f"{_sec}_lower_leg"
PARTS: tuple[str, ...] = tuple(PART_SECTION)
#: The 11 actuated parts (all but the torso), in action order.
ACTUATED_PARTS: tuple[str, ...] = tuple(p for p in PARTS if p != "torso")
FEET: tuple[str, ...] = tuple(f"{leg}_lower_leg" for leg, _, _, _ in LEGS)

#: Default capsule radius r0 and cylinder half-length h0 per section (m).
DEFAULT_RADIUS = {
    "head": 0.10, "neck": 0.07, "torso": 0.15, "tail": 0.05,
    "front_upper_leg": 0.08, "front_lower_leg": 0.08,
    "back_upper_leg": 0.08, "back_lower_leg": 0.08,
}
DEFAULT_HALF_LENGTH = {
    "head": 0.10, "neck": 0.15, "torso": 0.45, "tail": 0.25,
    "front_upper_leg": 0.175, "front_lower_leg": 0.175,
    "back_upper_leg": 0.175, "back_lower_leg": 0.175,
}

DENSITY = 1000.0  # kg/m^3, water: bodies are near neutrally buoyant, as animals are
SCALE_MIN = 1.0 / 9.0
SCALE_MAX = 3.0
#: Clearance (m) kept between non-jointed parts at rest, used by the constraints.
CLEARANCE = 0.02

#: Neck rises from the torso's front at this angle (deg above horizontal);
#: the tail leaves the torso's rear at this angle (deg above horizontal).
NECK_ANGLE_DEG = 45.0
TAIL_ANGLE_DEG = 20.0

#: Per-axis joint limits (deg) as (roll about x, pitch about y, yaw about z).
JOINT_RANGE_DEG = {
    "neck": ((-20, 20), (-45, 45), (-45, 45)),
    "head": ((-20, 20), (-30, 30), (-30, 30)),
    "tail": ((-30, 30), (-45, 45), (-45, 45)),
    "upper_leg": ((-30, 30), (-60, 60), (-30, 30)),
    "lower_leg": ((-15, 15), (-75, 75), (-15, 15)),
}
PARENT: dict[str, str] = {"neck": "torso", "head": "neck", "tail": "torso"}
for _leg, _, _, _ in LEGS:
    PARENT[f"{_leg}_upper_leg"] = "torso"
    PARENT[f"{_leg}_lower_leg"] = f"{_leg}_upper_leg"
#: Head or torso on the floor is a fall.
FALL_PARTS = ("torso", "head")
PART_COLOR = {
    "torso": [0.85, 0.45, 0.25, 1], "neck": [0.9, 0.6, 0.3, 1], "head": [0.95, 0.7, 0.35, 1],
    "tail": [0.7, 0.4, 0.3, 1], "upper_leg": [0.35, 0.55, 0.8, 1], "lower_leg": [0.25, 0.4, 0.65, 1],
}


def joint_kind(part: str) -> str:
    """The joint-limit family of a part ('neck', 'head', 'tail', 'upper_leg', 'lower_leg')."""
    for kind in ("upper_leg", "lower_leg"):
        if part.endswith(kind):
            return kind
    return part


# --------------------------------------------------------------------------- geometry
# Placement at rest (world frame, x forward, z up, torso axis at height H):
# - hips at (+-h_torso, +-r_torso, H - drop): the upper leg's top sphere just touches the torso from
#   below, ``drop = sqrt(r_leg^2 + 2 r_torso r_leg)``; legs hang straight down, the lower leg's
#   bottom sphere on the floor;
# - neck leaves the torso's front cap at NECK_ANGLE_DEG, its rear sphere tangent to it; the head
#   continues along the neck, tangent to it, and lies horizontal;
# - tail leaves the rear cap at TAIL_ANGLE_DEG, tangent to it, pointing back and up.

def capsules(scales: np.ndarray) -> dict[str, Capsule]:
    """Capsule dimensions per section from an (8, 3) scale array (x, y, z per row)."""
    return capsules_from(scales, SECTIONS, DEFAULT_RADIUS, DEFAULT_HALF_LENGTH)


def hip_drop(r_torso: float, r_leg: float) -> float:
    """Depth (m) of the hip (top sphere centre of an upper leg) below the torso axis."""
    return math.sqrt(r_leg**2 + 2.0 * r_torso * r_leg)


def leg_height(caps: dict[str, Capsule], pair: str) -> float:
    """Height (m) of the torso axis that a leg pair ('front' or 'back') holds standing straight."""
    up, lo, torso = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"], caps["torso"]
    return lo.r + 2.0 * lo.h + 2.0 * up.h + hip_drop(torso.r, up.r)


def placement(scales: np.ndarray) -> Placement:
    """Where every part sits at rest for a (valid) genome; see the comment above."""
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

    for leg, pair, sx, sy in LEGS:
        up, lo = caps[f"{pair}_upper_leg"], caps[f"{pair}_lower_leg"]
        hip = np.array([sx * t.h, sy * t.r, height - hip_drop(t.r, up.r)])
        knee = hip - [0, 0, 2.0 * up.h]
        foot = knee - [0, 0, 2.0 * lo.h]
        origin[f"{leg}_upper_leg"], fromto[f"{leg}_upper_leg"] = hip, (hip, knee)
        origin[f"{leg}_lower_leg"], fromto[f"{leg}_lower_leg"] = knee, (knee, foot)
        radius[f"{leg}_upper_leg"], radius[f"{leg}_lower_leg"] = up.r, lo.r

    n, hd, tl = caps["neck"], caps["head"], caps["tail"]
    u = unit_direction(NECK_ANGLE_DEG)
    neck0 = c + [t.h, 0, 0] + (t.r + n.r) * u
    neck1 = neck0 + 2.0 * n.h * u
    head0 = neck1 + (n.r + hd.r) * u
    head1 = head0 + [2.0 * hd.h, 0, 0]
    v = unit_direction(TAIL_ANGLE_DEG, backward=True)
    tail0 = c + [-t.h, 0, 0] + (t.r + tl.r) * v
    tail1 = tail0 + 2.0 * tl.h * v
    for name, a, b, r in (("neck", neck0, neck1, n.r), ("head", head0, head1, hd.r), ("tail", tail0, tail1, tl.r)):
        origin[name], fromto[name], radius[name] = a, (a, b), r
    return Placement(height, origin, fromto, radius)


# --------------------------------------------------------------------------- constraints
# Each by name; a genome that breaks one is repaired or rejected, never simulated:
# - ``equal_leg_length``: the front and back legs hold the torso at the same height (their lengths
#   from the torso's axis down to the floor agree within 1e-6 m);
# - ``matching_leg_cross_section``: an upper leg has the same x and z scales as the lower leg below it;
# - ``head_neck_tail_within_torso_width``: head, neck and tail are no wider than the torso;
# - ``torso_holds_legs``: the torso is wide enough that left and right legs keep CLEARANCE between
#   them, long enough that front and back legs do too, and the legs hold it CLEARANCE off the floor.

CONSTRAINTS = (
    "equal_leg_length",
    "matching_leg_cross_section",
    "head_neck_tail_within_torso_width",
    "torso_holds_legs",
)
_TOL = 1e-6
_S = SECTION_INDEX


def violations(s: np.ndarray) -> list[str]:
    """Names of the constraints that (8, 3) scales s (all > 0) break, in CONSTRAINTS order."""
    out = []
    caps = capsules(s)
    if abs(leg_height(caps, "front") - leg_height(caps, "back")) > _TOL:
        out.append("equal_leg_length")
    for pair in ("front", "back"):
        up, lo = s[_S[f"{pair}_upper_leg"]], s[_S[f"{pair}_lower_leg"]]
        if abs(up[0] - lo[0]) > 1e-9 or abs(up[2] - lo[2]) > 1e-9:
            out.append("matching_leg_cross_section")
            break
    rt = caps["torso"].r
    if any(caps[p].r > rt + 1e-9 for p in ("head", "neck", "tail")):
        out.append("head_neck_tail_within_torso_width")
    if not _torso_holds_legs(caps):
        out.append("torso_holds_legs")
    return out


def _torso_holds_legs(caps: dict[str, Capsule]) -> bool:
    t = caps["torso"]
    rf, rb = caps["front_upper_leg"].r, caps["back_upper_leg"].r
    wide = t.r + 1e-9 >= max(rf, rb, caps["front_lower_leg"].r, caps["back_lower_leg"].r) + CLEARANCE / 2
    long = 2 * t.h + 1e-9 >= rf + rb + CLEARANCE
    lowest = min(leg_height(caps, "front"), leg_height(caps, "back"))
    off_floor = lowest - t.r + 1e-9 >= CLEARANCE
    return wide and long and off_floor


# --------------------------------------------------------------------------- repair

def _scale_radius(row: np.ndarray, factor: float) -> None:
    """Scale a capsule's radius by `factor` through its x and z scales, in place, within bounds."""
    target = row[0] * row[2] * factor**2  # r ~ sqrt(sx * sz)
    row[0] = np.clip(row[0] * factor, SCALE_MIN, SCALE_MAX)
    row[2] = np.clip(target / row[0], SCALE_MIN, SCALE_MAX)
    row[0] = np.clip(target / row[2], SCALE_MIN, SCALE_MAX)


def _set_leg_length(s: np.ndarray, pair: str, length: float) -> None:
    """Give a leg pair the total cylinder length `length` (m), keeping the upper:lower ratio."""
    iu, il = _S[f"{pair}_upper_leg"], _S[f"{pair}_lower_leg"]
    hu, hl = DEFAULT_HALF_LENGTH[f"{pair}_upper_leg"], DEFAULT_HALF_LENGTH[f"{pair}_lower_leg"]
    cur = 2 * (hu * s[iu, 1] + hl * s[il, 1])
    f = length / cur
    s[iu, 1] = np.clip(s[iu, 1] * f, SCALE_MIN, SCALE_MAX)
    s[il, 1] = np.clip((length / 2 - hu * s[iu, 1]) / hl, SCALE_MIN, SCALE_MAX)
    s[iu, 1] = np.clip((length / 2 - hl * s[il, 1]) / hu, SCALE_MIN, SCALE_MAX)


def repair(scales: np.ndarray) -> np.ndarray:
    """Map any (8, 3) scales to valid ones, deterministically, changing as little as it can.

    Steps, in order (each keeps what the earlier ones fixed):
    1. clip every scale into [1/9, 3];
    2. upper and lower leg of a pair take the geometric mean of their x and of their z scales;
    3. grow the torso's radius (x, z) and length (y) until it holds the legs;
    4. shrink head, neck and tail radii (x, z) to at most the torso's;
    5. set both leg pairs' lengths (y) so they hold the torso at the same height, the
       mean of their two heights, raised if needed to keep the torso off the floor.
    """
    s = np.clip(np.array(scales, dtype=np.float64), SCALE_MIN, SCALE_MAX)
    for pair in ("front", "back"):
        iu, il = _S[f"{pair}_upper_leg"], _S[f"{pair}_lower_leg"]
        for ax in (0, 2):
            g = math.sqrt(s[iu, ax] * s[il, ax])
            s[iu, ax] = s[il, ax] = g

    caps = capsules(s)
    it = _S["torso"]
    r_need = max(caps["front_upper_leg"].r, caps["back_upper_leg"].r) + CLEARANCE / 2 + 1e-9
    if caps["torso"].r < r_need:
        _scale_radius(s[it], r_need / caps["torso"].r)
    h_need = (caps["front_upper_leg"].r + caps["back_upper_leg"].r + CLEARANCE) / 2 + 1e-9
    if caps["torso"].h < h_need:
        s[it, 1] = min(SCALE_MAX, h_need / DEFAULT_HALF_LENGTH["torso"])

    caps = capsules(s)
    for part in ("head", "neck", "tail"):
        if caps[part].r > caps["torso"].r:
            _scale_radius(s[_S[part]], caps["torso"].r / caps[part].r * (1 - 1e-12))

    caps = capsules(s)
    rt = caps["torso"].r

    def offset(pair: str) -> float:  # height that is not cylinder length
        return caps[f"{pair}_lower_leg"].r + hip_drop(rt, caps[f"{pair}_upper_leg"].r)

    def length_range(pair: str) -> tuple[float, float]:
        h = DEFAULT_HALF_LENGTH[f"{pair}_upper_leg"] + DEFAULT_HALF_LENGTH[f"{pair}_lower_leg"]
        return 2 * h * SCALE_MIN, 2 * h * SCALE_MAX

    heights = [leg_height(caps, p) for p in ("front", "back")]
    target = max(sum(heights) / 2, rt + CLEARANCE + 1e-6)
    lo = max(offset(p) + length_range(p)[0] for p in ("front", "back"))
    hi = min(offset(p) + length_range(p)[1] for p in ("front", "back"))
    target = float(np.clip(target, lo, hi))
    for pair in ("front", "back"):
        _set_leg_length(s, pair, target - offset(pair))
    return s


PLAN = register(BodyPlan(
    name="quadruped", parts=PARTS, parent=PARENT, part_section=PART_SECTION, sections=SECTIONS,
    scale_bounds=(SCALE_MIN, SCALE_MAX), feet=FEET, fall_parts=FALL_PARTS,
    joint_range_deg={p: JOINT_RANGE_DEG[joint_kind(p)] for p in ACTUATED_PARTS},
    capsules=capsules, placement=placement, constraints=CONSTRAINTS, violations=violations, repair=repair,
    colors={p: PART_COLOR.get(joint_kind(p), PART_COLOR["torso"]) for p in PARTS}, density=DENSITY))
