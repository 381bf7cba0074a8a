"""``water``: a pool between the start and the goal, its water modelled by MuJoCo's fluid forces.

The ground falls from the level shore (``shore`` m from the start toward the goal) over a 2 m ramp
to ``depth`` m below it and stays there: the goal is in the pool.  While the terrain under a
body's torso is more than 10 cm below the shore, its model's medium is water (``opt.density``,
``opt.viscosity``), else none; every geom of the body takes the ellipsoid fluid model
(``fluidshape=ellipsoid``, MuJoCo's default coefficients: drag, added mass, lift).  MuJoCo's fluid
models have no buoyancy: the body wades along the bottom against the water's drag.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from ..body.builder import geom_name
from ..body.plan import BodyPlan
from .arena import ArenaConfig
from .base import Params, TerrainWorld, along, need_range

RAMP = 2.0  #: m, run of the pool's banks
WET_BELOW = -0.1  #: m, terrain under the torso lower than this puts the body in the water
WATER_SURFACE = "water_surface"


@dataclass(frozen=True)
class WaterParams(Params):
    density: float = 1000.0  #: kg/m^3 of the water (MuJoCo's opt.density while in the pool)
    viscosity: float = 0.0009  #: Pa s of the water (opt.viscosity), that of water at 25 C
    depth: float = 0.8  #: m of the pool below the shore
    shore: float = 2.5  #: m from the start to the water's edge, toward the goal

    def validate(self, key: str) -> None:
        need_range(self, key, "density", 0.0, 5000.0)
        need_range(self, key, "viscosity", 0.0, 10.0)
        need_range(self, key, "depth", 0.0, 3.0)
        need_range(self, key, "shore", 1.5, 20.0)


def _smooth(t: np.ndarray) -> np.ndarray:
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


class Water(TerrainWorld):
    kind = "water"
    about = "a pool between the start and the goal, with MuJoCo's fluid forces"
    Params = WaterParams
    cell = 0.25
    medium = True
    graded = False  # the pool's depth is the world (a shallower pool wets less of the body), not its difficulty

    def z_range(self) -> tuple[float, float]:
        return -self.params.depth, 0.0

    def pool(self, s: np.ndarray) -> np.ndarray:
        """0 on land, 1 at the pool's full depth, for distance s (m) from the start toward the goal."""
        return _smooth((s - self.params.shore) / RAMP)

    def heights(self, x, y, rng, start_xy, goal_xy) -> np.ndarray:
        return -self.params.depth * self.pool(along(x, y, start_xy, goal_xy))

    def edit_arena(self, spec: mujoco.MjSpec, arena: ArenaConfig, textures: bool) -> None:
        super().edit_arena(spec, arena, textures)
        # The water's surface, drawn only: 2 cm under the shore, so the land hides it and the pool shows it.
        spec.worldbody.add_geom(name=WATER_SURFACE, type=mujoco.mjtGeom.mjGEOM_BOX, size=[32.0, 32.0, 0.005],
                                pos=[0, 0, -0.02], rgba=[0.2, 0.45, 0.8, 0.45], contype=0, conaffinity=0)

    def edit_scene(self, spec: mujoco.MjSpec, plan: BodyPlan) -> None:
        for part in plan.parts:  # every geom of the body (the plan's parts), none of the arena's
            spec.geom(geom_name(part)).fluid_ellipsoid = 1.0

    def new_episode(self, model, rng, start_xy, goal_xy, relief: float = 1.0, relief_spread: float = 0.0) -> None:
        super().new_episode(model, rng, start_xy, goal_xy, relief, relief_spread)
        model.opt.density, model.opt.viscosity = 0.0, 0.0  # every episode starts on the shore

    def after_step(self, models, ground: np.ndarray) -> None:
        p = self.params
        for m, g in zip(models, ground):
            wet = g < WET_BELOW
            m.opt.density, m.opt.viscosity = (p.density, p.viscosity) if wet else (0.0, 0.0)


WORLD = Water
