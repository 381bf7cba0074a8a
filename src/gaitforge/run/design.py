"""The body search as the trainer runs it: a body plan's genome functions composed with an ``evolve`` search.

evolve sees arrays of the plan's genome shape within its bounds ((8, 3) in [1/9, 3] for the quadruped);
this module tells it how to repair one (``body.genome.repair``) and how to draw the first population
(``sample_mutated_default``), and turns its candidates back into genomes of the plan.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..body.genome import Genome, repair, sample_mutated_default
from ..body.plan import BodyPlan
from ..evolve import search
from ..evolve.base import Problem, Search
from ..evolve.search import SearchConfig


def genome_problem(plan: BodyPlan) -> Problem:
    """The search problem of a plan's genomes: its default body, bounds, repair and initial sampler."""
    def repair_scales(x: np.ndarray) -> np.ndarray:
        return repair(Genome(x, plan)).scales

    def sample(rng: np.random.Generator, rate: float, sigma: float) -> np.ndarray:
        return sample_mutated_default(rng, rate, sigma, plan).scales

    low, high = plan.scale_bounds
    return Problem(center=Genome.default(plan).scales, low=low, high=high, repair=repair_scales, sample=sample)


def start_search(cfg: SearchConfig, population: int, seed: int, plan: BodyPlan) -> Search:
    return search.start(cfg, genome_problem(plan), population, seed)


def restore_search(cfg: SearchConfig, population: int, state: dict[str, Any], plan: BodyPlan) -> Search:
    return search.restore(cfg, genome_problem(plan), population, state)


@dataclass(frozen=True)
class Individual:
    """A candidate as the trainer records it: id, parents' ids, elite flag, and its genome."""

    id: int
    genome: Genome
    parents: tuple[int, ...] = ()
    elite: bool = False


def individuals(s: Search, plan: BodyPlan) -> list[Individual]:
    """The search's current population (``ask``) as genomes of ``plan``."""
    return [Individual(c.id, Genome(c.x, plan), c.parents, c.elite) for c in s.ask()]
