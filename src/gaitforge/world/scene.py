"""The scene: an arena with a creature in it, its contact sensors, compiled; and MJCF export.

``world`` assembles it: the arena (``arena.make_arena``) comes first, then the creature
(``body.builder.add_creature``: its bodies and actuators, in the arena's world body), then the
contact sensors between the floor and the plan's feet, then its fall parts (the quadruped's torso and
head), in that order (the order of a model's elements is part of its numbers).  The genome's plan
says which creature.
"""

from __future__ import annotations

import threading
from pathlib import Path

import mujoco

from ..body.builder import BodyConfig, add_creature, geom_name, set_genome
from ..body.genome import Genome, validate
from ..body.plan import BodyPlan
from .arena import FLOOR, ArenaConfig, make_arena
from .base import World

FLAT = World()  # the flat world: its hooks change nothing


def _add_contact_sensors(spec: mujoco.MjSpec, plan: BodyPlan) -> None:
    """``<foot>_floor`` for every foot, then ``<part>_floor`` for every fall part: 1.0 while the part touches the floor."""
    def contact_sensor(name: str, part: str) -> None:
        spec.add_sensor(name=name, type=mujoco.mjtSensor.mjSENS_CONTACT, objtype=mujoco.mjtObj.mjOBJ_GEOM,
                        objname=FLOOR, reftype=mujoco.mjtObj.mjOBJ_GEOM, refname=geom_name(part),
                        intprm=[1, 0, 1])  # data="found", no reduction, 1 slot: 1.0 if touching

    for foot in plan.feet:
        contact_sensor(f"{foot}_floor", foot)
    for part in plan.fall_parts:
        contact_sensor(f"{part}_floor", part)


def _scene(body: BodyConfig, arena: ArenaConfig, textures: bool, plan: BodyPlan, world: World = FLAT) -> mujoco.MjSpec:
    """Arena (as the world edits it), creature and sensors, with every element the genome does not change."""
    spec = make_arena(arena, textures=textures)
    world.edit_arena(spec, arena, textures)
    add_creature(spec, body, plan)
    _add_contact_sensors(spec, plan)
    world.edit_scene(spec, plan)
    return spec


def build_spec(genome: Genome, body: BodyConfig = BodyConfig(), textures: bool = True,
               arena: ArenaConfig = ArenaConfig(), world: World = FLAT) -> mujoco.MjSpec:
    """The whole scene (arena + creature) as an MjSpec.  Raises GenomeError if invalid.
    ``textures=False``: the same physics without the arena's textures (see ``make_arena``)."""
    validate(genome)
    spec = _scene(body, arena, textures, genome.plan, world)
    set_genome(spec, genome, body)
    return spec


_TEMPLATES: dict[tuple, mujoco.MjSpec] = {}  # (body config, arena, textures, plan, world key) -> scene
_TEMPLATE_LOCK = threading.Lock()


def build_model(genome: Genome, body: BodyConfig = BodyConfig(), textures: bool = True,
                arena: ArenaConfig = ArenaConfig(), world: World = FLAT) -> mujoco.MjModel:
    """Compile the scene for a genome (``textures=False`` for models that are never drawn: faster).

    The scene's elements are made once per (body config, arena, textures, plan, world) and kept; each call
    rewrites the genome's values and compiles: ~1 ms against ~2.3 ms for a fresh ``build_spec``, and
    the same model byte for byte (tested).
    """
    validate(genome)
    with _TEMPLATE_LOCK:
        key = (body, arena, textures, genome.plan, world.key)
        spec = _TEMPLATES.get(key)
        if spec is None:
            spec = _TEMPLATES[key] = _scene(body, arena, textures, genome.plan, world)
        set_genome(spec, genome, body)
        return spec.compile()


def export_mjcf(genome: Genome, path: str | Path, body: BodyConfig = BodyConfig(),
                arena: ArenaConfig = ArenaConfig(), world: World = FLAT) -> str:
    """Write the scene as MJCF that ``mujoco.MjModel.from_xml_path`` loads; returns the XML."""
    spec = build_spec(genome, body, arena=arena, world=world)
    spec.compile()
    xml = spec.to_xml()
    Path(path).write_text(xml)
    return xml
