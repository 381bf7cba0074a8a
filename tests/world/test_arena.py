"""The arena: its walls stand beyond every goal that a lesson, an evaluation or a course sets."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from gaitforge.body.genome import Genome
from gaitforge.run.config import RunConfig
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.task.walk import WalkConfig
from gaitforge.world.arena import WALL_MARGIN, ArenaConfig, enclosing

WALLS = [f"wall{k}" for k in range(4)]


def test_enclosing_moves_the_walls_out_and_never_in():
    default = ArenaConfig()
    assert enclosing(15.0) == default and enclosing(default.half_size - WALL_MARGIN) == default
    assert enclosing(100.0).half_size == 100.0 + WALL_MARGIN
    small = ArenaConfig(half_size=20.0, friction=0.5)
    assert enclosing(5.0, small) == small
    assert enclosing(30.0, small) == dataclasses.replace(small, half_size=40.0)  # only the walls move


def _wall_contacts(model: mujoco.MjModel, x: float) -> int:
    """Contacts between the arena's walls and the body standing at rest with its torso at (x, 0)."""
    data = mujoco.MjData(model)
    data.qpos[0] = x
    mujoco.mj_forward(model, data)
    walls = {model.geom(w).id for w in WALLS}
    return sum(1 for c in data.contact[:data.ncon] if {int(c.geom1), int(c.geom2)} & walls)


def test_a_body_80_m_out_on_the_way_to_a_goal_100_m_away_touches_no_wall():
    """The walls stood at 75 m whatever the goal: a walker heading for a goal 100 m away ran into one after
    about 80 m and slid along it.  A batch for such goals has its walls beyond them."""
    near = GoalReachBatch([Genome.default()], task=WalkConfig(goal_distance=15.0))
    far = GoalReachBatch([Genome.default()], task=WalkConfig(goal_distance=100.0, max_goal_angle=180.0), seed=0)
    assert near.model(0).geom("wall0").pos[0] == 75.0 and far.model(0).geom("wall0").pos[0] == 110.0
    assert _wall_contacts(near.model(0), 80.0) > 0
    assert _wall_contacts(far.model(0), 80.0) == 0 and _wall_contacts(far.model(0), -80.0) == 0
    for _ in range(5):
        far.reset_env(0)
        assert np.abs(far.goal_position(0)).max() + WALL_MARGIN <= 110.0 + 1e-9


def test_a_lesson_or_goal_behind_the_walls_is_refused():
    batch = GoalReachBatch([Genome.default()], task=WalkConfig(goal_distance=15.0))
    with pytest.raises(ValueError, match="behind the arena's walls at 75 m"):
        batch.set_task(WalkConfig(goal_distance=70.0))
    batch.set_task(WalkConfig(goal_distance=65.0))
    batch.reset_env(0)
    with pytest.raises(ValueError, match="behind the arena's walls"):
        batch.set_goal(0, np.array([70.0, 0.0]))
    batch.set_goal(0, np.array([-65.0, 60.0]))


def test_a_run_trains_in_the_arena_that_its_farthest_lesson_fits_in():
    assert RunConfig().arena() == ArenaConfig()  # the default run's lessons: the default walls
    far = RunConfig.from_dict({"curriculum": {"lessons": [
        {"distance": 15.0, "angle": 0.0, "radius": 6.0, "threshold": 0.8},
        {"distance": 90.0, "angle": 0.0, "radius": 6.0, "threshold": 0.8}]}})
    assert far.arena().half_size == 100.0
