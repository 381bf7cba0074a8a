"""The seed's genetic algorithm behind ask/tell: tournament, uniform crossover, mutation, repair, elitism.

Fitness is **maximised** (it is an episode return).  The operators are pure functions
of (arrays, rng); ``GA`` holds the state: the current population, ids, parents.

Per generation, ``tell(fitness)`` breeds the next population:
- elitism: the fittest individual of the generation just scored (the previous elite,
  scored again under the newer policy, competes too) goes on unchanged, keeping its id;
- every other child: two parents, each the winner of a tournament of ``tournament_size``
  drawn without replacement; each attribute from parent B with probability
  ``crossover_p``, else from A; each attribute mutated with probability ``mutation_rate``
  (value * exp(sigma * N(0, 1)), clipped to the problem's bounds); then the problem's repair.
The first population: ``population`` draws of the problem's sampler (its center, mutated at
``init_mutation_rate``), or the center itself for every individual when ``mutate`` is off.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..config import need
from ..mutation import mutate
from .base import Candidate, Problem, Search, candidates_from_state, candidates_state, check_fitness, register, rng_for


@dataclass
class GAConfig:
    """The GA's settings (run config section ``search.ga``; ``ga:`` is the same section)."""

    tournament_size: int = 3  #: individuals drawn (without replacement) per tournament; the fittest is a parent
    crossover_p: float = 0.5  #: per attribute: take parent B's value with this probability
    mutation_rate: float = 0.1  #: per attribute mutation probability
    mutation_sigma: float = 0.35  #: log-normal step: value * exp(sigma * N(0, 1))
    init_mutation_rate: float = 1.0  #: per attribute, for the first generation's mutations of the default body
    mutate: bool = True  #: False: no mutation at all and every body the default (seed model 4)
    elitism: bool = True  #: the fittest of each generation goes on unchanged and is scored again

    def validate(self, key: str, population: int) -> None:
        need(1 <= self.tournament_size <= population, f"{key}.tournament_size", self.tournament_size,
             f"must be in [1, population={population}]")
        for k in ("crossover_p", "mutation_rate", "init_mutation_rate"):
            need(0 <= getattr(self, k) <= 1, f"{key}.{k}", getattr(self, k), "is a probability, must be in [0, 1]")
        need(self.mutation_sigma >= 0, f"{key}.mutation_sigma", self.mutation_sigma, "must be >= 0")


def tournament(fitness: np.ndarray, k: int, rng: np.random.Generator) -> int:
    """Index of the fittest of k individuals drawn without replacement (ties: lowest index)."""
    idx = rng.choice(len(fitness), size=k, replace=False)
    return int(idx[np.argmax(fitness[idx])])


def uniform_crossover(a: np.ndarray, b: np.ndarray, p: float, rng: np.random.Generator) -> np.ndarray:
    """Child whose every attribute comes from b with probability p, else from a."""
    mask = rng.random(a.shape) < p
    return np.where(mask, b, a)


@register
class GA(Search):
    """State of the GA; ``ask`` gives the population to score, ``tell`` takes its fitness."""

    name = "ga"
    config = GAConfig

    def __init__(self, cfg: GAConfig, problem: Problem, size: int, rng: np.random.Generator, generation: int = 0,
                 population: list[Candidate] | None = None, next_id: int = 0):
        self.cfg, self.problem, self.size, self.rng = cfg, problem, size, rng
        self.generation, self.population, self.next_id = generation, population or [], next_id

    @classmethod
    def start(cls, cfg: GAConfig, problem: Problem, population: int, seed: int) -> "GA":
        ga = cls(cfg, problem, population, rng_for(seed))
        for _ in range(population):
            x = (problem.sample(ga.rng, cfg.init_mutation_rate, cfg.mutation_sigma) if cfg.mutate
                 else np.array(problem.center, dtype=np.float64))
            ga.population.append(Candidate(ga._new_id(), x))
        return ga

    def _new_id(self) -> int:
        self.next_id += 1
        return self.next_id - 1

    def tell(self, fitness: np.ndarray, speed: np.ndarray | None = None) -> list[Candidate]:
        """Breed the next generation from this one's fitness (P,); returns the new population."""
        f = check_fitness(fitness, len(self.population))
        c, pb = self.cfg, self.problem
        nxt: list[Candidate] = []
        if c.elitism:
            best = self.population[int(np.argmax(f))]
            nxt.append(Candidate(best.id, best.x, best.parents, elite=True))
        rate = c.mutation_rate if c.mutate else 0.0
        while len(nxt) < self.size:
            ia, ib = tournament(f, c.tournament_size, self.rng), tournament(f, c.tournament_size, self.rng)
            a, b = self.population[ia], self.population[ib]
            child = uniform_crossover(a.x, b.x, c.crossover_p, self.rng)
            child = mutate(child, self.rng, rate, c.mutation_sigma, pb.low, pb.high)
            nxt.append(Candidate(self._new_id(), pb.repair(child), (a.id, b.id)))
        self.population = nxt
        self.generation += 1
        return nxt

    # ------------------------------------------------------------------ persistence
    def state(self) -> dict[str, Any]:
        return {"generation": self.generation, "next_id": self.next_id, "rng": self.rng.bit_generator.state,
                "population": candidates_state(self.population)}

    @classmethod
    def from_state(cls, cfg: GAConfig, problem: Problem, population: int, st: dict[str, Any]) -> "GA":
        rng = np.random.default_rng()
        rng.bit_generator.state = st["rng"]
        return cls(cfg, problem, population, rng, int(st["generation"]), candidates_from_state(st["population"]),
                   int(st["next_id"]))
