"""The segmented body: a chain of one to three torso segments, each carrying a pair of two-part legs; the number of
segments is a gene.

Frames: MuJoCo world, x forward, y left, z up, metres.  Parts, 17 (48 actions): ``segment1`` (the root) with the
neck and head at its front; ``segment2`` hinged to segment1's rear and ``segment3`` to segment2's (three hinges each,
the spine: roll +-15, pitch +-20, yaw +-30 deg); each segment k has a pair of legs, ``segment<k>_left_upper_leg``,
``..._left_lower_leg``, ``..._right_upper_leg``, ``..._right_lower_leg``, hanging from its centre.  One segment is a
body on one pair of legs (it cannot stand still: the GA may try it and select it away), two a quadruped with a
flexible spine (the default body: ~2.1 m nose to tail, its segments' axis 0.95 m up, ~175 kg; one segment ~96 kg,
three ~254 kg), three a hexapod.

Genome, 6 sections x (x, y, z) scales in [1/9, 3] (the quadruped's bounds): ``head``, ``neck``, ``segment`` (every
torso segment), ``upper_leg``, ``lower_leg`` (every leg: pairs share their sections, so all pairs are one length and
no gene belongs to a segment that may be folded away), sized as the quadruped's (r = r0 sqrt(sx sz), h = h0 sy), and
``segment_count``:

    segments  n = clip(2 + floor(log2(sx) + 1/2), 1, 3)   (sx of the segment_count row)

that is n = 1 below 1/sqrt(2), 2 from 1/sqrt(2) to below sqrt(2), 3 from sqrt(2).  The gene is continuous (every
value within the bounds is valid; the GA's log-normal mutation and CMA-ES move it as any other gene) and read by
rounding its log: the three counts' ranges are centred, on a log scale, at 1/2, 1 (the default genome: 2 segments)
and 2, so a mutation steps up or down equally easily.  The row's y and z scales mean nothing: a constraint holds them
at 1, so one body has one genome and the policy's genome features (the row's x among them) carry no noise.

Why segments fold rather than vanish: a population is stepped as one batch under one policy (``sim.batch``), so
every genome of a plan must compile to one model layout (nq, nv, nu, nbody, ngeom, sensors, mjData size).  Every
genome's model therefore has all three segments and six legs; the segments past n, with their legs, are *folded*
(``Placement.folded``, ``BodyPlan.foldable``): each becomes a ``FOLDED_RADIUS`` capsule at the centre of segment n,
inside it, and the builder makes it contact-free, invisible, ``FOLDED_MASS`` kg, its hinges locked and its actuators
without effect.  Folded parts are a leaf subtree (only the rear segments fold, each with its legs), so they carry
no load: the body behaves as the shorter one.  Their feet never touch the floor (observed 0), their actions do
nothing, and the genome features tell the policy n.  Torso segments rather than leg segments: a folded middle leg
segment would carry the lower leg's load through locked (soft) hinges; a folded rear segment carries nothing.

Placement at rest: the segments lie along -x at the height H that straight legs hold them (as the quadruped's torso,
H = r_lower + 2 h_lower + 2 h_upper + hip drop); neighbouring segments' caps are ``SPINE_GAP`` apart (their centres
2 h + 2 r + SPINE_GAP apart) and the spine hinge between them sits in the gap's middle; segment k's legs hang
straight down from (x_k, +-r, H - hip drop), feet on the floor; the neck and head leave segment1's front cap as the
quadruped's. The reset noise on the spine's pitch hinges tips the segments behind them, so at reset some feet stand
up to noise x spacing x (n - 1)^2 / 2 above the floor (~3 cm for three default segments; the deepest foot sets the
height, as for every plan). There is no tail (it would hang from the last unfolded segment, which differs by
genome). No tapered variant (``body.tapered=true`` is refused).

Constraints, by name (a genome that breaks one is repaired or rejected, never simulated):
- ``matching_leg_cross_section``: the upper leg has the lower leg's x and z scales;
- ``head_neck_within_segment_width``: head and neck are no wider than a segment;
- ``segment_holds_legs``: a segment is wide enough that its left and right legs keep ``CLEARANCE`` between them
  (neighbouring pairs, at least 2 r + ``SPINE_GAP`` apart, then keep it too), and the legs hold the segments
  ``CLEARANCE`` off the floor;
- ``segment_count_row_at_one``: the segment_count row's y and z scales are 1.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry import FOLDED_RADIUS, Capsule, Placement, unit_direction
from ..legged import CLEARANCE, JOINT_RANGE_DEG as LEG_JOINT_RANGE_DEG, PART_COLOR, SIDES, hip_drop
from ..plan import BodyPlan, capsules_from, register

SEGMENTS = ("segment1", "segment2", "segment3")
MIN_SEGMENTS, MAX_SEGMENTS = 1, len(SEGMENTS)
COUNT_SECTION = "segment_count"
CAPSULE_SECTIONS = ("head", "neck", "segment", "upper_leg", "lower_leg")
SECTIONS = CAPSULE_SECTIONS + (COUNT_SECTION,)
SECTION_INDEX = {name: i for i, name in enumerate(SECTIONS)}
#: Default capsule radius r0 and cylinder half-length h0 per capsule section (m).
DEFAULT_RADIUS = {"head": 0.10, "neck": 0.07, "segment": 0.15, "upper_leg": 0.08, "lower_leg": 0.08}
DEFAULT_HALF_LENGTH = {"head": 0.10, "neck": 0.15, "segment": 0.20, "upper_leg": 0.175, "lower_leg": 0.175}
SCALE_MIN, SCALE_MAX = 1.0 / 9.0, 3.0
SPINE_GAP = 0.02  # m between neighbouring segments' caps at rest
NECK_ANGLE_DEG = 45.0  # the neck rises from segment1's front at this angle above horizontal
CONSTRAINTS = ("matching_leg_cross_section", "head_neck_within_segment_width", "segment_holds_legs",
               "segment_count_row_at_one")
#: Per-axis joint limits (deg): (roll about x, pitch about y, yaw about z), per part kind.
JOINT_RANGE_DEG = {"spine": ((-15, 15), (-20, 20), (-30, 30)), "neck": LEG_JOINT_RANGE_DEG["neck"],
                   "head": LEG_JOINT_RANGE_DEG["head"], "upper_leg": LEG_JOINT_RANGE_DEG["upper_leg"],
                   "lower_leg": LEG_JOINT_RANGE_DEG["lower_leg"]}
LEG_PARTS = ("upper_leg", "lower_leg")
_TOL = 1e-9


def legs_of(segment: str) -> tuple[str, ...]:
    """The four leg parts of a segment: left upper, left lower, right upper, right lower."""
    return tuple(f"{segment}_{side}_{seg}" for side, _ in SIDES for seg in LEG_PARTS)


PARTS = ("segment1", "neck", "head") + legs_of("segment1") + tuple(
    p for k in SEGMENTS[1:] for p in (k,) + legs_of(k))
PART_SECTION = {"neck": "neck", "head": "head", **{k: "segment" for k in SEGMENTS},
                **{f"{k}_{side}_{seg}": seg for k in SEGMENTS for side, _ in SIDES for seg in LEG_PARTS}}
PARENT = {"neck": "segment1", "head": "neck",
          **{k: prev for prev, k in zip(SEGMENTS, SEGMENTS[1:])},
          **{f"{k}_{side}_upper_leg": k for k in SEGMENTS for side, _ in SIDES},
          **{f"{k}_{side}_lower_leg": f"{k}_{side}_upper_leg" for k in SEGMENTS for side, _ in SIDES}}
FEET = tuple(f"{k}_{side}_lower_leg" for k in SEGMENTS for side, _ in SIDES)
#: Parts a genome may fold away: every segment past the first, with its legs.
FOLDABLE = tuple(p for k in SEGMENTS[1:] for p in (k,) + legs_of(k))


def joint_kind(part: str) -> str:
    """The joint-limit family of a part: 'spine', 'neck', 'head', 'upper_leg' or 'lower_leg'."""
    if part in SEGMENTS:
        return "spine"
    return PART_SECTION[part]


def part_color(part: str) -> list[float]:
    """RGBA: the quadruped's colours; even segments a shade darker, so the segments show."""
    if part in SEGMENTS:
        shade = 0.85 if SEGMENTS.index(part) % 2 else 1.0
        return [c * shade for c in PART_COLOR["torso"][:3]] + [1.0]
    return PART_COLOR[PART_SECTION[part]]


