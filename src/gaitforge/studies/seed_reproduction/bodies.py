"""Body proportions the claims measure: one genome's (``BodyFacts``), means over a population's last
generations."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...body.plans import quadruped
from ...body.genome import Genome
from .runs import Run


@dataclass
class BodyFacts:
    """Proportions of one genome (m unless a ratio)."""

    front_r: float
    back_r: float
    front_len: float  #: 2 (h_upper + h_lower): hip to foot, sphere centre to sphere centre
    back_len: float
    tail_r: float  #: relative to the default tail: sqrt(sx sz)
    tail_len: float  #: relative to the default tail: sy
    torso_height: float
    mass: float

    @property
    def radius_ratio(self) -> float:
        """Front leg radius / back leg radius."""
        return self.front_r / self.back_r

    @property
    def length_ratio(self) -> float:
        return self.front_len / self.back_len

    @classmethod
    def of(cls, g: Genome) -> BodyFacts:
        caps = quadruped.capsules(g.scales)
        tail = g.section("tail")
        mass = sum(caps[sec].volume for sec in quadruped.PART_SECTION.values()) * quadruped.DENSITY
        return cls(caps["front_upper_leg"].r, caps["back_upper_leg"].r,
                   2.0 * (caps["front_upper_leg"].h + caps["front_lower_leg"].h),
                   2.0 * (caps["back_upper_leg"].h + caps["back_lower_leg"].h),
                   math.sqrt(float(tail[0]) * float(tail[2])), float(tail[1]),
                   quadruped.placement(g.scales).torso_height, mass)

    @classmethod
    def mean(cls, facts: list[BodyFacts]) -> MeanFacts:
        return MeanFacts(facts)


class MeanFacts:
    """Means of BodyFacts fields (and of the per-body ratios) over many bodies."""

    def __init__(self, facts: list[BodyFacts]):
        self.n = len(facts)

        def m(f):
            return float(np.mean([f(x) for x in facts])) if facts else float("nan")

        self.front_r, self.back_r = m(lambda x: x.front_r), m(lambda x: x.back_r)
        self.front_len, self.back_len = m(lambda x: x.front_len), m(lambda x: x.back_len)
        self.tail_r, self.tail_len = m(lambda x: x.tail_r), m(lambda x: x.tail_len)
        self.torso_height, self.mass = m(lambda x: x.torso_height), m(lambda x: x.mass)
        self.radius_ratio, self.length_ratio = m(lambda x: x.radius_ratio), m(lambda x: x.length_ratio)


def population_facts(run: Run) -> MeanFacts | None:
    gens = set(run.last_generations())
    facts = [BodyFacts.of(r["_genome"]) for r in run.data.population if r["generation"] in gens]
    return MeanFacts(facts) if facts else None
