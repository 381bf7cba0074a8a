"""The quadruped: the seed's body, 12 parts (torso, neck, head, tail, two two-part leg pairs), from the legged recipe.

Default body (all scales 1): a ~2.3 m nose-to-tail, ~1.0 m tall quadruped of about 170 kg at the density
of water.  At this size a good gait covers 1-2 m/s, so the seed's curriculum (goals 15-55 m away, reached
within 6 m) asks for walks of 9-49 m: several to about twenty body lengths.  Sizes, placement, the
constraints and repair are ``body/legged.py``'s; the names below are this plan's, for callers that want them.
"""

from __future__ import annotations

from ..legged import CLEARANCE, CONSTRAINTS, JOINT_RANGE_DEG, Legged, hip_drop, joint_kind  # noqa: F401
from ..plan import register

#: Default capsule radius r0 and cylinder half-length h0 per section (m).
DEFAULT_RADIUS = {
    "head": 0.10, "neck": 0.07, "torso": 0.15, "tail": 0.05,
    "front_upper_leg": 0.08, "front_lower_leg": 0.08,
    "back_upper_leg": 0.08, "back_lower_leg": 0.08,
}
DEFAULT_HALF_LENGTH = {
    "head": 0.10, "neck": 0.15, "torso": 0.45, "tail": 0.25,
    "front_upper_leg": 0.175, "front_lower_leg": 0.175,
    "back_upper_leg": 0.175, "back_lower_leg": 0.175,
}
DENSITY = 1000.0  # kg/m^3, water: bodies are near neutrally buoyant, as animals are
SCALE_MIN = 1.0 / 9.0
SCALE_MAX = 3.0

RECIPE = Legged(pairs=("front", "back"), radius=DEFAULT_RADIUS, half_length=DEFAULT_HALF_LENGTH,
                scale_min=SCALE_MIN, scale_max=SCALE_MAX)
PLAN = register(RECIPE.plan("quadruped", density=DENSITY))

#: The 8 genome sections, in genome row order.  Left/right legs share a section.
SECTIONS = PLAN.sections
SECTION_INDEX = PLAN.section_index
PART_SECTION = dict(PLAN.part_section)
#: The 12 parts, torso first; the 11 actuated parts (all but the torso), in action order.
PARTS = PLAN.parts
ACTUATED_PARTS = PLAN.actuated_parts
PARENT = dict(PLAN.parent)
FEET = PLAN.feet
FALL_PARTS = PLAN.fall_parts
capsules = RECIPE.capsules
leg_height = RECIPE.leg_height
placement = RECIPE.placement
violations = RECIPE.violations
repair = RECIPE.repair
