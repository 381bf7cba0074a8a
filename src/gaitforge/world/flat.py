"""``flat``: the seed's arena, unchanged (the default): a plane floor, no terrain, no fluid."""

from __future__ import annotations

from .base import World


class Flat(World):
    """Today's flat floor: every hook of ``World`` leaves the scene and the numbers as they were."""

    kind = "flat"
    about = "the seed's floor: a plane"


WORLD = Flat
