"""The task registry: the package's tasks found by their modules, the run config's flat task section composed from
their configs (each setting's default the default run's), and the one-line errors of a bad kind."""

import dataclasses

import pytest

from gaitforge.config import ConfigError
from gaitforge.task import kinds
from gaitforge.task.base import LESSON_FIELDS
from gaitforge.task.seed_goal import SeedGoalConfig
from gaitforge.task.walk import WEIGHTS, WalkConfig
from gaitforge.world.kinds import make_world, WorldSection


def test_the_package_tasks_are_found_by_their_modules():
    assert set(kinds.known_tasks()) == {"seed", "walk"} and kinds.DEFAULT == "walk"
    assert kinds.get_task("walk").Config is WalkConfig and kinds.get_task("seed").Config is SeedGoalConfig
    assert kinds.task_of(SeedGoalConfig()) is kinds.get_task("seed")


def test_the_section_holds_every_tasks_settings_at_the_default_runs_values():
    section = kinds.section_class()()
    names = [f.name for f in dataclasses.fields(section)]
    assert names[0] == "kind" and section.kind == "walk"
    assert set(names) == {"kind", *WalkConfig.settings(), *SeedGoalConfig.settings()}
    assert not set(names) & set(LESSON_FIELDS)
    # shared settings take the walking task's defaults; the seed's own keep theirs
    assert (section.max_episode_steps, section.max_tilt_deg, section.min_height_frac) == (1000, 50.0, 0.5)
    assert (SeedGoalConfig().max_episode_steps, SeedGoalConfig().max_tilt_deg) == (500, 180.0)
    assert section.progress_scale == SeedGoalConfig().progress_scale == 25.0
    assert section.rewards == WEIGHTS and section.goal_obs_max == WalkConfig().goal_obs_max == 25.0


def test_a_section_gives_its_kinds_config_with_the_lesson():
    section = kinds.section_class()(kind="seed")
    cfg = kinds.task_config(section, {"max_episode_steps": 77}, goal_distance=3.0, goal_radius=1.0)
    assert isinstance(cfg, SeedGoalConfig)
    assert (cfg.goal_distance, cfg.goal_radius, cfg.max_episode_steps) == (3.0, 1.0, 77)
    walk = kinds.task_config(kinds.section_class()(rewards={"walk": 2.0}))
    assert isinstance(walk, WalkConfig) and walk.rewards == (("walk", 2.0),)


@pytest.mark.parametrize("kind, message", [
    ("swim", "task.kind='swim': must be one of"),
    ("no_such_module:TASK", "task.kind='no_such_module:TASK': cannot load it"),
    ("gaitforge.task.walk:WEIGHTS", "a dict, not a Task"),
])
def test_an_unknown_task_is_a_one_line_config_error(kind, message):
    with pytest.raises(ConfigError, match=message):
        kinds.get_task(kind)


def test_checks_live_once_in_each_tasks_config():
    with pytest.raises(ConfigError, match="task.goal_bonus=-1"):
        SeedGoalConfig(goal_bonus=-1.0)
    with pytest.raises(ConfigError, match="unknown reward term 'task.rewards.speed'"):
        WalkConfig(rewards=(("speed", 1.0),))
    with pytest.raises(ConfigError, match="task.height_scan"):
        kinds.validate_section(kinds.section_class()(kind="seed", height_scan=True))


def test_the_seed_task_holds_only_a_dry_flat_world():
    seed, walk = kinds.get_task("seed"), kinds.get_task("walk")
    for kind in ("flat", "rough", "water"):
        world = make_world(WorldSection(kind=kind))
        assert seed.allows(world) == (kind == "flat") and walk.allows(world)


def test_the_history_is_the_walking_tasks_and_whole_steps_only():
    assert WalkConfig(history=4).history == 4
    for bad in (-1, 9, 1.5, True):
        with pytest.raises(ConfigError, match="task.history"):
            WalkConfig(history=bad)
    with pytest.raises(ConfigError, match="task.history=2: needs a task that observes its body's past steps"):
        kinds.validate_section(kinds.section_class()(kind="seed", history=2))
