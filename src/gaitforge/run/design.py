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


#: How the drawn bodies are drawn (``DrawnBodiesConfig.distribution``).
DISTRIBUTIONS = ("random", "around")


@dataclass
class DrawnBodiesConfig:
    """Bodies drawn afresh every generation and trained beside the search's population (run config section
    ``drawn_bodies``): the shared policy then meets bodies the search did not breed.  They play in the same round
    and PPO update; the search never sees their fitness; the curriculum and exams count their episodes."""

    count: int = 0  #: bodies drawn per generation (0: off, every body is the search's)
    #: 'random': what ``gaitforge body --random`` draws (every scale of the plan's default body times
    #: exp(sigma N(0, 1)), repaired); 'around': each a mutation (every scale, sigma) of a population member, in turn
    distribution: str = "random"
    sigma: float = 0.35  #: the log-normal step of every scale

    def validate(self, key: str) -> None:
        from ..config import need

        need(isinstance(self.count, int) and not isinstance(self.count, bool) and self.count >= 0, f"{key}.count",
             self.count, "must be a whole number >= 0 (0: off)")
        need(self.distribution in DISTRIBUTIONS, f"{key}.distribution", self.distribution,
             f"must be one of {list(DISTRIBUTIONS)}")
        need(isinstance(self.sigma, (int, float)) and 0 < self.sigma <= 2, f"{key}.sigma", self.sigma,
             "must be in (0, 2]")


def draw_bodies(cfg: DrawnBodiesConfig, plan: BodyPlan, population: list[Genome], seed: int,
                generation: int) -> list[Genome]:
    """Generation ``generation``'s drawn bodies: ``cfg.count`` valid genomes of ``plan``, from a generator of
    (seed, generation) alone, so a resumed run draws the same ones."""
    from ..body.genome import mutate

    if cfg.count == 0:
        return []
    rng = np.random.default_rng(np.random.SeedSequence([seed, generation, 0x64726177]))  # 'draw'
    if cfg.distribution == "random":
        return [sample_mutated_default(rng, 1.0, cfg.sigma, plan) for _ in range(cfg.count)]
    return [repair(Genome(mutate(population[k % len(population)].scales, rng, 1.0, cfg.sigma, plan), plan))
            for k in range(cfg.count)]
