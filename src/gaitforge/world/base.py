"""What a world is: its parameters, how it edits the scene, and its per-episode hooks.

A world kind is one module of this package holding a ``World`` subclass as ``WORLD`` (``kinds.py``
finds them).  ``World`` itself is the flat arena: its hooks change nothing and draw no random
numbers, so the flat world's models and numbers are those from before worlds existed.

``TerrainWorld`` is a world whose floor is a MuJoCo heightfield (the geom ``floor``, so the contact
sensors and the walking task's fall rules are unchanged), rewritten at every reset from the
episode's generator: a subclass gives ``heights`` (m, on the grid) and the range they stay in.
Frames: world x forward, y left, z up, metres; the body starts at the origin.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numba import njit

from ..body.plan import BodyPlan
from ..config import need
from .arena import FLOOR, ArenaConfig

TERRAIN_HFIELD = "terrain"
BASE_FLOOR = "base_floor"
#: m, half the side of the square the heightfield covers (the last lesson's goal is 25 m away)
TERRAIN_HALF = 32.0
#: m, around the start the terrain is level at height 0 (the body stands on it at reset), and reaches
#: its full relief PAD_BLEND m further out
PAD_RADIUS, PAD_BLEND = 1.5, 1.5
#: m, a foot whose lowest point is this close to the terrain stands on it (as the flat floor's 5 mm test)
FOOT_TOL = 5e-3


@dataclass(frozen=True)
class Params:
    """A world's parameters (run config ``world.<kind>``); none for flat."""

    def validate(self, key: str) -> None:
        """ConfigError naming ``key.field`` for a value the world cannot use."""


def need_range(obj, key: str, name: str, lo: float, hi: float) -> None:
    v = getattr(obj, name)
    need(lo <= v <= hi, f"{key}.{name}", v, f"must be in [{lo}, {hi}]")