def segment_count(scales: np.ndarray) -> int:
    """The number of unfolded segments, 1 to 3: clip(2 + floor(log2(sx) + 1/2), 1, 3) of the segment_count row."""
    sx = float(scales[SECTION_INDEX[COUNT_SECTION], 0])
    if not sx > 0:  # out of bounds: never built (the genome is refused), but keep the answer defined
        return MIN_SEGMENTS
    return int(min(max(2 + math.floor(math.log2(sx) + 0.5), MIN_SEGMENTS), MAX_SEGMENTS))


def capsules(scales: np.ndarray) -> dict[str, Capsule]:
    """Capsule dimensions per capsule section (every section but segment_count) from a (6, 3) scale array."""
    return capsules_from(np.asarray(scales)[:len(CAPSULE_SECTIONS)], CAPSULE_SECTIONS, DEFAULT_RADIUS,
                         DEFAULT_HALF_LENGTH)


def leg_height(caps: dict[str, Capsule]) -> float:
    """Height (m) of the segments' axis that the legs hold standing straight."""
    up, lo = caps["upper_leg"], caps["lower_leg"]
    return lo.r + 2.0 * lo.h + 2.0 * up.h + hip_drop(caps["segment"].r, up.r)


def segment_spacing(caps: dict[str, Capsule]) -> float:
    """Distance (m) between neighbouring segments' centres at rest: 2 h + 2 r + SPINE_GAP."""
    seg = caps["segment"]
    return 2.0 * seg.h + 2.0 * seg.r + SPINE_GAP


