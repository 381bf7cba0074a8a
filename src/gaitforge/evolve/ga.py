"""The seed's genetic algorithm behind ask/tell: tournament, uniform crossover, mutation, repair, elitism.

Fitness is **maximised** (it is an episode return).  The operators are pure functions
of (arrays, rng); ``GA`` holds the state: the current population, ids, parents.

Per generation, ``tell(fitness)`` breeds the next population:
- elitism: the fittest individual of the generation just scored (the previous elite,
  scored again under the newer policy, competes too) goes on unchanged, keeping its id;
- every other child: two parents, each the winner of a tournament of ``tournament_size``
  drawn without replacement; each of the 24 attributes from parent B with probability
  ``crossover_p``, else from A; each attribute mutated with probability ``mutation_rate``
  (value * exp(sigma * N(0, 1)), clipped to [1/9, 3]); then repaired to validity.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..body.genome import Genome, mutate, repair, sample_mutated_default


@dataclass(frozen=True)
class GAParams:
    population: int = 10
    tournament_size: int = 3
    crossover_p: float = 0.5
    mutation_rate: float = 0.1
    mutation_sigma: float = 0.35
    init_mutation_rate: float = 1.0
    mutate: bool = True  #: False: every body the default and no mutation (seed model 4)
    elitism: bool = True


def tournament(fitness: np.ndarray, k: int, rng: np.random.Generator) -> int:
    """Index of the fittest of k individuals drawn without replacement (ties: lowest index)."""
    idx = rng.choice(len(fitness), size=k, replace=False)
    return int(idx[np.argmax(fitness[idx])])


def uniform_crossover(a: np.ndarray, b: np.ndarray, p: float, rng: np.random.Generator) -> np.ndarray:
    """Child whose every attribute comes from b with probability p, else from a."""
    mask = rng.random(a.shape) < p
    return np.where(mask, b, a)


@dataclass
class Individual:
    id: int
    genome: Genome
    parents: tuple[int, ...] = ()
    elite: bool = False


@dataclass
class GA:
    """State of the GA; ``ask`` gives the population to score, ``tell`` takes its fitness."""

    params: GAParams
    rng: np.random.Generator
    generation: int = 0
    population: list[Individual] = field(default_factory=list)
    next_id: int = 0

    @classmethod
    def start(cls, params: GAParams, seed: int) -> "GA":
        ga = cls(params, np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(7,))))
        for _ in range(params.population):
            g = (sample_mutated_default(ga.rng, params.init_mutation_rate, params.mutation_sigma)
                 if params.mutate else Genome.default())
            ga.population.append(Individual(ga._new_id(), g))
        return ga

    def _new_id(self) -> int:
        self.next_id += 1
        return self.next_id - 1

    def ask(self) -> list[Individual]:
        return list(self.population)

    def tell(self, fitness: np.ndarray) -> list[Individual]:
        """Breed the next generation from this one's fitness (P,); returns the new population."""
        f = np.asarray(fitness, dtype=np.float64)
        p = self.params
        if f.shape != (len(self.population),) or not np.all(np.isfinite(f)):
            raise ValueError(f"fitness must be {len(self.population)} finite numbers")
        nxt: list[Individual] = []
        if p.elitism:
            best = self.population[int(np.argmax(f))]
            nxt.append(Individual(best.id, best.genome, best.parents, elite=True))
        rate = p.mutation_rate if p.mutate else 0.0
        while len(nxt) < p.population:
            ia, ib = tournament(f, p.tournament_size, self.rng), tournament(f, p.tournament_size, self.rng)
            a, b = self.population[ia], self.population[ib]
            child = uniform_crossover(a.genome.scales, b.genome.scales, p.crossover_p, self.rng)
            child = mutate(child, self.rng, rate, p.mutation_sigma)
            nxt.append(Individual(self._new_id(), repair(Genome(child)), (a.id, b.id)))
        self.population = nxt
        self.generation += 1
        return nxt

    # ------------------------------------------------------------------ persistence
    def state(self) -> dict[str, Any]:
        return {
            "generation": self.generation, "next_id": self.next_id,
            "rng": self.rng.bit_generator.state,
            "population": [{"id": i.id, "genome": i.genome.scales.tolist(), "parents": list(i.parents),
                            "elite": i.elite} for i in self.population],
        }

    @classmethod
    def from_state(cls, params: GAParams, st: dict[str, Any]) -> "GA":
        rng = np.random.default_rng()
        rng.bit_generator.state = st["rng"]
        pop = [Individual(int(x["id"]), Genome(np.array(x["genome"])), tuple(x["parents"]), bool(x["elite"]))
               for x in st["population"]]
        return cls(params, rng, int(st["generation"]), pop, int(st["next_id"]))