class World:
    """The flat arena (the default): every hook leaves the seed's scene and numbers as they were."""

    kind = "flat"
    about = ""  #: what the world is, in a phrase (the worlds page, docs/WORLDS.md)
    Params = Params
    terrain = False  #: the floor is a heightfield rewritten per episode (the batch then asks for heights)
    medium = False  #: a fluid acts somewhere: ``after_step`` switches it per env
    graded = False  #: a lesson's ``relief`` (curriculum.Lesson) scales this world's heights

    def __init__(self, params: Params | None = None):
        self.params = params if params is not None else self.Params()

    @property
    def key(self) -> tuple:
        """Hashable identity (the scene template cache's key)."""
        return (self.kind, self.params)

    def edit_arena(self, spec: mujoco.MjSpec, arena: ArenaConfig, textures: bool) -> None:
        """Change the arena before the creature goes in (flat: nothing)."""

    def edit_scene(self, spec: mujoco.MjSpec, plan: BodyPlan) -> None:
        """Change the whole scene once the creature (of body plan ``plan``) and sensors are in (flat: nothing)."""

    def new_episode(self, model: mujoco.MjModel, rng: np.random.Generator, start_xy: np.ndarray,
                    goal_xy: np.ndarray, relief: float = 1.0, relief_spread: float = 0.0) -> None:
        """Rewrite this episode's terrain in ``model`` (flat: nothing, no draws); ``relief``: the lesson's share
        of the heights, where the world is ``graded``, less a uniform draw of up to ``relief_spread``."""

    def height(self, model: mujoco.MjModel, x: float, y: float) -> float:
        """Terrain height (m) at (x, y)."""
        return 0.0

    def terrain_data(self, model: mujoco.MjModel) -> np.ndarray | None:
        """The model's terrain samples as ``heights_rows`` reads them (flat: None)."""
        return None

    def heights_rows(self, data: np.ndarray | None, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Terrain heights (m), as ``height`` gives them, at the points (x[i, k], y[i, k]) (N, K) of env i, whose
        terrain is ``data[i]`` (rows of ``terrain_data``); flat: zeros."""
        return np.zeros(np.shape(x))

    def after_step(self, models, ground: np.ndarray) -> None:
        """Per-env changes for the next step from the terrain height (m) under each env's torso, ground (N,)
        (flat: nothing)."""


class TerrainWorld(World):
    """A world whose floor is a heightfield of ``TERRAIN_HALF`` m half-side and ``cell`` m spacing."""

    terrain = True
    cell = 0.2  #: m between heightfield samples
    graded = True  # relief scales the heights: the same draws, so the same terrain, lower
    _hid: int | None = None

    def z_range(self) -> tuple[float, float]:
        """(lowest, highest) terrain height (m) that ``heights`` may give for these parameters."""
        raise NotImplementedError

    def heights(self, x: np.ndarray, y: np.ndarray, rng: np.random.Generator, start_xy: np.ndarray,
                goal_xy: np.ndarray) -> np.ndarray:
        """Terrain heights (m) on the grid x (ncol,) by y (nrow,), as (nrow, ncol)."""
        raise NotImplementedError

    # ------------------------------------------------------------------ scene
    @property
    def n(self) -> int:
        return int(round(2 * TERRAIN_HALF / self.cell)) + 1

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        g = np.linspace(-TERRAIN_HALF, TERRAIN_HALF, self.n)
        return g, g

    def edit_arena(self, spec: mujoco.MjSpec, arena: ArenaConfig, textures: bool) -> None:
        lo, hi = self.z_range()
        span = max(hi - lo, 1e-3)
        # Heights are data in [0, 1] times span above the geom at z = lo (all at lo until ``new_episode``).
        spec.add_hfield(name=TERRAIN_HFIELD, nrow=self.n, ncol=self.n, size=[TERRAIN_HALF, TERRAIN_HALF, span, 0.5],
                        userdata=np.zeros(self.n * self.n).tolist())
        floor = spec.geom(FLOOR)
        # The flat floor becomes a plane beneath the terrain (a body that leaves the heightfield lands on it),
        # and the heightfield takes the name ``floor``: the contact sensors and fall rules read it.
        floor.name = BASE_FLOOR
        floor.pos = [0.0, 0.0, lo - 0.05]
        if textures:
            spec.add_texture(name="terrain", type=mujoco.mjtTexture.mjTEXTURE_2D,
                             builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, rgb1=[0.45, 0.40, 0.30],
                             rgb2=[0.38, 0.33, 0.25], width=256, height=256, mark=mujoco.mjtMark.mjMARK_EDGE,
                             markrgb=[0.6, 0.55, 0.45])
            spec.add_material(name="terrain", textures=["", "terrain"], texrepeat=[64, 64], texuniform=False,
                              reflectance=0.0)
        spec.worldbody.add_geom(name=FLOOR, type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname=TERRAIN_HFIELD,
                                pos=[0.0, 0.0, lo], material="terrain" if textures else "",
                                rgba=[1, 1, 1, 1] if textures else [0.45, 0.40, 0.30, 1],
                                friction=[arena.friction, 0.005, 0.0001])

    # ------------------------------------------------------------------ episodes
    def new_episode(self, model, rng, start_xy, goal_xy, relief: float = 1.0, relief_spread: float = 0.0) -> None:
        lo, hi = self.z_range()
        span = max(hi - lo, 1e-3)
        x, y = self.grid()
        h = self.heights(x, y, rng, np.asarray(start_xy, float), np.asarray(goal_xy, float))
        if self.graded and relief_spread > 0:  # drawn after the heights, and only with a spread: the same terrain
            relief -= relief_spread * rng.random()
        if self.graded and relief != 1.0:
            h = relief * h
        hid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, TERRAIN_HFIELD)
        adr = model.hfield_adr[hid]
        # Written in place: the physics batch reads this model's memory.
        model.hfield_data[adr:adr + self.n * self.n] = np.clip((h - lo) / span, 0.0, 1.0).ravel()

    def height(self, model, x: float, y: float) -> float:
        """Bilinear height of the heightfield at (x, y) (MuJoCo collides with its triangles: within mm)."""
        if self._hid is None:  # the same in every model of this world
            self._hid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, TERRAIN_HFIELD)
        lo, hi = self.z_range()
        span = max(hi - lo, 1e-3)
        n, adr = self.n, model.hfield_adr[self._hid]
        u = (min(max(x, -TERRAIN_HALF), TERRAIN_HALF) + TERRAIN_HALF) / self.cell
        v = (min(max(y, -TERRAIN_HALF), TERRAIN_HALF) + TERRAIN_HALF) / self.cell
        c, r = min(int(u), n - 2), min(int(v), n - 2)
        fu, fv = u - c, v - r
        d = model.hfield_data
        k = adr + r * n + c  # row r is y, column c is x
        z = ((1 - fu) * (1 - fv) * d[k] + fu * (1 - fv) * d[k + 1] + (1 - fu) * fv * d[k + n] + fu * fv * d[k + n + 1])
        return float(lo + span * z)

    def terrain_data(self, model) -> np.ndarray:
        if self._hid is None:
            self._hid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_HFIELD, TERRAIN_HFIELD)
        adr = model.hfield_adr[self._hid]
        return model.hfield_data[adr:adr + self.n * self.n]

    def heights_rows(self, data, x, y) -> np.ndarray:
        lo, hi = self.z_range()
        out = np.empty(np.shape(x))
        _bilinear_rows(data, lo, max(hi - lo, 1e-3), self.n, self.cell, np.asarray(x, float), np.asarray(y, float),
                       out)
        return out


@njit(cache=True)
def _bilinear_rows(data, lo: float, span: float, n: int, cell: float, x, y, out) -> None:
    """``TerrainWorld.height`` at the points (x[i, k], y[i, k]) on env i's samples data[i] (n * n, float32) into
    out (N, K); in float64 (``height`` rounds its products to float32): equal to float32 precision."""
    for i in range(x.shape[0]):
        for k in range(x.shape[1]):
            u = (min(max(x[i, k], -TERRAIN_HALF), TERRAIN_HALF) + TERRAIN_HALF) / cell
            v = (min(max(y[i, k], -TERRAIN_HALF), TERRAIN_HALF) + TERRAIN_HALF) / cell
            c, r = min(int(u), n - 2), min(int(v), n - 2)
            fu, fv = u - c, v - r
            j = r * n + c  # row r is y, column c is x
            d = data[i]
            z = ((1 - fu) * (1 - fv) * d[j] + fu * (1 - fv) * d[j + 1] + (1 - fu) * fv * d[j + n]
                 + fu * fv * d[j + n + 1])
            out[i, k] = lo + span * z

def along(x: np.ndarray, y: np.ndarray, start_xy: np.ndarray, goal_xy: np.ndarray) -> np.ndarray:
    """(nrow, ncol) distance (m) of each grid point from the start along the direction to the goal."""
    g = goal_xy - start_xy
    u = g / max(float(np.hypot(*g)), 1e-9)
    return (x[None, :] - start_xy[0]) * u[0] + (y[:, None] - start_xy[1]) * u[1]


def pad_weight(x: np.ndarray, y: np.ndarray, start_xy: np.ndarray) -> np.ndarray:
    """(nrow, ncol) 0 on the level pad around the start, rising smoothly to 1 over PAD_BLEND m."""
    r = np.hypot(x[None, :] - start_xy[0], y[:, None] - start_xy[1])
    t = np.clip((r - PAD_RADIUS) / PAD_BLEND, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def foot_clearance(model: mujoco.MjModel, data: mujoco.MjData, world: World, geom: int) -> float:
    """Height (m) of a capsule foot's lowest point above the terrain under it."""
    radius, half = model.geom_size[geom, 0], model.geom_size[geom, 1]
    low = data.geom_xpos[geom, 2] - abs(data.geom_xmat[geom, 8]) * half - radius
    return float(low - world.height(model, data.geom_xpos[geom, 0], data.geom_xpos[geom, 1]))


def grade_deg(grade: float) -> float:
    return math.degrees(math.atan(grade))