def placement(scales: np.ndarray) -> Placement:
    """Where every part sits at rest, and which are folded; see the module docstring."""
    caps = capsules(scales)
    seg, up, lo = caps["segment"], caps["upper_leg"], caps["lower_leg"]
    n = segment_count(scales)
    height = leg_height(caps)
    spacing = segment_spacing(caps)
    drop = hip_drop(seg.r, up.r)
    origin: dict[str, np.ndarray] = {}
    fromto: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    radius: dict[str, float] = {}
    centres = [np.array([-k * spacing, 0.0, height]) for k in range(MAX_SEGMENTS)]
    hide = centres[n - 1]  # folded parts sit inside the last unfolded segment
    folded = set()

    def put(part: str, at: np.ndarray, a: np.ndarray, b: np.ndarray, r: float) -> None:
        origin[part], fromto[part], radius[part] = at, (a, b), r

    for k, name in enumerate(SEGMENTS):
        if k >= n:
            for part in (name,) + legs_of(name):
                put(part, hide, hide - [FOLDED_RADIUS, 0, 0], hide + [FOLDED_RADIUS, 0, 0], FOLDED_RADIUS)
                folded.add(part)
            continue
        c = centres[k]
        front, rear = c + [seg.h, 0, 0], c - [seg.h, 0, 0]
        if k == 0:
            put(name, c, rear, front, seg.r)
        else:  # the spine hinge: halfway across the gap to the segment in front
            put(name, c + [seg.h + seg.r + SPINE_GAP / 2, 0, 0], front, rear, seg.r)
        for side, sy in SIDES:
            hip = c + [0.0, sy * seg.r, -drop]
            knee = hip - [0, 0, 2.0 * up.h]
            foot = knee - [0, 0, 2.0 * lo.h]
            put(f"{name}_{side}_upper_leg", hip, hip, knee, up.r)
            put(f"{name}_{side}_lower_leg", knee, knee, foot, lo.r)

    neck, head = caps["neck"], caps["head"]
    u = unit_direction(NECK_ANGLE_DEG)
    neck0 = centres[0] + [seg.h, 0, 0] + (seg.r + neck.r) * u
    neck1 = neck0 + 2.0 * neck.h * u
    head0 = neck1 + (neck.r + head.r) * u
    put("neck", neck0, neck0, neck1, neck.r)
    put("head", head0, head0, head0 + [2.0 * head.h, 0, 0], head.r)
    return Placement(height, origin, fromto, radius, folded=frozenset(folded))


# --------------------------------------------------------------------------- constraints

def _holds_legs(caps: dict[str, Capsule]) -> bool:
    seg = caps["segment"]
    wide = seg.r + _TOL >= max(caps["upper_leg"].r, caps["lower_leg"].r) + CLEARANCE / 2
    off_floor = leg_height(caps) - seg.r + _TOL >= CLEARANCE
    return wide and off_floor


