"""MAP-Elites (pyribs) behind ask/tell: a grid of two descriptors, the fittest design of each cell kept
(``--set search.algorithm=map_elites``, ``--preset map``; docs/MAP.md).

Where the GA and CMA-ES look for one best design, MAP-Elites keeps many: the design space is cut into
cells by two named features of a design (``Problem.descriptors``, computed by the caller, e.g. leg length
over torso length and total mass), and each cell holds the fittest design seen in it (its *elite*).  Every
generation's population is bred from elites drawn at random from the whole grid, so the search spreads
over the grid instead of converging on one design.

The pieces are pyribs' own (``ribs``): a ``GridArchive`` of ``cells`` (default 10 x 10) over the descriptor
``ranges`` (default: each descriptor's span from the problem's bounds, ``Descriptor.span``; a value outside
goes to the edge cell), ``emitters`` iso-line (``IsoLineEmitter``: elite + iso_sigma N(0, I) + line_sigma
N(0, 1) (other elite - elite), Vassiliades & Mouret 2018) or Gaussian emitters, and a ``Scheduler``.

As in ``cmaes``, the search space is y = log(x), entry by entry, within [log(low), log(high)]: a step
multiplies a scale, so halving and doubling are alike.  The first population is ``population`` draws of
the problem's sampler (the default design, every entry mutated with step ``init_sigma``), the GA's first
generation at its defaults.  Each sample y is repaired into the design that is scored, x = repair(exp(y));
the archive keeps the sample y as its solution (the genotype the emitters vary) and the repaired design x,
the candidate's id and the descriptors of x beside it (extra fields ``design``, ``id``).

The objective is the fitness told (``objective: fitness``, the GA's), **maximised**, or each body's speed towards
the goal in its round (``objective: speed``, ``tell(fitness, speed=...)``: the trainer's ``RoundStats.speed``, an
episode that fell counted over its whole time limit, so a lunge does not pay).  Note that an elite keeps the
objective it had under the policy of its generation: ``gaitforge map`` judges every elite again under the
final policy.

The whole ``ribs.schedulers.Scheduler`` (archive, emitters, their generators, seeded from the run's seed) is
pickled into ``state()``, so a resumed run draws what an uninterrupted one does; ``state()['cells']`` is
the archive again as plain values for readers that do not load ribs (``gaitforge map``, ``eval --body map:I,J``).
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..config import ConfigError, need
from .base import Candidate, Problem, Search, candidates_from_state, candidates_state, check_fitness, register, rng_for

#: The descriptors a run may name (``search.map_elites.descriptors``): what each is.  The caller computes them
#: (``run/body_search.py`` from the body plan; a test checks that it offers exactly these).
DESCRIPTORS: dict[str, str] = {
    "leg_torso_length": "log2 of the mean leg length (tip to tip of its parts) over the torso's (the root part's) "
                        "length",
    "mass": "log10 of the body's total mass in kg (the built MjModel's body_mass, at the plan's density)",
    "front_back_cross_section": "log2 of the front legs' mean cross-section area over the back legs' (0 when "
                                "front and back are the same legs)",
    "height_length": "log2 of the torso's standing height over the body's length nose to tail, at rest",
    "com_height": "log2 of the height (m) of the body's centre of mass at rest, standing on the floor",
}
EMITTERS = ("iso_line", "gaussian")
OBJECTIVES = ("fitness", "speed")


@dataclass
class MapElitesConfig:
    """MAP-Elites' settings (run config section ``search.map_elites``)."""

    #: the two descriptors of the map's axes (first: rows I, second: columns J), names of ``DESCRIPTORS``
    descriptors: list = field(default_factory=lambda: ["leg_torso_length", "mass"])
    #: each descriptor's [low, high]; empty: each one's span over the plan's valid genomes (``Descriptor.span``)
    ranges: list = field(default_factory=list)
    cells: list = field(default_factory=lambda: [10, 10])  #: cells along each descriptor
    emitter: str = "iso_line"  #: 'iso_line' (elite + iso noise + a step along the line to another elite) or 'gaussian'
    emitters: int = 1  #: emitters, each breeding population / emitters designs a generation
    iso_sigma: float = 0.1  #: iso_line: per-entry log step (0.1: about the GA's mutation, 10 % of 24 entries at 0.35)
    line_sigma: float = 0.2  #: iso_line: step along the line between two elites
    sigma: float = 0.1  #: gaussian: per-entry log step
    init_sigma: float = 0.35  #: the first population: the default design, every entry mutated with this log step
    #: 'fitness' (the fitness the trainer tells, as the GA's) or 'speed' (m/s towards the goal in the round)
    objective: str = "fitness"

    def validate(self, key: str, population: int) -> None:
        d = self.descriptors
        need(isinstance(d, list) and len(d) == 2 and all(isinstance(x, str) for x in d), f"{key}.descriptors", d,
             "must name two descriptors (the map's two axes)")
        for name in d:
            if name not in DESCRIPTORS:
                raise ConfigError(f"{key}.descriptors={d!r}: unknown descriptor {name!r} "
                                  f"(known: {', '.join(DESCRIPTORS)})")
        need(d[0] != d[1], f"{key}.descriptors", d, "must name two different descriptors")
        r = self.ranges
        need(isinstance(r, list) and len(r) in (0, 2), f"{key}.ranges", r,
             "must be [] (from the plan's bounds) or one [low, high] per descriptor")
        for i, lh in enumerate(r):
            need(isinstance(lh, list) and len(lh) == 2
                 and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in lh),
                 f"{key}.ranges[{i}]", lh, "must be [low, high], two finite numbers")
            need(lh[0] < lh[1], f"{key}.ranges[{i}]", lh, "low must be < high")
        c = self.cells
        need(isinstance(c, list) and len(c) == 2
             and all(isinstance(v, int) and not isinstance(v, bool) for v in c), f"{key}.cells", c,
             "must be two whole numbers (cells along each descriptor)")
        need(c[0] * c[1] >= 1 and min(c) >= 1, f"{key}.cells", c, "a grid of 0 cells: each must be >= 1")
        need(self.emitter in EMITTERS, f"{key}.emitter", self.emitter, f"must be one of {list(EMITTERS)}")
        need(self.emitters >= 1 and population % self.emitters == 0, f"{key}.emitters", self.emitters,
             f"must be >= 1 and divide the population ({population})")
        for k in ("iso_sigma", "line_sigma", "sigma", "init_sigma"):
            need(getattr(self, k) >= 0, f"{key}.{k}", getattr(self, k), "must be >= 0")
        need(self.objective in OBJECTIVES, f"{key}.objective", self.objective, f"must be one of {list(OBJECTIVES)}")


