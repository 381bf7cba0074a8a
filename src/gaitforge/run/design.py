"""The body search as the trainer runs it: body's genome functions composed with an ``evolve`` search.

evolve sees (8, 3) arrays of scales in [1/9, 3]; this module tells it how to repair one
(``body.genome.repair``) and how to draw the first population (``sample_mutated_default``),
and turns its candidates back into genomes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..body import parts
from ..body.genome import Genome, repair, sample_mutated_default
from ..evolve import search
from ..evolve.base import Problem, Search
from ..evolve.search import SearchConfig


def _repair(x: np.ndarray) -> np.ndarray:
    return repair(Genome(x)).scales


def _sample(rng: np.random.Generator, rate: float, sigma: float) -> np.ndarray:
    return sample_mutated_default(rng, rate, sigma).scales


GENOME_PROBLEM = Problem(center=Genome.default().scales, low=parts.SCALE_MIN, high=parts.SCALE_MAX,
                         repair=_repair, sample=_sample)


def start_search(cfg: SearchConfig, population: int, seed: int) -> Search:
    return search.start(cfg, GENOME_PROBLEM, population, seed)


def restore_search(cfg: SearchConfig, population: int, state: dict[str, Any]) -> Search:
    return search.restore(cfg, GENOME_PROBLEM, population, state)


@dataclass(frozen=True)
class Individual:
    """A candidate as the trainer records it: id, parents' ids, elite flag, and its genome."""

    id: int
    genome: Genome
    parents: tuple[int, ...] = ()
    elite: bool = False


def individuals(s: Search) -> list[Individual]:
    """The search's current population (``ask``) as genomes."""
    return [Individual(c.id, Genome(c.x), c.parents, c.elite) for c in s.ask()]
