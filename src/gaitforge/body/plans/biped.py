"""The biped: an upright torso with a head, on two legs of upper leg, lower leg and foot: 8 parts, 21 actions.

Frames: MuJoCo world, x forward, y left, z up, metres.  The torso (the root) stands vertical, so the walking
task's tilt rule is the rule that it stays up.  Genome: 5 sections (torso, head, upper_leg, lower_leg, foot;
left and right legs share theirs) x (x, y, z) scales in [0.5, 2], sized as the quadruped's
(r = r0 sqrt(sx sz), h = h0 sy).

Placement at rest: the hips hang from the torso's bottom pole at y = +-w, w the widest leg part's radius
plus half of ``CLEARANCE`` (so left and right legs never touch) but at least half the torso's radius; the
legs hang straight down; each foot lies along x on the floor, its axis at height r_foot, the ankle a
quarter of the way along it.  Default body: 1.7 m tall, about 65 kg at the density of water.

Tapered (``body.tapered``: every function below takes ``tapered=True``): near ends (radius r0 sx) are the
torso's bottom, the head's neck end, the legs' tops and the foot's heel; far ends (r0 sz) the others.  The hips
hang from the torso's bottom (near) sphere, the head sits on its top (far) one; the foot's heel and toe spheres
both rest on the floor (its axis rises from heel to toe by their difference in radius, still 2 h long) and the
ankle lies a quarter of the way along it; widths use the larger radius (``Capsule.r_max``), and
``leg_within_foot`` compares the lower leg's far (ankle) radius with the ankle's height.

Constraints: ``head_within_torso_width`` (the head no wider than the torso) and ``leg_within_foot``
(the lower leg no wider than its foot, whose axis carries the ankle, so the shin never reaches the floor).
"""

from __future__ import annotations

import math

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


def capsules(scales: np.ndarray, tapered: bool = False) -> dict[str, Capsule]:
    """Capsule dimensions per section from a (5, 3) scale array."""
    return capsules_from(scales, SECTIONS, DEFAULT_RADIUS, DEFAULT_HALF_LENGTH, tapered)


def ankle_height(ft: Capsule) -> float:
    """Height (m) of the ankle above the floor: on the foot's axis, a quarter of the way from heel to toe."""
    return ft.r + ANKLE_AT * (ft.r_far - ft.r) if ft.tapered else ft.r


def hip_width(caps: dict[str, Capsule]) -> float:
    """|y| (m) of each hip: the legs keep CLEARANCE between them, at least half the torso's radius out."""
    widest = max(caps[s].r_max for s in ("upper_leg", "lower_leg", "foot"))
    return max(widest + CLEARANCE / 2, caps["torso"].r_max / 2)


def placement(scales: np.ndarray, tapered: bool = False) -> Placement:
    """Where every part sits at rest; see the module docstring."""
    caps = capsules(scales, tapered)
    t, hd, up, lo, ft = (caps[s] for s in SECTIONS)
    height = ankle_height(ft) + 2 * lo.h + 2 * up.h + t.r + t.h  # torso centre above the floor
    c = np.array([0.0, 0.0, height])
    origin = {"torso": c}
    fromto = {"torso": (c - [0, 0, t.h], c + [0, 0, t.h])}
    radius, far = {"torso": t.r}, {"torso": t.r_far}
    head0 = c + [0, 0, t.h + t.r_far + hd.r]
    origin["head"], fromto["head"], radius["head"] = head0, (head0, head0 + [0, 0, 2 * hd.h]), hd.r
    far["head"] = hd.r_far
    w = hip_width(caps)
    if ft.tapered:  # heel and toe spheres on the floor: the axis rises by their difference, still 2 h long
        rise = ft.r_far - ft.r
        run = math.sqrt(max((2 * ft.h) ** 2 - rise**2, 0.0))
    for side, sy in SIDES:
        hip = np.array([0.0, sy * w, height - t.h - t.r])
        knee = hip - [0, 0, 2 * up.h]
        ankle = knee - [0, 0, 2 * lo.h]
        if ft.tapered:
            heel, toe = ankle - [ANKLE_AT * run, 0, ANKLE_AT * rise], ankle + [(1 - ANKLE_AT) * run, 0, (1 - ANKLE_AT) * rise]
        else:
            heel, toe = ankle - [ANKLE_AT * 2 * ft.h, 0, 0], ankle + [(1 - ANKLE_AT) * 2 * ft.h, 0, 0]
        for seg, o, ends, cap in (("upper_leg", hip, (hip, knee), up), ("lower_leg", knee, (knee, ankle), lo),
                                  ("foot", ankle, (heel, toe), ft)):
            origin[f"{side}_{seg}"], fromto[f"{side}_{seg}"], radius[f"{side}_{seg}"] = o, ends, cap.r
            far[f"{side}_{seg}"] = cap.r_far
    return Placement(height, origin, fromto, radius, far)


def violations(s: np.ndarray, tapered: bool = False) -> list[str]:
    """Names of the constraints that (5, 3) scales s break, in CONSTRAINTS order."""
    caps = capsules(s, tapered)
    out = []
    if caps["head"].r_max > caps["torso"].r_max + 1e-9:
        out.append("head_within_torso_width")
    if caps["lower_leg"].r_far > ankle_height(caps["foot"]) + 1e-9:
        out.append("leg_within_foot")
    return out


def _shrink_radius(s: np.ndarray, section: str, to: float, tapered: bool = False) -> None:
    """Scale a section's x and z scales so its radius is at most `to` (m), in place, within bounds (tapered: the
    head's larger radius, the lower leg's far one, both ends' radii scaled alike)."""
    i = SECTION_INDEX[section]
    cap = capsules(s, tapered)[section]
    r = cap.r if not tapered else cap.r_max if section == "head" else cap.r_far
    if r <= to:
        return
    f = (to / r) * (1 - 1e-12)
    if tapered:
        s[i, 0], s[i, 2] = np.clip(s[i, 0] * f, SCALE_MIN, SCALE_MAX), np.clip(s[i, 2] * f, SCALE_MIN, SCALE_MAX)
        return
    target = s[i, 0] * s[i, 2] * f * f
    s[i, 0] = np.clip(s[i, 0] * f, SCALE_MIN, SCALE_MAX)
    s[i, 2] = np.clip(target / s[i, 0], SCALE_MIN, SCALE_MAX)
    s[i, 0] = np.clip(target / s[i, 2], SCALE_MIN, SCALE_MAX)


def repair(scales: np.ndarray, tapered: bool = False) -> np.ndarray:
    """Clip into bounds, then shrink the head to the torso's radius and the lower leg to the foot's
    (tapered: to the ankle's height)."""
    s = np.clip(np.array(scales, dtype=np.float64), SCALE_MIN, SCALE_MAX)
    _shrink_radius(s, "head", capsules(s, tapered)["torso"].r_max, tapered)
    _shrink_radius(s, "lower_leg", ankle_height(capsules(s, tapered)["foot"]), tapered)
    return s


PLAN = register(BodyPlan(
    name="biped", parts=PARTS, parent=PARENT, part_section=PART_SECTION, sections=SECTIONS,
    scale_bounds=(SCALE_MIN, SCALE_MAX), feet=tuple(f"{side}_foot" for side, _ in SIDES), fall_parts=("torso", "head"),
    joint_range_deg={p: JOINT_RANGE_DEG[PART_SECTION[p]] for p in PARTS[1:]},
    capsules=capsules, placement=placement, constraints=CONSTRAINTS, violations=violations, repair=repair,
    colors={p: COLOR[PART_SECTION[p]] for p in PARTS}))
