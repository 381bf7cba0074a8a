"""The log-normal mutation of a bounded array: one operator for the GA's arrays (``evolve.ga``) and a body
plan's genomes (``body.genome.mutate``, which gives it the plan's bounds).

A neutral module (tests/test_layering.py): body and evolve may not import each other, both import this.
"""

from __future__ import annotations

import numpy as np


def mutate(x: np.ndarray, rng: np.random.Generator, rate: float, sigma: float, low: float, high: float) -> np.ndarray:
    """Each entry, with probability `rate`, multiplied by exp(sigma * N(0, 1)), then clipped to [low, high].

    Log-normal steps treat shrinking and growing alike (x2 and x0.5 are equally likely), which suits scales
    that live on [1/9, 3].  Draws rng.random then rng.standard_normal, each of x's shape, whatever the rate.
    Returns a new float64 array of x's shape.
    """
    s = np.array(x, dtype=np.float64)
    mask = rng.random(s.shape) < rate
    s = np.where(mask, s * np.exp(sigma * rng.standard_normal(s.shape)), s)
    return np.clip(s, low, high)
