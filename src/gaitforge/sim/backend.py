"""``make_backend``: the backend that steps a population of bodies (``sim.base.Backend``, the interface)."""

from __future__ import annotations

from ..world.base import World
from .base import Backend
from .batch import GoalReachBatch


def make_backend(genomes: list, body, task, nthread: int = 0, seed: int | None = None,
                 textures: bool = True, world: World | None = None, arena=None) -> Backend:
    """The backend for ``genomes`` built as ``body`` on ``task`` in ``world`` (None: flat) and ``arena`` (None: one
    enclosing the task's goals): MuJoCo's batch (``GoalReachBatch``)."""
    return GoalReachBatch(genomes, body, task, nthread=nthread, seed=seed, textures=textures, world=world,
                          arena=arena)
