"""The genome: 8 sections x 3 scales, its bounds and constraints, repair, sampling, JSON.

A genome is an (8, 3) float array, rows in ``parts.SECTIONS`` order, columns the
section's (x, y, z) scales (y = the capsule's long axis, see ``parts``), each in
[1/9, 3].  Left and right legs share their section, so they stay mirrored.

Constraints (SPEC 2), each by name; a genome that breaks one is repaired or
rejected, never simulated:

- ``equal_leg_length``: the front and back legs hold the torso at the same height
  (their lengths from the torso's axis down to the floor agree within 1e-6 m);
- ``matching_leg_cross_section``: an upper leg has the same x and z scales as the
  lower leg below it (front and back);
- ``head_neck_tail_within_torso_width``: head, neck and tail are no wider than the torso;
- ``torso_holds_legs``: the torso is wide enough that left and right legs keep
  CLEARANCE between them, long enough that front and back legs do too, and the
  legs hold it at least CLEARANCE off the floor.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import geometry
from . import parts

FORMAT = "gaitforge.genome"
FORMAT_VERSION = 1
CONSTRAINTS = (
    "equal_leg_length",
    "matching_leg_cross_section",
    "head_neck_tail_within_torso_width",
    "torso_holds_legs",
)
_TOL = 1e-6
_S = parts.SECTION_INDEX


class GenomeError(ValueError):
    """A genome that cannot be read, or that breaks named constraints."""


@dataclass(frozen=True, eq=False)
class Genome:
    """Immutable (8, 3) array of scales; build with ``Genome(array)`` or the helpers below."""

    scales: np.ndarray

    def __post_init__(self) -> None:
        a = np.array(self.scales, dtype=np.float64)
        if a.shape != (len(parts.SECTIONS), 3):
            raise GenomeError(f"genome must be {len(parts.SECTIONS)}x3 scales, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise GenomeError("genome has a non-finite scale")
        a.setflags(write=False)
        object.__setattr__(self, "scales", a)

    @classmethod
    def default(cls) -> "Genome":
        """Every section at scale 1 (the seed's Figure 1 body)."""
        return cls(np.ones((len(parts.SECTIONS), 3)))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Genome) and bool(np.array_equal(self.scales, other.scales))

    def __hash__(self) -> int:
        return hash(self.scales.tobytes())

    def section(self, name: str) -> np.ndarray:
        """The (x, y, z) scales of one section."""
        return self.scales[_S[name]]

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": FORMAT_VERSION,
            "axes": ["x", "y", "z"],
            "sections": {sec: [float(v) for v in self.scales[i]] for i, sec in enumerate(parts.SECTIONS)},
        }

    @classmethod
    def from_dict(cls, d: Any) -> "Genome":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise GenomeError(f"not a genome file (expected format '{FORMAT}')")
        if d.get("version") != FORMAT_VERSION:
            raise GenomeError(f"unsupported genome version {d.get('version')!r} (this build reads {FORMAT_VERSION})")
        secs = d.get("sections")
        if not isinstance(secs, dict):
            raise GenomeError("genome has no 'sections' table")
        missing = [s for s in parts.SECTIONS if s not in secs]
        extra = sorted(set(secs) - set(parts.SECTIONS))
        if missing or extra:
            raise GenomeError(f"genome sections wrong: missing {missing}, unknown {extra}")
        rows = []
        for s in parts.SECTIONS:
            v = secs[s]
            if (not isinstance(v, list) or len(v) != 3
                    or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
                raise GenomeError(f"section '{s}' must be a list of 3 numbers, got {v!r}")
            try:
                rows.append([float(x) for x in v])
            except OverflowError:
                raise GenomeError(f"section '{s}' has a number too large for a float") from None
        return cls(np.array(rows))

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    @classmethod
    def from_json(cls, text: str) -> "Genome":
        try:
            d = json.loads(text)
        except json.JSONDecodeError as e:
            raise GenomeError(f"genome is not valid JSON: {e.msg} at line {e.lineno}") from None
        return cls.from_dict(d)

    def save(self, path: str | Path) -> None:
        Path(path).write_text(self.to_json() + "\n")

    @classmethod
    def load(cls, path: str | Path) -> "Genome":
        try:
            text = Path(path).read_text()
        except OSError as e:
            raise GenomeError(f"cannot read genome file {path}: {e.strerror}") from None
        except UnicodeDecodeError:
            raise GenomeError(f"cannot read genome file {path}: not UTF-8 text") from None
        return cls.from_json(text)


# --------------------------------------------------------------------------- checks

def violations(genome: Genome) -> list[str]:
    """Names of every violated constraint ('bounds' first if any scale is out of [1/9, 3])."""
    s = genome.scales
    out = []
    if np.any(s < parts.SCALE_MIN - 1e-12) or np.any(s > parts.SCALE_MAX + 1e-12):
        out.append("bounds")
    if np.any(s <= 0):  # no capsule to measure: the geometric constraints cannot be checked
        return out
    caps = geometry.capsules(s)
    if abs(geometry.leg_height(caps, "front") - geometry.leg_height(caps, "back")) > _TOL:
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


def _torso_holds_legs(caps: dict[str, geometry.Capsule]) -> bool:
    t = caps["torso"]
    rf, rb = caps["front_upper_leg"].r, caps["back_upper_leg"].r
    wide = t.r + 1e-9 >= max(rf, rb, caps["front_lower_leg"].r, caps["back_lower_leg"].r) + parts.CLEARANCE / 2
    long = 2 * t.h + 1e-9 >= rf + rb + parts.CLEARANCE
    lowest = min(geometry.leg_height(caps, "front"), geometry.leg_height(caps, "back"))
    off_floor = lowest - t.r + 1e-9 >= parts.CLEARANCE
    return wide and long and off_floor


def is_valid(genome: Genome) -> bool:
    return not violations(genome)


def validate(genome: Genome) -> Genome:
    """Return the genome if valid, else raise GenomeError naming every broken constraint."""
    bad = violations(genome)
    if bad:
        raise GenomeError("invalid genome, violates: " + ", ".join(bad))
    return genome


# --------------------------------------------------------------------------- repair

def _scale_radius(row: np.ndarray, factor: float) -> None:
    """Scale a capsule's radius by `factor` through its x and z scales, in place, within bounds."""
    target = row[0] * row[2] * factor**2  # r ~ sqrt(sx * sz)
    row[0] = np.clip(row[0] * factor, parts.SCALE_MIN, parts.SCALE_MAX)
    row[2] = np.clip(target / row[0], parts.SCALE_MIN, parts.SCALE_MAX)
    row[0] = np.clip(target / row[2], parts.SCALE_MIN, parts.SCALE_MAX)


def _set_leg_length(s: np.ndarray, pair: str, length: float) -> None:
    """Give a leg pair the total cylinder length `length` (m), keeping the upper:lower ratio."""
    iu, il = _S[f"{pair}_upper_leg"], _S[f"{pair}_lower_leg"]
    hu, hl = parts.DEFAULT_HALF_LENGTH[f"{pair}_upper_leg"], parts.DEFAULT_HALF_LENGTH[f"{pair}_lower_leg"]
    cur = 2 * (hu * s[iu, 1] + hl * s[il, 1])
    f = length / cur
    s[iu, 1] = np.clip(s[iu, 1] * f, parts.SCALE_MIN, parts.SCALE_MAX)
    s[il, 1] = np.clip((length / 2 - hu * s[iu, 1]) / hl, parts.SCALE_MIN, parts.SCALE_MAX)
    s[iu, 1] = np.clip((length / 2 - hl * s[il, 1]) / hu, parts.SCALE_MIN, parts.SCALE_MAX)


def repair(genome: Genome) -> Genome:
    """Map any genome to a valid one, deterministically, changing as little as it can.

    Steps, in order (each keeps what the earlier ones fixed):
    1. clip every scale into [1/9, 3];
    2. upper and lower leg of a pair take the geometric mean of their x and of their z scales;
    3. grow the torso's radius (x, z) and length (y) until it holds the legs;
    4. shrink head, neck and tail radii (x, z) to at most the torso's;
    5. set both leg pairs' lengths (y) so they hold the torso at the same height, the
       mean of their two heights, raised if needed to keep the torso off the floor.
    """
    s = np.clip(np.array(genome.scales, dtype=np.float64), parts.SCALE_MIN, parts.SCALE_MAX)
    for pair in ("front", "back"):
        iu, il = _S[f"{pair}_upper_leg"], _S[f"{pair}_lower_leg"]
        for ax in (0, 2):
            g = math.sqrt(s[iu, ax] * s[il, ax])
            s[iu, ax] = s[il, ax] = g

    caps = geometry.capsules(s)
    it = _S["torso"]
    r_need = max(caps["front_upper_leg"].r, caps["back_upper_leg"].r) + parts.CLEARANCE / 2 + 1e-9
    if caps["torso"].r < r_need:
        _scale_radius(s[it], r_need / caps["torso"].r)
    h_need = (caps["front_upper_leg"].r + caps["back_upper_leg"].r + parts.CLEARANCE) / 2 + 1e-9
    if caps["torso"].h < h_need:
        s[it, 1] = min(parts.SCALE_MAX, h_need / parts.DEFAULT_HALF_LENGTH["torso"])

    caps = geometry.capsules(s)
    for part in ("head", "neck", "tail"):
        if caps[part].r > caps["torso"].r:
            _scale_radius(s[_S[part]], caps["torso"].r / caps[part].r * (1 - 1e-12))

    caps = geometry.capsules(s)
    rt = caps["torso"].r

    def offset(pair: str) -> float:  # height that is not cylinder length
        return caps[f"{pair}_lower_leg"].r + geometry.hip_drop(rt, caps[f"{pair}_upper_leg"].r)

    def length_range(pair: str) -> tuple[float, float]:
        h = parts.DEFAULT_HALF_LENGTH[f"{pair}_upper_leg"] + parts.DEFAULT_HALF_LENGTH[f"{pair}_lower_leg"]
        return 2 * h * parts.SCALE_MIN, 2 * h * parts.SCALE_MAX

    heights = [geometry.leg_height(caps, p) for p in ("front", "back")]
    target = max(sum(heights) / 2, rt + parts.CLEARANCE + 1e-6)
    lo = max(offset(p) + length_range(p)[0] for p in ("front", "back"))
    hi = min(offset(p) + length_range(p)[1] for p in ("front", "back"))
    target = float(np.clip(target, lo, hi))
    for pair in ("front", "back"):
        _set_leg_length(s, pair, target - offset(pair))
    return Genome(s)


# --------------------------------------------------------------------------- sampling

def mutate(scales: np.ndarray, rng: np.random.Generator, rate: float, sigma: float) -> np.ndarray:
    """Each scale, with probability `rate`, is multiplied by exp(sigma * N(0, 1)), then clipped.

    Log-normal steps treat shrinking and growing alike (x2 and x0.5 are equally likely),
    which suits scales that live on [1/9, 3].  Returns a new (8, 3) array; does not repair.
    """
    s = np.array(scales, dtype=np.float64)
    mask = rng.random(s.shape) < rate
    s = np.where(mask, s * np.exp(sigma * rng.standard_normal(s.shape)), s)
    return np.clip(s, parts.SCALE_MIN, parts.SCALE_MAX)


def sample_mutated_default(rng: np.random.Generator, rate: float = 1.0, sigma: float = 0.35) -> Genome:
    """A mutation of the default body (every scale mutated by default), repaired to validity."""
    return repair(Genome(mutate(np.ones((len(parts.SECTIONS), 3)), rng, rate, sigma)))
