"""The biped: an upright torso with a head, on two legs of upper leg, lower leg and foot: 8 parts, 21 actions.

Frames: MuJoCo world, x forward, y left, z up, metres.  The torso (the root) stands vertical, so the walking
task's tilt rule is the rule that it stays up.  Genome: 5 sections (torso, head, upper_leg, lower_leg, foot;
left and right legs share theirs) x (x, y, z) scales in [0.5, 2], sized as the quadruped's
(r = r0 sqrt(sx sz), h = h0 sy).

Placement at rest: the hips hang from the torso's bottom pole at y = +-w, w the widest leg part's radius
plus half of ``CLEARANCE`` (so left and right legs never touch) but at least half the torso's radius; the
legs hang straight down; each foot lies along x on the floor, its axis at height r_foot, the ankle a
quarter of the way along it.  Default body: 1.7 m tall, about 40 kg.

Constraints: ``head_within_torso_width`` (the head no wider than the torso) and ``leg_within_foot``
(the lower leg no wider than its foot, whose axis carries the ankle, so the shin never reaches the floor).
"""

from __future__ import annotations


import numpy as np

from ..geometry import Capsule, Placement
from ..plan import BodyPlan, capsules_from, register

SECTIONS = ("torso", "head", "upper_leg", "lower_leg", "foot")
SECTION_INDEX = {name: i for i, name in enumerate(SECTIONS)}
DEFAULT_RADIUS = {"torso": 0.12, "head": 0.10, "upper_leg": 0.07, "lower_leg": 0.06, "foot": 0.06}
DEFAULT_HALF_LENGTH = {"torso": 0.20, "head": 0.03, "upper_leg": 0.20, "lower_leg": 0.20, "foot": 0.12}
SCALE_MIN, SCALE_MAX = 0.5, 2.0
CLEARANCE = 0.02  # m between the two legs at rest
ANKLE_AT = 0.25  # the ankle's place along the foot, from its heel

SIDES = (("left", +1), ("right", -1))
PARTS = ("torso", "head") + tuple(f"{side}_{seg}" for side, _ in SIDES for seg in ("upper_leg", "lower_leg", "foot"))
PART_SECTION = {"torso": "torso", "head": "head",
                **{f"{side}_{seg}": seg for side, _ in SIDES for seg in ("upper_leg", "lower_leg", "foot")}}
PARENT = {"head": "torso"}
for _side, _ in SIDES:
    PARENT[f"{_side}_upper_leg"] = "torso"
    PARENT[f"{_side}_lower_leg"] = f"{_side}_upper_leg"
    PARENT[f"{_side}_foot"] = f"{_side}_lower_leg"
#: Per-axis joint limits (deg): (roll about x, pitch about y, yaw about z), per section.
JOINT_RANGE_DEG = {
    "head": ((-20, 20), (-30, 30), (-30, 30)),
    "upper_leg": ((-30, 30), (-60, 60), (-30, 30)),
    "lower_leg": ((-10, 10), (-75, 75), (-10, 10)),
    "foot": ((-20, 20), (-40, 40), (-15, 15)),
}
COLOR = {"torso": [0.85, 0.45, 0.25, 1], "head": [0.95, 0.7, 0.35, 1], "upper_leg": [0.35, 0.55, 0.8, 1],
         "lower_leg": [0.25, 0.4, 0.65, 1], "foot": [0.2, 0.3, 0.5, 1]}
CONSTRAINTS = ("head_within_torso_width", "leg_within_foot")


def capsules(scales: np.ndarray) -> dict[str, Capsule]:
    """Capsule dimensions per section from a (5, 3) scale array."""
    return capsules_from(scales, SECTIONS, DEFAULT_RADIUS, DEFAULT_HALF_LENGTH)


