"""Names and default dimensions of the quadruped's 12 parts, in one place.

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
JOINT_AXES = ("x", "y", "z")


def joint_kind(part: str) -> str:
    """The joint-limit family of a part ('neck', 'head', 'tail', 'upper_leg', 'lower_leg')."""
    for kind in ("upper_leg", "lower_leg"):
        if part.endswith(kind):
            return kind
    return part


def joint_names(part: str) -> tuple[str, str, str]:
    """The three hinge names of a part, about its x, y and z axes."""
    return tuple(f"{part}_j{a}" for a in JOINT_AXES)  # type: ignore[return-value]
