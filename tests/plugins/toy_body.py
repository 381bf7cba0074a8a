"""A toy body plan from outside the package: a torso on two legs, three capsules (``body.plan: toy_body:PLAN``).

Genome: 2 sections (torso, leg; both legs share theirs) x (x, y, z) scales in [0.5, 2].  The torso lies
along x; the legs hang straight down from its sides at x = 0, their lower spheres on the floor.  Within
the bounds the legs always clear each other (r_leg <= 0.05 m < r_torso - CLEARANCE / 2), so the plan
has no constraint beyond its bounds and repair only clips.
"""

from __future__ import annotations

import math

import numpy as np

from gaitforge.body.geometry import Placement
from gaitforge.body.plan import BodyPlan, capsules_from

SECTIONS = ("torso", "leg")
RADIUS = {"torso": 0.12, "leg": 0.025}  # m at scale 1
HALF_LENGTH = {"torso": 0.25, "leg": 0.25}  # m at scale 1
LOW, HIGH = 0.5, 2.0
PARTS = ("torso", "left_leg", "right_leg")
PART_SECTION = {"torso": "torso", "left_leg": "leg", "right_leg": "leg"}


def capsules(scales):
    return capsules_from(scales, SECTIONS, RADIUS, HALF_LENGTH)


def placement(scales) -> Placement:
    """Torso at the height its legs hold it; each leg's top sphere touches the torso from below."""
    caps = capsules(scales)
    t, leg = caps["torso"], caps["leg"]
    drop = math.sqrt(leg.r**2 + 2.0 * t.r * leg.r)  # hip below the torso axis
    height = leg.r + 2.0 * leg.h + drop
    c = np.array([0.0, 0.0, height])
    origin = {"torso": c}
    fromto = {"torso": (c + [-t.h, 0, 0], c + [t.h, 0, 0])}
    radius = {"torso": t.r}
    for name, side in (("left_leg", 1.0), ("right_leg", -1.0)):
        hip = np.array([0.0, side * t.r, height - drop])
        origin[name], fromto[name], radius[name] = hip, (hip, hip - [0, 0, 2.0 * leg.h]), leg.r
    return Placement(height, origin, fromto, radius)


PLAN = BodyPlan(
    name="toy_biped", parts=PARTS, parent={"left_leg": "torso", "right_leg": "torso"}, part_section=PART_SECTION,
    sections=SECTIONS, scale_bounds=(LOW, HIGH), feet=("left_leg", "right_leg"), fall_parts=("torso",),
    joint_range_deg={p: ((-20, 20), (-45, 45), (-20, 20)) for p in ("left_leg", "right_leg")},
    capsules=capsules, placement=placement, constraints=(), violations=lambda s: [],
    repair=lambda s: np.clip(np.array(s, dtype=np.float64), LOW, HIGH),
    colors={"torso": [0.85, 0.45, 0.25, 1], "left_leg": [0.35, 0.55, 0.8, 1], "right_leg": [0.35, 0.55, 0.8, 1]})
