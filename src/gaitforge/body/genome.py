"""The genome: a body plan's sections x 3 scales, its bounds and constraints, repair, sampling, JSON.

A genome is a (len(plan.sections), 3) float array, rows in the plan's section order, columns the
section's (x, y, z) scales (y = the capsule's long axis), each within the plan's ``scale_bounds``.
The quadruped's (``body/plans/quadruped.py``) is (8, 3) in [1/9, 3]; its left and right legs
share their section, so they stay mirrored.

A genome that breaks a bound or one of its plan's named constraints is repaired or rejected,
never simulated.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..mutation import mutate as lognormal_mutate
from .plan import BodyPlan, get_plan

FORMAT = "gaitforge.genome"
FORMAT_VERSION = 1
#: The plan of a genome file that names none (every genome before plans had names).
DEFAULT_PLAN = "quadruped"


class GenomeError(ValueError):
    """A genome that cannot be read, or that breaks named constraints."""


@dataclass(frozen=True, eq=False)
class Genome:
    """Immutable (sections, 3) array of scales of a plan (default: the quadruped); ``Genome(array, plan)``."""

    scales: np.ndarray
    plan: BodyPlan = field(default=None, compare=False, repr=False)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        plan = self.plan if self.plan is not None else get_plan(DEFAULT_PLAN)
        object.__setattr__(self, "plan", plan)
        a = np.array(self.scales, dtype=np.float64)
        if a.shape != plan.genome_shape:
            raise GenomeError(f"genome must be {len(plan.sections)}x3 scales, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise GenomeError("genome has a non-finite scale")
        a.setflags(write=False)
        object.__setattr__(self, "scales", a)

    @classmethod
    def default(cls, plan: BodyPlan | None = None) -> "Genome":
        """Every section at scale 1 (the quadruped's: the seed's Figure 1 body)."""
        plan = plan if plan is not None else get_plan(DEFAULT_PLAN)
        return cls(np.ones(plan.genome_shape), plan)

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Genome) and other.plan is self.plan
                and bool(np.array_equal(self.scales, other.scales)))

    def __hash__(self) -> int:
        return hash(self.scales.tobytes())

    def section(self, name: str) -> np.ndarray:
        """The (x, y, z) scales of one section."""
        return self.scales[self.plan.section_index[name]]

    def to_dict(self) -> dict[str, Any]:
        """Plain values; ``plan`` only for a plan other than the quadruped (whose files predate the key),
        ``tapered`` only for a tapered plan's genome (``BodyPlan.variant``)."""
        d: dict[str, Any] = {"format": FORMAT, "version": FORMAT_VERSION}
        if self.plan.name != DEFAULT_PLAN:
            d["plan"] = self.plan.name
        if self.plan.tapered:
            d["tapered"] = True
        d["axes"] = ["x", "y", "z"]
        d["sections"] = {sec: [float(v) for v in self.scales[i]] for i, sec in enumerate(self.plan.sections)}
        return d

    @classmethod
    def from_dict(cls, d: Any) -> "Genome":
        if not isinstance(d, dict) or d.get("format") != FORMAT:
            raise GenomeError(f"not a genome file (expected format '{FORMAT}')")
        if d.get("version") != FORMAT_VERSION:
            raise GenomeError(f"unsupported genome version {d.get('version')!r} (this build reads {FORMAT_VERSION})")
        name = d.get("plan", DEFAULT_PLAN)
        try:
            plan = get_plan(name) if isinstance(name, str) else None
        except KeyError as e:
            raise GenomeError(f"genome of body plan {name!r}: {e.args[0]}") from None
        if plan is None:
            raise GenomeError(f"genome 'plan' must be a plan's name, got {name!r}")
        tapered = d.get("tapered", False)
        if not isinstance(tapered, bool):
            raise GenomeError(f"genome 'tapered' must be true or false, got {tapered!r}")
        try:
            plan = plan.variant(tapered)
        except ValueError as e:
            raise GenomeError(str(e)) from None
        secs = d.get("sections")
        if not isinstance(secs, dict):
            raise GenomeError("genome has no 'sections' table")
        missing = [s for s in plan.sections if s not in secs]
        extra = sorted(set(secs) - set(plan.sections))
        if missing or extra:
            raise GenomeError(f"genome sections wrong: missing {missing}, unknown {extra}")
        rows = []
        for s in plan.sections:
            v = secs[s]
            if (not isinstance(v, list) or len(v) != 3
                    or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
                raise GenomeError(f"section '{s}' must be a list of 3 numbers, got {v!r}")
            try:
                rows.append([float(x) for x in v])
            except OverflowError:
                raise GenomeError(f"section '{s}' has a number too large for a float") from None
        return cls(np.array(rows), plan)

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
    """Names of every violated constraint ('bounds' first if a scale is outside its plan's bounds)."""
    s, plan = genome.scales, genome.plan
    low, high = plan.scale_bounds
    out = []
    if np.any(s < low - 1e-12) or np.any(s > high + 1e-12):
        out.append("bounds")
    if np.any(s <= 0):  # no capsule to measure: the geometric constraints cannot be checked
        return out
    return out + plan.violations(s)


def is_valid(genome: Genome) -> bool:
    return not violations(genome)


def validate(genome: Genome) -> Genome:
    """Return the genome if valid, else raise GenomeError naming every broken constraint."""
    bad = violations(genome)
    if bad:
        raise GenomeError("invalid genome, violates: " + ", ".join(bad))
    return genome


def as_plan(genome: Genome, plan: BodyPlan) -> Genome:
    """The genome's scales as a genome of ``plan`` when that is its own plan, tapered or not (a genome file
    read into a run whose ``body.tapered`` differs); otherwise the genome itself (callers check the plan)."""
    if genome.plan is not plan and genome.plan.variant(False) is plan.variant(False):
        return Genome(genome.scales, plan)
    return genome


def repair(genome: Genome) -> Genome:
    """A valid genome of the same plan, as near as its plan's ``repair`` makes it (deterministic)."""
    return Genome(genome.plan.repair(genome.scales), genome.plan)


# --------------------------------------------------------------------------- sampling

def mutate(scales: np.ndarray, rng: np.random.Generator, rate: float, sigma: float,
           plan: BodyPlan | None = None) -> np.ndarray:
    """Each scale, with probability `rate`, is multiplied by exp(sigma * N(0, 1)), then clipped to the plan's bounds
    (``gaitforge.mutation.mutate`` within ``plan.scale_bounds``).  Returns a new array of the same shape; does not
    repair."""
    low, high = (plan if plan is not None else get_plan(DEFAULT_PLAN)).scale_bounds
    return lognormal_mutate(scales, rng, rate, sigma, low, high)


def sample_mutated_default(rng: np.random.Generator, rate: float = 1.0, sigma: float = 0.35,
                           plan: BodyPlan | None = None) -> Genome:
    """A mutation of the plan's default body (every scale mutated by default), repaired to validity."""
    plan = plan if plan is not None else get_plan(DEFAULT_PLAN)
    return repair(Genome(mutate(np.ones(plan.genome_shape), rng, rate, sigma, plan), plan))
