"""CMA-ES (the ``cma`` library) behind ask/tell, in the log of the bounded design (``--set search.algorithm=cmaes``).

The search space is y = log(x), entry by entry, within [log(low), log(high)]: a step of sigma
multiplies a scale by exp(sigma), so halving and doubling are alike, as in the GA's mutation.
The distribution starts at y = log(center) (the default body) with step ``sigma0`` and
``population`` samples per generation.

Bounds and repair, and what is told back:
- the bounds are cma's own (``BoundTransform``): every sample cma hands out lies within them;
- each sample y is repaired: x = repair(exp(y)), the design that is scored;
- cma is told the sample y **as it handed it out** (not the repaired design), with the value
  ``-fitness(x) + repair_penalty * ||y - log(x)||^2`` (cma minimises; the penalty, the squared
  log-distance the repair moved the sample, pulls the distribution towards designs that need no
  repair, so it does not drift along directions the repair undoes).

The whole ``cma.CMAEvolutionStrategy`` is the state (pickled into ``state()``); its normal draws
come from a generator of our own (seeded like the GA's), never numpy's global one, so a resumed
run samples exactly what an uninterrupted one does.  cma's archives of the solutions it handed out
(``SolutionDict``: ``tell`` takes each sample's exact genotype from there) are keyed by
``hash(x.tobytes())``, which Python salts per process (``PYTHONHASHSEED``): unpickled in another
process their keys would match nothing and ``tell`` would take the samples for foreign ones: it
would recompute their genotypes from the phenotypes (the inverse bound transform: the last bit may
differ, and a genotype the transform folded back into the bounds comes back as another one) and
clip their steps, and the run would drift.  ``from_state`` re-keys them with this process's hash
(``_rekey``).
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..config import need
from .base import Candidate, Problem, Search, candidates_from_state, candidates_state, check_fitness, register, rng_for


@dataclass
class CMAESConfig:
    """CMA-ES's settings (run config section ``search.cmaes``)."""

    sigma0: float = 0.35  #: initial step size in log-scale units (0.35: the GA's mutation step)
    #: weight of the squared log-distance the repair moved a sample, added to its (negated) fitness
    repair_penalty: float = 10.0

    def validate(self, key: str, population: int) -> None:
        need(self.sigma0 > 0, f"{key}.sigma0", self.sigma0, "must be > 0")
        need(self.repair_penalty >= 0, f"{key}.repair_penalty", self.repair_penalty, "must be >= 0")


class _Normals:
    """cma's ``randn`` option: standard normals of a given shape from our own generator (pickles with it)."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def _rekey(es: Any) -> None:
    """Re-key, in place, every cma ``SolutionDict`` of ``es`` (its attributes and theirs) with this process's hash.

    A ``SolutionDict`` keeps each entry under ``key(x)`` (for an array, ``hash(x.tobytes())``) and the
    solution x itself in ``_unhashed_keys``; the key is computed again from x, order kept.
    """
    from cma.utilities.utils import SolutionDict

    seen: set[int] = set()
    for obj in (es, *vars(es).values()):
        for d in list(getattr(obj, "__dict__", {}).values()):
            if isinstance(d, SolutionDict) and id(d) not in seen:
                seen.add(id(d))
                new = {k: d.key(x) for k, x in d._unhashed_keys.items()}
                d.data = {new.get(k, k): v for k, v in d.data.items()}
                d.data_with_same_key = {new.get(k, k): v for k, v in d.data_with_same_key.items()}
                d._unhashed_keys = {new[k]: x for k, x in d._unhashed_keys.items()}


@register
class CMAES(Search):
    name = "cmaes"
    config = CMAESConfig

    def __init__(self, cfg: CMAESConfig, problem: Problem, es: Any, generation: int = 0,
                 population: list[Candidate] | None = None, asked: list[np.ndarray] | None = None, next_id: int = 0):
        self.cfg, self.problem, self.es = cfg, problem, es
        self.generation, self.population, self.asked, self.next_id = generation, population or [], asked or [], next_id

    @classmethod
    def start(cls, cfg: CMAESConfig, problem: Problem, population: int, seed: int) -> "CMAES":
        import cma

        y0 = np.log(np.asarray(problem.center, dtype=np.float64)).ravel()
        n = y0.size
        opts = {"popsize": population, "bounds": [[math.log(problem.low)] * n, [math.log(problem.high)] * n],
                "randn": _Normals(rng_for(seed)), "seed": float("nan"), "verbose": -9, "verb_disp": 0,
                "verb_log": 0}
        s = cls(cfg, problem, cma.CMAEvolutionStrategy(y0, cfg.sigma0, opts))
        s._sample()
        return s

    def _sample(self) -> None:
        """Ask cma for the next population; repair each sample into the design to score."""
        shape = np.shape(self.problem.center)
        self.asked = [np.array(y, dtype=np.float64) for y in self.es.ask()]
        self.population = []
        for y in self.asked:
            x = np.clip(np.exp(y).reshape(shape), self.problem.low, self.problem.high)
            self.population.append(Candidate(self.next_id, self.problem.repair(x)))
            self.next_id += 1

    def tell(self, fitness: np.ndarray, speed: np.ndarray | None = None) -> list[Candidate]:
        f = check_fitness(fitness, len(self.population))
        moved = [float(np.sum((y - np.log(c.x).ravel()) ** 2)) for y, c in zip(self.asked, self.population)]
        self.es.tell(self.asked, [float(-fi + self.cfg.repair_penalty * m) for fi, m in zip(f, moved)])
        self.generation += 1
        self._sample()
        return list(self.population)

    def state(self) -> dict[str, Any]:
        return {"generation": self.generation, "next_id": self.next_id, "es": pickle.dumps(self.es),
                "asked": [y.tolist() for y in self.asked], "population": candidates_state(self.population)}

    @classmethod
    def from_state(cls, cfg: CMAESConfig, problem: Problem, population: int, st: dict[str, Any]) -> "CMAES":
        es = pickle.loads(st["es"])
        _rekey(es)  # its solution archives were keyed by the hash of the process that saved it
        return cls(cfg, problem, es, int(st["generation"]), candidates_from_state(st["population"]),
                   [np.array(y, dtype=np.float64) for y in st["asked"]], int(st["next_id"]))