def violations(s: np.ndarray) -> list[str]:
    """Names of the constraints that (6, 3) scales s (all > 0) break, in CONSTRAINTS order."""
    caps = capsules(s)
    out = []
    up, lo = s[SECTION_INDEX["upper_leg"]], s[SECTION_INDEX["lower_leg"]]
    if abs(up[0] - lo[0]) > _TOL or abs(up[2] - lo[2]) > _TOL:
        out.append("matching_leg_cross_section")
    if any(caps[p].r > caps["segment"].r + _TOL for p in ("head", "neck")):
        out.append("head_neck_within_segment_width")
    if not _holds_legs(caps):
        out.append("segment_holds_legs")
    count_row = s[SECTION_INDEX[COUNT_SECTION]]
    if abs(count_row[1] - 1.0) > _TOL or abs(count_row[2] - 1.0) > _TOL:
        out.append("segment_count_row_at_one")
    return out


# --------------------------------------------------------------------------- repair

def _scale_radius(row: np.ndarray, factor: float) -> None:
    """Scale a capsule's radius by ``factor`` through its x and z scales (r ~ sqrt(sx sz)), in place, within bounds."""
    target = row[0] * row[2] * factor**2
    row[0] = np.clip(row[0] * factor, SCALE_MIN, SCALE_MAX)
    row[2] = np.clip(target / row[0], SCALE_MIN, SCALE_MAX)
    row[0] = np.clip(target / row[2], SCALE_MIN, SCALE_MAX)


def repair(scales: np.ndarray) -> np.ndarray:
    """Map any scales to valid ones, deterministically, changing as little as it can.

    Steps, in order (each keeps what the earlier ones fixed):
    1. clip every scale into the bounds (the segment count keeps its value: any in bounds is valid);
    2. set the segment_count row's y and z to 1;
    3. upper and lower leg take the geometric mean of their x and of their z scales;
    4. grow the segment's radius (x, z) until it holds the legs apart;
    5. shrink head and neck radii (x, z) to at most the segment's;
    6. lengthen the legs (y, keeping the upper:lower ratio) until they hold the segments off the floor.
    """
    s = np.clip(np.array(scales, dtype=np.float64), SCALE_MIN, SCALE_MAX)
    ic, iu, il, iseg = (SECTION_INDEX[k] for k in (COUNT_SECTION, "upper_leg", "lower_leg", "segment"))
    s[ic, 1] = s[ic, 2] = 1.0
    for ax in (0, 2):
        s[iu, ax] = s[il, ax] = math.sqrt(s[iu, ax] * s[il, ax])

    caps = capsules(s)
    r_need = max(caps["upper_leg"].r, caps["lower_leg"].r) + CLEARANCE / 2 + 1e-9
    if caps["segment"].r < r_need:
        _scale_radius(s[iseg], r_need / caps["segment"].r)

    caps = capsules(s)
    for part in ("head", "neck"):
        if caps[part].r > caps["segment"].r:
            _scale_radius(s[SECTION_INDEX[part]], caps["segment"].r / caps[part].r * (1 - 1e-12))

    caps = capsules(s)
    need = caps["segment"].r + CLEARANCE + 1e-6
    if leg_height(caps) < need:
        hu, hl = DEFAULT_HALF_LENGTH["upper_leg"], DEFAULT_HALF_LENGTH["lower_leg"]
        length = need - (leg_height(caps) - 2.0 * (caps["upper_leg"].h + caps["lower_leg"].h))  # cylinders, total
        f = length / (2.0 * (caps["upper_leg"].h + caps["lower_leg"].h))
        s[iu, 1] = np.clip(s[iu, 1] * f, SCALE_MIN, SCALE_MAX)
        s[il, 1] = np.clip((length / 2 - hu * s[iu, 1]) / hl, SCALE_MIN, SCALE_MAX)
        s[iu, 1] = np.clip((length / 2 - hl * s[il, 1]) / hu, SCALE_MIN, SCALE_MAX)
    return s


PLAN = register(BodyPlan(
    name="segmented", parts=PARTS, parent=PARENT, part_section=PART_SECTION, sections=SECTIONS,
    scale_bounds=(SCALE_MIN, SCALE_MAX), feet=FEET, fall_parts=SEGMENTS + ("head",),
    joint_range_deg={p: JOINT_RANGE_DEG[joint_kind(p)] for p in PARTS[1:]},
    capsules=capsules, placement=placement, constraints=CONSTRAINTS, violations=violations, repair=repair,
    colors={p: part_color(p) for p in PARTS}, foldable=FOLDABLE))
