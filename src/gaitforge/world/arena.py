"""Arenas: the world a creature is built into.  Flat (the seed's) for now.

The arena is a MjSpec holding the physics options, the floor (geom ``floor``), four
walls enclosing a square of half-size ``half_size`` m, lights, and a mocap body
``goal`` whose non-colliding disc marks the goal and its acceptance radius.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import mujoco

FLOOR = "floor"
GOAL_BODY = "goal"
GOAL_DISC = "goal_disc"
GOAL_POLE = "goal_pole"
#: m from the farthest point a goal may lie (from the start) to the walls: the goal's radius and a body beyond it
WALL_MARGIN = 10.0


@dataclass(frozen=True)
class ArenaConfig:
    """Physics and size of the flat arena."""

    half_size: float = 75.0  #: walls at +-half_size m in x and y; the farthest seed goal is 55 m
    timestep: float = 0.01  #: physics step (s); the env repeats it `frame_skip` times per action
    friction: float = 1.0  #: sliding friction of the floor


def enclosing(reach: float, cfg: ArenaConfig = ArenaConfig()) -> ArenaConfig:
    """``cfg`` with its walls moved out (never in) to stand ``WALL_MARGIN`` beyond every point ``reach`` m from the
    start, so that no goal lies behind a wall: ``cfg`` itself for a reach up to 65 m (every lesson of the presets)."""
    need = float(reach) + WALL_MARGIN
    return cfg if need <= cfg.half_size else replace(cfg, half_size=need)


def make_arena(cfg: ArenaConfig = ArenaConfig(), textures: bool = True) -> mujoco.MjSpec:
    """A fresh MjSpec with the flat arena and physics options (radians, implicitfast).

    ``textures=False`` leaves out the floor's checker and the skybox (a plain grey floor): the
    physics is the same, and compiling skips generating ~1.2 M texels (most of a body's build time).
    For models that are never drawn.
    """
    spec = mujoco.MjSpec()
    spec.modelname = "gaitforge"
    spec.compiler.degree = False  # MjSpec reads degrees by default; we give radians
    spec.option.timestep = cfg.timestep
    # implicitfast held where Euler and implicit blew up on low-inertia twist axes.
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.iterations = 50
    spec.option.ls_iterations = 20
    # One body is one kinematic tree (one island) of 1-2-geom bodies (nothing for the midphase to prune):
    # without both, the same numbers (tests/body/test_builder.py) and faster physics (docs/DECISIONS.md).
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_ISLAND | mujoco.mjtDisableBit.mjDSBL_MIDPHASE
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.visual.quality.shadowsize = 2048

    if textures:
        _add_textures(spec)
    wb = spec.worldbody
    s = cfg.half_size
    wb.add_geom(name=FLOOR, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[s, s, 0.1], material="grid" if textures else "",
                friction=[cfg.friction, 0.005, 0.0001])
    # Walls as planes facing inward: cheap to collide, and infinite, so nothing escapes.
    for i, (pos, axis) in enumerate((([s, 0, 1], [0, -1, 0]), ([-s, 0, 1], [0, 1, 0]),
                                     ([0, s, 1], [1, 0, 0]), ([0, -s, 1], [-1, 0, 0]))):
        wb.add_geom(name=f"wall{i}", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[s, 1, 0.1], pos=pos,
                    axisangle=axis + [1.5707963267948966], rgba=[0.5, 0.55, 0.6, 0.25])
    wb.add_light(name="sun", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, dir=[-0.3, 0.2, -1.0],
                 pos=[0, 0, 10], diffuse=[0.8, 0.8, 0.8], specular=[0.1, 0.1, 0.1], castshadow=True)
    goal = wb.add_body(name=GOAL_BODY, mocap=True, pos=[10, 0, 0])
    goal.add_geom(name=GOAL_DISC, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[6.0, 0.005, 0], pos=[0, 0, 0.005],
                  rgba=[0.2, 0.8, 0.3, 0.25], contype=0, conaffinity=0)
    goal.add_geom(name=GOAL_POLE, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.08, 1.0, 0], pos=[0, 0, 1.0],
                  rgba=[0.95, 0.75, 0.1, 1], contype=0, conaffinity=0)
    return spec


def _add_textures(spec: mujoco.MjSpec) -> None:
    """The floor's checker material and the skybox."""
    spec.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D, builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                     rgb1=[0.30, 0.34, 0.38], rgb2=[0.22, 0.25, 0.28], width=512, height=512,
                     mark=mujoco.mjtMark.mjMARK_EDGE, markrgb=[0.6, 0.6, 0.6])
    spec.add_material(name="grid", textures=["", "grid"], texrepeat=[1, 1], texuniform=True, reflectance=0.05)
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX, builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
                     rgb1=[0.55, 0.70, 0.90], rgb2=[0.95, 0.97, 1.0], width=256, height=256)
