"""What every search algorithm shares: the problem it is given, its candidates, and the registry.

A search sees bounded arrays only (it knows no bodies): the caller describes the problem
(``Problem``: bounds, a repair function, the default design and an initial sampler), asks for
candidates, scores them and tells the fitness back.  **Fitness is maximised.**

The protocol, the same for every algorithm (``Search``):

- ``start(cfg, problem, population, seed)`` -> a search whose first population is ready;
- ``ask()`` -> the current population (the same list until ``tell``; every ``x`` already
  repaired, so it is valid as given);
- ``tell(fitness)`` -> the next population, bred from the fitness (P,) of the current one;
- ``state()`` -> a plain dict (picklable) that ``from_state(cfg, problem, population, state)``
  turns back into the same search, so a resumed run draws the numbers an uninterrupted one does;
- ``generation``: how many times ``tell`` was called.

An algorithm is one module of this package that defines a ``Search`` subclass with ``name`` and
``config`` set and decorates it with ``@register``; ``search.py`` finds it by name.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, ClassVar, Mapping

import numpy as np


@dataclass(frozen=True)
class Descriptor:
    """A named feature of a design (MAP-Elites keeps the best design of each cell of two of them).

    The caller computes it (it may build the design: evolve sees arrays only)."""

    value: Callable[[np.ndarray], float]  #: a valid design -> the feature (a finite number)
    #: () -> (low, high): the default range of the map's axis, from the problem's bounds (may be slow: called once)
    span: Callable[[], tuple[float, float]]
    label: str = ""  #: the axis label, with its unit


@dataclass(frozen=True)
class Problem:
    """What is searched: arrays of ``center``'s shape within [low, high], scored by the caller."""

    center: np.ndarray  #: the default design: the GA's bodies without mutation, CMA-ES's first mean
    low: float  #: every entry's lower bound
    high: float  #: every entry's upper bound
    #: any array within the bounds -> a valid design (deterministic)
    repair: Callable[[np.ndarray], np.ndarray]
    #: the initial sampler, (rng, rate, sigma) -> a valid design: the center, each entry mutated with probability
    #: rate (log-normal step sigma), repaired
    sample: Callable[[np.random.Generator, float, float], np.ndarray]
    #: named features of a design, for searches that need them (MAP-Elites); the GA and CMA-ES never read them
    descriptors: Mapping[str, Descriptor] = field(default_factory=dict)


@dataclass
class Candidate:
    """One design of a population: its id (kept by an elite), parents' ids, the array."""

    id: int
    x: np.ndarray
    parents: tuple[int, ...] = ()
    elite: bool = False


def check_fitness(fitness: Any, n: int) -> np.ndarray:
    """fitness as an (n,) float64 array; ValueError unless it is n finite numbers."""
    f = np.asarray(fitness, dtype=np.float64)
    if f.shape != (n,) or not np.all(np.isfinite(f)):
        raise ValueError(f"fitness must be {n} finite numbers")
    return f


def candidates_state(pop: list[Candidate]) -> list[dict[str, Any]]:
    """A population as plain values (for ``state``)."""
    return [{"id": c.id, "genome": c.x.tolist(), "parents": list(c.parents), "elite": c.elite} for c in pop]


def candidates_from_state(rows: list[dict[str, Any]]) -> list[Candidate]:
    return [Candidate(int(r["id"]), np.array(r["genome"]), tuple(r["parents"]), bool(r["elite"])) for r in rows]


def rng_for(seed: int) -> np.random.Generator:
    """A search's own generator: the stream the seed's GA drew from (spawn key 7)."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(7,)))


class Search:
    """Base of the algorithms; see the module docstring for the protocol."""

    name: ClassVar[str]
    config: ClassVar[type]  #: the algorithm's config dataclass (a section of ``SearchConfig``)
    generation: int
    population: list[Candidate]

    @classmethod
    def start(cls, cfg: Any, problem: Problem, population: int, seed: int) -> "Search":
        raise NotImplementedError

    @classmethod
    def from_state(cls, cfg: Any, problem: Problem, population: int, state: dict[str, Any]) -> "Search":
        raise NotImplementedError

    def ask(self) -> list[Candidate]:
        return list(self.population)

    def tell(self, fitness: np.ndarray, speed: np.ndarray | None = None) -> list[Candidate]:
        """Score the population asked for (fitness (P,); ``speed``: each body's m/s towards the goal, for a
        search that can keep it instead) and ask for the next; returns the new population."""
        raise NotImplementedError

    def state(self) -> dict[str, Any]:
        raise NotImplementedError


ALGORITHMS: dict[str, type[Search]] = {}


def register(cls: type[Search]) -> type[Search]:
    """Class decorator: make an algorithm known by its ``name``."""
    ALGORITHMS[cls.name] = cls
    return cls
