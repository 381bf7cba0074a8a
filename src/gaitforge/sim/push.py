"""Random shoves of the training bodies' torsos (run config section ``push``), as legged_gym's ``push_robots``.

Every ``interval`` seconds of an episode, each training body's torso is given a horizontal velocity kick: a
uniform direction and a magnitude uniform in [0, ``speed``] m/s, added to its free joint's linear velocity before
the control step's physics.  A policy that meets such kicks while it learns must catch itself, which is what an
unseen body's unfamiliar dynamics ask of it too.  Training only: ``gaitforge eval``, ``play``, the champion's and
the map's episodes are never pushed.  The kicks draw from each env's own reset generator, which checkpoints keep,
so a resumed run is pushed as the uninterrupted one was; with ``speed`` 0 nothing is drawn and nothing changes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class PushConfig:
    """Random shoves while training (run config section ``push``)."""

    speed: float = 0.0  #: m/s, the largest kick added to the torso's horizontal velocity; 0: no pushes
    interval: float = 5.0  #: s of an episode between kicks (the first after one interval)

    def validate(self, key: str) -> None:
        from ..config import need

        for name in ("speed", "interval"):
            v = getattr(self, name)
            need(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v), f"{key}.{name}", v,
                 "must be a finite number")
        need(0 <= self.speed <= 5, f"{key}.speed", self.speed, "must be in [0, 5] m/s (0: no pushes)")
        need(self.interval > 0, f"{key}.interval", self.interval, "must be > 0 s")

    @property
    def on(self) -> bool:
        return self.speed > 0

    def every(self, control_dt: float) -> int:
        """Control steps between kicks (at least 1)."""
        return max(1, int(round(self.interval / control_dt)))


def push(qvel_xy: np.ndarray, steps: np.ndarray, every: int, speed: float, rng_of) -> np.ndarray:
    """Kick the envs whose episode has run a whole multiple of ``every`` control steps (and at least one).

    qvel_xy: (N, 2) view of each env's free-joint linear velocity x, y (written in place); steps: (N,) control steps
    of each env's episode so far; rng_of(i): env i's generator.  Returns the indices of the envs kicked."""
    kicked = np.flatnonzero((steps > 0) & (steps % every == 0))
    for i in kicked:
        rng = rng_of(int(i))
        angle, size = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(0.0, speed)
        qvel_xy[i, 0] += size * math.cos(angle)
        qvel_xy[i, 1] += size * math.sin(angle)
    return kicked
