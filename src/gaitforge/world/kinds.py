"""The world kinds: every module of this package with a ``WORLD`` class, and the run config's ``world`` section.

Adding a world is adding its module.  The section holds ``kind`` and one sub-section of parameters
per kind (``world.rough.amplitude``), so a run's config.yaml records every world's parameters.
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
from pathlib import Path
from typing import Any

from ..config import ConfigError, need
from .base import World


_NOT_WORLDS = {"arena", "base", "kinds", "scene"}  # this package's own machinery


def _discover() -> dict[str, type[World]]:
    found: dict[str, type[World]] = {}
    for info in sorted(pkgutil.iter_modules([str(Path(__file__).parent)]), key=lambda i: i.name):
        if info.name in _NOT_WORLDS:
            continue
        mod = importlib.import_module(f"{__package__}.{info.name}")
        cls = getattr(mod, "WORLD", None)
        if isinstance(cls, type) and issubclass(cls, World):
            found[cls.kind] = cls
    return {"flat": found.pop("flat"), **found}  # flat first: the default


WORLDS: dict[str, type[World]] = _discover()
WORLD_KINDS = tuple(WORLDS)

#: Run config section ``world``: ``kind`` and every kind's parameters.
WorldSection = dataclasses.make_dataclass(
    "WorldSection",
    [("kind", str, dataclasses.field(default="flat"))]
    + [(k, cls.Params, dataclasses.field(default_factory=cls.Params)) for k, cls in WORLDS.items()],
)
WorldSection.__doc__ = "Run config section ``world``: the kind of world and each kind's parameters."


def validate_section(section: Any, key: str = "world") -> None:
    """ConfigError for an unknown kind or any kind's bad parameter."""
    need(section.kind in WORLDS, f"{key}.kind", section.kind, f"must be one of {list(WORLD_KINDS)}")
    for kind in WORLDS:
        getattr(section, kind).validate(f"{key}.{kind}")


def make_world(section: Any = None) -> World:
    """The World of a ``WorldSection`` (None: flat)."""
    if section is None:
        return WORLDS["flat"]()
    if section.kind not in WORLDS:
        raise ConfigError(f"world.kind={section.kind!r}: must be one of {list(WORLD_KINDS)}")
    return WORLDS[section.kind](getattr(section, section.kind))