def grid_ranges(cfg: MapElitesConfig, problem: Problem) -> list[tuple[float, float]]:
    """The map's [low, high] per descriptor: the config's, else each descriptor's span from the problem."""
    missing = [n for n in cfg.descriptors if n not in problem.descriptors]
    if missing:
        raise ValueError(f"the problem offers no descriptor {missing[0]!r} (it has: {', '.join(problem.descriptors)})")
    if cfg.ranges:
        return [(float(lo), float(hi)) for lo, hi in cfg.ranges]
    return [tuple(float(v) for v in problem.descriptors[n].span()) for n in cfg.descriptors]


def new_archive(cfg: MapElitesConfig, ranges: list[tuple[float, float]], n: int, seed: int) -> Any:
    """The map's pyribs ``GridArchive`` over designs of ``n`` numbers, keeping each elite's design and id."""
    from ribs.archives import GridArchive

    return GridArchive(solution_dim=n, dims=list(cfg.cells), ranges=ranges, seed=seed, dtype=np.float64,
                       extra_fields={"design": ((n,), np.float64), "id": ((), np.int64)})


def grid_doc(cfg: MapElitesConfig, ranges: list[tuple[float, float]], problem: Problem,
             objective: str) -> dict[str, Any]:
    """A map's axes as plain values: descriptor names, labels, ranges and cells, and what its cells keep."""
    return {"descriptors": list(cfg.descriptors), "ranges": [list(r) for r in ranges], "cells": list(cfg.cells),
            "objective": objective, "labels": [problem.descriptors[n].label for n in cfg.descriptors]}


def archive_cells(archive: Any, shape: tuple[int, ...]) -> list[dict[str, Any]]:
    """Every occupied cell of a ``new_archive``, by index: grid index (I, J), descriptors, objective, design, id."""
    data = archive.data()
    order = np.argsort(data["index"], kind="stable")
    grid = archive.int_to_grid_index(data["index"][order]) if len(order) else np.zeros((0, 2), int)
    return [{"index": [int(v) for v in grid[k]], "descriptors": [float(v) for v in data["measures"][i]],
             "objective": float(data["objective"][i]), "design": np.asarray(data["design"][i]).reshape(shape).tolist(),
             "id": int(data["id"][i])} for k, i in enumerate(order)]