def hip_width(caps: dict[str, Capsule]) -> float:
    """|y| (m) of each hip: the legs keep CLEARANCE between them, at least half the torso's radius out."""
    widest = max(caps[s].r for s in ("upper_leg", "lower_leg", "foot"))
    return max(widest + CLEARANCE / 2, caps["torso"].r / 2)


def placement(scales: np.ndarray) -> Placement:
    """Where every part sits at rest; see the module docstring."""
    caps = capsules(scales)
    t, hd, up, lo, ft = (caps[s] for s in SECTIONS)
    height = ft.r + 2 * lo.h + 2 * up.h + t.r + t.h  # torso centre above the floor
    c = np.array([0.0, 0.0, height])
    origin = {"torso": c}
    fromto = {"torso": (c - [0, 0, t.h], c + [0, 0, t.h])}
    radius = {"torso": t.r}
    head0 = c + [0, 0, t.h + t.r + hd.r]
    origin["head"], fromto["head"], radius["head"] = head0, (head0, head0 + [0, 0, 2 * hd.h]), hd.r
    w = hip_width(caps)
    for side, sy in SIDES:
        hip = np.array([0.0, sy * w, height - t.h - t.r])
        knee = hip - [0, 0, 2 * up.h]
        ankle = knee - [0, 0, 2 * lo.h]
        heel, toe = ankle - [ANKLE_AT * 2 * ft.h, 0, 0], ankle + [(1 - ANKLE_AT) * 2 * ft.h, 0, 0]
        for seg, o, ends, r in (("upper_leg", hip, (hip, knee), up.r), ("lower_leg", knee, (knee, ankle), lo.r),
                                ("foot", ankle, (heel, toe), ft.r)):
            origin[f"{side}_{seg}"], fromto[f"{side}_{seg}"], radius[f"{side}_{seg}"] = o, ends, r
    return Placement(height, origin, fromto, radius)


def violations(s: np.ndarray) -> list[str]:
    """Names of the constraints that (5, 3) scales s break, in CONSTRAINTS order."""
    caps = capsules(s)
    out = []
    if caps["head"].r > caps["torso"].r + 1e-9:
        out.append("head_within_torso_width")
    if caps["lower_leg"].r > caps["foot"].r + 1e-9:
        out.append("leg_within_foot")
    return out


def _shrink_radius(s: np.ndarray, section: str, to: float) -> None:
    """Scale a section's x and z scales so its radius is at most `to` (m), in place, within bounds."""
    i = SECTION_INDEX[section]
    r = capsules(s)[section].r
    if r <= to:
        return
    f = (to / r) * (1 - 1e-12)
    target = s[i, 0] * s[i, 2] * f * f
    s[i, 0] = np.clip(s[i, 0] * f, SCALE_MIN, SCALE_MAX)
    s[i, 2] = np.clip(target / s[i, 0], SCALE_MIN, SCALE_MAX)
    s[i, 0] = np.clip(target / s[i, 2], SCALE_MIN, SCALE_MAX)


def repair(scales: np.ndarray) -> np.ndarray:
    """Clip into bounds, then shrink the head to the torso's radius and the lower leg to the foot's."""
    s = np.clip(np.array(scales, dtype=np.float64), SCALE_MIN, SCALE_MAX)
    _shrink_radius(s, "head", capsules(s)["torso"].r)
    _shrink_radius(s, "lower_leg", capsules(s)["foot"].r)
    return s


PLAN = register(BodyPlan(
    name="biped", parts=PARTS, parent=PARENT, part_section=PART_SECTION, sections=SECTIONS,
    scale_bounds=(SCALE_MIN, SCALE_MAX), feet=tuple(f"{side}_foot" for side, _ in SIDES), fall_parts=("torso", "head"),
    joint_range_deg={p: JOINT_RANGE_DEG[PART_SECTION[p]] for p in PARTS[1:]},
    capsules=capsules, placement=placement, constraints=CONSTRAINTS, violations=violations, repair=repair,
    colors={p: COLOR[PART_SECTION[p]] for p in PARTS}))
