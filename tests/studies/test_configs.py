"""studies.configs: what a saved config trains on, and what an arm changes, in words."""

from gaitforge.run.config import resolve
from gaitforge.studies.configs import bodies_of, config_changes


def test_bodies_of_names_the_bred_and_drawn_bodies_and_a_widening_step():
    assert bodies_of(resolve("walk-v2").to_dict()) == "10 bred"
    assert bodies_of(resolve("default").to_dict()) == "10 bred + 2 drawn (random, σ 0.2)"
    widen = resolve("generalist", sets=["drawn_bodies.sigma_start=0.1", "drawn_bodies.widen_share=0.6"]).to_dict()
    assert bodies_of(widen) == "10 bred + 10 drawn (random, σ 0.1 → 0.35 over the first 60 % of the run)"
    replay = resolve("generalist", sets=["drawn_bodies.replay=3"]).to_dict()
    assert bodies_of(replay) == "10 bred + 10 drawn (random, σ 0.35; the 3 worst drawn again)"


def test_walk_v3_differs_from_walk_v2_in_its_steps_rounds_and_drawn_bodies():
    found = config_changes([resolve("walk-v3").to_dict()], [resolve("walk-v2").to_dict()])
    assert "`total_steps` 1,500,000 → 2,500,000" in found and "`drawn_bodies.count` 0 → 2" in found
    assert "`round_steps` 10,000 → 12,000" in found and "`drawn_bodies.sigma` 0.35 → 0.2" in found


def test_the_default_differs_from_walk_v3_in_its_target_speed_alone():
    assert config_changes([resolve("default").to_dict()], [resolve("walk-v3").to_dict()]) == \
        "`task.target_speed` 1 → 0.7"
