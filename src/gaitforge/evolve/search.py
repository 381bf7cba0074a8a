"""The search config and the algorithms by name: ``search.algorithm`` picks one of ``ALGORITHMS``.

An algorithm is a module of this package that registers a ``Search`` (``base.register``):
``ga`` (the seed's genetic algorithm), ``cmaes`` (CMA-ES through the ``cma`` library) and ``map_elites``
(MAP-Elites through ``ribs``: the fittest body of each cell of a grid of two descriptors, docs/MAP.md).
Adding one is adding its module (the class and its config dataclass) and its config section
below (one line, named as the algorithm).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..config import need
from .base import ALGORITHMS, Problem, Search
from .cmaes import CMAESConfig  # importing an algorithm's module registers it
from .ga import GAConfig
from .map_elites import MapElitesConfig


@dataclass
class SearchConfig:
    """How bodies are searched (run config section ``search``)."""

    algorithm: str = "ga"  #: one of ALGORITHMS: 'ga' (the seed's), 'cmaes' or 'map_elites'
    ga: GAConfig = field(default_factory=GAConfig)  #: the GA's settings (used when algorithm is 'ga')
    cmaes: CMAESConfig = field(default_factory=CMAESConfig)  #: CMA-ES's settings (when algorithm is 'cmaes')
    #: MAP-Elites' settings (when algorithm is 'map_elites')
    map_elites: MapElitesConfig = field(default_factory=MapElitesConfig)

    def validate(self, key: str, population: int) -> None:
        need(self.algorithm in ALGORITHMS, f"{key}.algorithm", self.algorithm, f"must be one of {sorted(ALGORITHMS)}")
        for name in ALGORITHMS:
            getattr(self, name).validate(f"{key}.{name}", population)

    def section(self) -> Any:
        """The chosen algorithm's own config."""
        return getattr(self, self.algorithm)


def start(cfg: SearchConfig, problem: Problem, population: int, seed: int) -> Search:
    """A fresh search of ``cfg.algorithm`` whose first population is ready to ask."""
    return ALGORITHMS[cfg.algorithm].start(cfg.section(), problem, population, seed)


def restore(cfg: SearchConfig, problem: Problem, population: int, state: dict[str, Any]) -> Search:
    """The search a ``Search.state()`` was taken of (``state['algorithm']`` must be ``cfg.algorithm``)."""
    algorithm = state.get("algorithm", "ga")
    if algorithm != cfg.algorithm:
        raise ValueError(f"the saved search is {algorithm!r}, the config asks for {cfg.algorithm!r}")
    return ALGORITHMS[algorithm].from_state(cfg.section(), problem, population, state)


def save(search: Search) -> dict[str, Any]:
    """``search.state()`` with its algorithm's name, for ``restore``."""
    return {"algorithm": search.name, **search.state()}
