"""Stills of bodies at rest, all from one camera distance so their sizes compare, and frames tiled into a strip."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

STILL_H, STILL_W = 360, 480


@dataclass
class Still:
    """A rendered still of a body: its file, and the body's mass (kg) and torso height at rest (m)."""

    body: Any  #: a ``run.store.Body`` (its genome and title)
    file: str
    mass: float
    height: float


def render_stills(bodies: list[tuple[Any, str]], body_cfg, out: Path, progress: bool = True) -> dict[str, Still]:
    """Render every (body, file name) pair once, all from the same camera distance so sizes compare."""
    from ..body.builder import total_mass
    from ..render import Renderer, rest_pose, still_view, write_image

    poses, seen = [], set()
    for body, name in bodies:
        if name in seen:
            continue
        seen.add(name)
        model, data = rest_pose(body.genome, body_cfg)
        poses.append((body, name, model, data, still_view(model, data, STILL_H, STILL_W)))
    if not poses:
        return {}
    dist = max(p[4].distance for p in poses)  # one distance for all: sizes compare
    stills = {}
    it = poses
    if progress and len(poses) > 4:
        from tqdm import tqdm

        it = tqdm(poses, desc="bodies", unit="still", leave=False, disable=None)
    for body, name, model, data, view in it:
        view.distance = dist
        with Renderer(model, STILL_H, STILL_W, camera=view, nice=True) as r:
            write_image(out / name, r.frame(data))
        stills[name] = Still(body, name, total_mass(model, body.genome.plan),
                              body.genome.plan.placement(body.genome.scales).torso_height)
    return stills


def strip_image(frames: list[np.ndarray], cols: int = 3) -> np.ndarray:
    """Frames tiled in a grid, `cols` across, with a thin white gap."""
    h, w = frames[0].shape[:2]
    rows = math.ceil(len(frames) / cols)
    gap = 4
    out = np.full((rows * h + (rows - 1) * gap, cols * w + (cols - 1) * gap, 3), 255, np.uint8)
    for k, f in enumerate(frames):
        r, c = divmod(k, cols)
        out[r * (h + gap):r * (h + gap) + h, c * (w + gap):c * (w + gap) + w] = f
    return out
