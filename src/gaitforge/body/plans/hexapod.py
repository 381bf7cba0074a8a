"""The hexapod: the quadruped's torso, neck, head and tail with three leg pairs (front, middle, back): 16 parts.

Its genome has 10 sections (the quadruped's 8 and the middle pair's upper and lower leg), scales in [1/9, 3];
the middle legs hang from the torso's centre.  The default torso is longer than the quadruped's (half-length
0.55 m against 0.45) so that three pairs keep their clearance with room to swing.  Sizes, placement,
constraints and repair are ``body/legged.py``'s.
"""

from __future__ import annotations

from ..legged import Legged
from ..plan import register
from .quadruped import DEFAULT_HALF_LENGTH as QUADRUPED_HALF_LENGTH, DEFAULT_RADIUS as QUADRUPED_RADIUS

DEFAULT_RADIUS = {**QUADRUPED_RADIUS, "middle_upper_leg": 0.08, "middle_lower_leg": 0.08}
DEFAULT_HALF_LENGTH = {**QUADRUPED_HALF_LENGTH, "torso": 0.55, "middle_upper_leg": 0.175, "middle_lower_leg": 0.175}

RECIPE = Legged(pairs=("front", "middle", "back"), radius=DEFAULT_RADIUS, half_length=DEFAULT_HALF_LENGTH)
PLAN = register(RECIPE.plan("hexapod"))