@register
class MapElites(Search):
    name = "map_elites"
    config = MapElitesConfig

    def __init__(self, cfg: MapElitesConfig, problem: Problem, scheduler: Any, ranges: list[tuple[float, float]],
                 generation: int = 0, population: list[Candidate] | None = None,
                 measures: list[list[float]] | None = None, next_id: int = 0):
        self.cfg, self.problem, self.scheduler, self.ranges = cfg, problem, scheduler, ranges
        self.generation, self.population, self.next_id = generation, population or [], next_id
        self.measures = measures or []  #: the descriptors of each candidate of the population

    @property
    def archive(self) -> Any:
        return self.scheduler.archive

    @classmethod
    def start(cls, cfg: MapElitesConfig, problem: Problem, population: int, seed: int) -> "MapElites":
        from ribs.emitters import GaussianEmitter, IsoLineEmitter
        from ribs.schedulers import Scheduler

        ranges = grid_ranges(cfg, problem)
        rng = rng_for(seed)
        first = np.stack([np.log(problem.sample(rng, 1.0, cfg.init_sigma)).ravel() for _ in range(population)])
        n = first.shape[1]
        seeds = [int(s) for s in rng.integers(0, 2**63 - 1, size=1 + cfg.emitters)]
        archive = new_archive(cfg, ranges, n, seeds[0])
        bounds = [(math.log(problem.low), math.log(problem.high))] * n
        batch = population // cfg.emitters
        emitters = []
        for k, part in enumerate(np.array_split(first, cfg.emitters)):
            if cfg.emitter == "iso_line":
                emitters.append(IsoLineEmitter(archive, iso_sigma=cfg.iso_sigma, line_sigma=cfg.line_sigma,
                                               initial_solutions=part, bounds=bounds, batch_size=batch,
                                               seed=seeds[1 + k]))
            else:
                emitters.append(GaussianEmitter(archive, sigma=cfg.sigma, initial_solutions=part, bounds=bounds,
                                                batch_size=batch, seed=seeds[1 + k]))
        s = cls(cfg, problem, Scheduler(archive, emitters), ranges)
        s._sample()
        return s

    def _sample(self) -> None:
        """Ask the scheduler for the next population; repair each sample into the design to score."""
        pb, shape = self.problem, np.shape(self.problem.center)
        self.population, self.measures = [], []
        for y in self.scheduler.ask():
            x = pb.repair(np.clip(np.exp(np.asarray(y, dtype=np.float64)).reshape(shape), pb.low, pb.high))
            self.population.append(Candidate(self.next_id, x))
            self.measures.append([float(pb.descriptors[n].value(x)) for n in self.cfg.descriptors])
            self.next_id += 1

    def tell(self, fitness: np.ndarray, speed: np.ndarray | None = None) -> list[Candidate]:
        """Add the population to the archive (objective: its fitness, or ``speed`` with ``objective: speed``)."""
        f = check_fitness(fitness, len(self.population))
        if self.cfg.objective == "speed":
            if speed is None:
                raise ValueError("objective 'speed' needs each body's speed towards the goal (tell(..., speed=))")
            f = check_fitness(speed, len(self.population))
        self.scheduler.tell(f, np.asarray(self.measures, dtype=np.float64),
                            design=np.stack([c.x.ravel() for c in self.population]),
                            id=np.array([c.id for c in self.population], dtype=np.int64))
        self.generation += 1
        self._sample()
        return list(self.population)

    # ------------------------------------------------------------------ the archive as plain values
    def cells(self) -> list[dict[str, Any]]:
        """Every occupied cell, by index: its grid index (I, J), descriptors, objective, design and id."""
        return archive_cells(self.archive, np.shape(self.problem.center))

    def grid(self) -> dict[str, Any]:
        """The map's axes: descriptor names, their ranges and cells, and the objective."""
        return grid_doc(self.cfg, self.ranges, self.problem, self.cfg.objective)

    # ------------------------------------------------------------------ persistence
    def state(self) -> dict[str, Any]:
        return {"generation": self.generation, "next_id": self.next_id, "scheduler": pickle.dumps(self.scheduler),
                "ranges": [list(r) for r in self.ranges], "population": candidates_state(self.population),
                "measures": [list(m) for m in self.measures], "grid": self.grid(), "cells": self.cells()}

    @classmethod
    def from_state(cls, cfg: MapElitesConfig, problem: Problem, population: int, st: dict[str, Any]) -> "MapElites":
        if list(st["grid"]["descriptors"]) != list(cfg.descriptors) or list(st["grid"]["cells"]) != list(cfg.cells):
            raise ValueError(f"the saved map is {st['grid']['descriptors']} x {st['grid']['cells']}, the config asks "
                             f"for {cfg.descriptors} x {cfg.cells}")
        return cls(cfg, problem, pickle.loads(st["scheduler"]), [tuple(r) for r in st["ranges"]],
                   int(st["generation"]), candidates_from_state(st["population"]),
                   [list(m) for m in st["measures"]], int(st["next_id"]))
