"""Config: presets, YAML, --set, saved versions, and bad input naming the key and value."""

from pathlib import Path

import pytest
import yaml

from gaitforge.run.config import CONFIG_VERSION, PRESETS, ConfigError, RunConfig, parse_set, resolve


def test_presets_match_the_seed_models():
    t = {k: resolve(k) for k in ("seed-model1", "seed-model2", "seed-model3", "seed-model4")}
    assert [c.body.torque_multiplier for c in t.values()] == [125, 250, 500, 500]
    assert [c.search.ga.mutate for c in t.values()] == [True, True, True, False]
    assert all(c.total_steps == 3_000_000 and c.population == 10 and c.round_steps == 5000 for c in t.values())
    assert set(PRESETS) >= {"default", "tiny"}


def test_seed_presets_keep_the_settings_the_committed_reproduction_was_trained_with():
    """results/seed-reproduction was trained with 5 PPO epochs on [256, 256] networks; the seed presets keep
    them (the default is 5 epochs on [128, 128], the seed preset 3)."""
    from pathlib import Path

    import yaml

    assert RunConfig().ppo.n_epochs == 5 and RunConfig().ppo.net_arch == [128, 128]
    assert resolve("seed").ppo.n_epochs == 3
    runs = sorted((Path(__file__).resolve().parents[2] / "results" / "seed-reproduction").glob("*/config.yaml"))
    assert len(runs) == 16
    for f in runs:
        saved = RunConfig.from_dict(yaml.safe_load(f.read_text()))
        preset = resolve(f.parent.name.rsplit("-", 2)[0])
        assert saved.ppo == preset.ppo, f.parent.name
        assert saved.search == preset.search, f.parent.name  # their ga: is search.ga
        assert saved.body.torque_multiplier == preset.body.torque_multiplier, f.parent.name


def test_layering_and_roundtrip(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("population: 6\nround_steps: 600\nga:\n  tournament_size: 2\n")
    c = resolve("seed-model2", f, ["ga.mutation_rate=0.25", "body.actuation=limb_torque"], {"seed": 9})
    assert (c.population, c.round_steps, c.search.ga.tournament_size, c.search.ga.mutation_rate) == (6, 600, 2, 0.25)
    assert c.body.actuation == "limb_torque" and c.body.torque_multiplier == 250 and c.seed == 9
    assert RunConfig.from_dict(c.to_dict()) == c
    assert parse_set(["a.b.c=3", "x=true"]) == {"a": {"b": {"c": 3}}, "x": True}


def test_ga_is_the_search_ga_section_in_every_layer(tmp_path):
    """``ga:`` (the key of runs before the search had a name) and ``search.ga`` are one section; a later
    layer wins whichever key it uses."""
    f = tmp_path / "c.yaml"
    f.write_text("search:\n  ga:\n    mutation_rate: 0.3\n")
    assert resolve(None, f).search.ga.mutation_rate == 0.3
    assert resolve(None, f, ["ga.mutation_rate=0.4"]).search.ga.mutation_rate == 0.4
    f.write_text("ga:\n  mutation_rate: 0.3\n")
    c = resolve("seed-model4", f, ["search.ga.crossover_p=0.2"])
    assert (c.search.ga.mutation_rate, c.search.ga.crossover_p, c.search.ga.mutate) == (0.3, 0.2, False)
    assert "ga" not in c.to_dict() and c.to_dict()["search"]["ga"]["mutate"] is False
    assert RunConfig.from_dict({"ga": {"elitism": False}}).search.ga.elitism is False


def _leaves(d, prefix=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from _leaves(v, f"{prefix}{k}.")
        else:
            yield f"{prefix}{k}", v


def test_every_field_of_every_section_is_settable_with_set():
    import yaml

    keys = dict(_leaves(RunConfig().to_dict()))
    assert {"body.stiffness", "body.density", "search.algorithm", "search.cmaes.sigma0", "ppo.train_threads",
            "search.ga.elitism", "task.max_tilt_deg"} <= set(keys)
    for key, value in keys.items():
        c = resolve("walk-v2", None, [f"{key}={yaml.safe_dump(value, default_flow_style=True).strip().removesuffix('...').strip()}"])
        assert dict(_leaves(c.to_dict()))[key] == value, key
    c = resolve(None, None, ["body.stiffness=2.5", "body.density=500", "search.algorithm=cmaes",
                             "search.cmaes.repair_penalty=0"])
    assert (c.body.stiffness, c.body.density, c.search.algorithm, c.search.cmaes.repair_penalty) == (2.5, 500.0,
                                                                                                     "cmaes", 0.0)


def test_exponent_numbers_are_numbers_in_files_and_sets(tmp_path):
    """YAML 1.1 (PyYAML) reads 3e-4 as a string; a config says what it means: 1e6 steps, lr 3e-4."""
    f = tmp_path / "c.yaml"
    f.write_text("total_steps: 1e6\nppo:\n  learning_rate: 3e-4\ncurriculum:\n  lessons:\n"
                 "    - {distance: 1e1, angle: 0, radius: .5e1, threshold: 1.5E+2}\n"
                 "    - {distance: 2e1, angle: 0, radius: 5, threshold: 150}\n")
    c = resolve("seed", f, ["body.torque_multiplier=1e3", "ppo.max_grad_norm=5e-1"])
    assert c.total_steps == 1_000_000 and isinstance(c.total_steps, int)
    assert c.ppo.learning_rate == 3e-4 and c.body.torque_multiplier == 1000.0 and c.ppo.max_grad_norm == 0.5
    les = c.curriculum.lessons[0]
    les = les if isinstance(les, dict) else les.__dict__
    assert (les["distance"], les["radius"], les["threshold"]) == (10.0, 5.0, 150.0)
    assert parse_set(["a=1e", "b=e5", "c=1.0", "d=7"]) == {"a": "1e", "b": "e5", "c": 1.0, "d": 7}
    with pytest.raises(ConfigError, match="total_steps=2.5"):
        resolve(None, None, ["total_steps=2.5e0"])


@pytest.mark.parametrize("sets, needle", [
    (["population=1"], "population=1"),
    (["body.torque_multiplier=0"], "body.torque_multiplier=0"),
    (["body.torque_multiplier=-5"], "body.torque_multiplier=-5"),
    (["ga.mutation_rate=1.5"], "ga.mutation_rate=1.5"),
    (["ga.crossover_p=-0.1"], "ga.crossover_p=-0.1"),
    (["ga.tournament_size=99"], "ga.tournament_size=99"),
    (["population=ten"], "population='ten'"),
    (["body.actuation=wings"], "body.actuation='wings'"),
    (["round_steps=5001"], "round_steps=5001"),
    (["nosuchkey=1"], "nosuchkey"),
    (["ga.nosuch=1"], "ga.nosuch"),
    (["ppo.net_arch=[0]"], "ppo.net_arch"),
    (["curriculum.start_lesson=9"], "curriculum.start_lesson=9"),
    (["total_steps=nan"], "total_steps"),
    (["seed=-1"], "seed=-1: must be in [0, 4294967295]"),
    (["seed=99999999999999999999999"], "seed=99999999999999999999999: must be in [0, 4294967295]"),
    (["ga.mutate=maybe"], "ga.mutate='maybe'"),
    (["search.algorithm=nes"], "search.algorithm='nes'"),
    (["search.cmaes.sigma0=0"], "search.cmaes.sigma0=0"),
    (["body.stiffness=-1"], "body.stiffness=-1"),
    (["body.density=0"], "body.density=0"),
    (["curriculum.lessons=[{distance: 10, angle: 0, radius: -1, threshold: 0}]"], "curriculum.lessons[0].radius=-1"),
    (["curriculum.lessons=[{distance: 10, angle: 0, radius: 6, threshold: 0, relief: 1.5}]"],
     "curriculum.lessons[0].relief=1.5: must be in [0, 1]"),
    (["curriculum.lessons=[{distance: 10, angle: 0, radius: 6, threshold: 0, slope: 1}]"],
     "optionally time_limit, relief and relief_spread"),
    (["curriculum.lessons=[{distance: 10, angle: 0, radius: 6, threshold: 0, relief: 0.5, relief_spread: 0.7}]"],
     "curriculum.lessons[0].relief_spread=0.7: must be in [0, relief]"),
    (["curriculum.exam_episodes=-3"], "curriculum.exam_episodes=-3"),
    (["curriculum.exam_episodes=2.5"], "curriculum.exam_episodes=2.5"),
    (["curriculum.exam_every=0"], "curriculum.exam_every=0"),
    (["curriculum.exam_from=1.5"], "curriculum.exam_from=1.5"),
    (["curriculum.judged_share=0"], "curriculum.judged_share=0.0: is a share of the population"),
    (["curriculum.judged_share=1.2"], "curriculum.judged_share=1.2"),
])
def test_bad_values_name_key_and_value(sets, needle):
    with pytest.raises(ConfigError) as e:
        resolve(None, None, sets)
    assert needle in str(e.value)
    assert "\n" not in str(e.value)


def test_bad_files(tmp_path):
    with pytest.raises(ConfigError, match="cannot read"):
        resolve(None, tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        resolve(None, bad)
    lst = tmp_path / "list.yaml"
    lst.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        resolve(None, lst)
    with pytest.raises(ConfigError, match="unknown preset"):
        resolve("seed-model9")


def test_saved_configs_from_before_the_walking_task_keep_the_seeds_system():
    """A config.yaml of the committed reproduction (no task.kind) reads as the seed's task, curriculum and
    fitness, and as the seed-model preset it was trained with."""
    from pathlib import Path

    import yaml

    f = Path(__file__).resolve().parents[2] / "results" / "seed-reproduction" / "seed-model3-joint_motor-s0"
    saved = RunConfig.from_dict(yaml.safe_load((f / "config.yaml").read_text()))
    assert saved == resolve("seed-model3", overrides={"seed": 0, "checkpoint_every": 1})  # (saved so then)
    assert (saved.task.kind, saved.fitness, saved.curriculum.metric, saved.body.stiffness) == \
        ("seed", "last_return", "return", 0.0)
    assert saved.task_config(1).max_episode_steps == 500 and saved.round_steps == 5000


def test_the_default_is_the_walking_task():
    c = resolve(None)
    assert (c.task.kind, c.body.actuation, c.curriculum.metric, c.fitness) == ("walk", "pd_target", "arrivals",
                                                                             "mean_return")
    assert c.curriculum.lessons[-1]["angle"] == 180
    assert [c.task_config(i).relief for i in range(5)] == [1.0] * 5  # every lesson in the world as configured
    assert all(c.episode_steps(i) <= c.steps_per_individual for i in range(len(c.curriculum.lessons)))
    assert c.task_config(0).max_episode_steps == 500 and c.task_config(4).max_episode_steps == 1000


def _unversioned(cfg: RunConfig) -> dict:
    """cfg as a config.yaml saved before config versions were recorded would hold it."""
    d = cfg.to_dict()
    del d["config_version"]
    return d


def test_fall_posture_limits_reach_the_task_and_old_configs_keep_the_seed_rule():
    cfg = resolve(None, sets=["task.max_tilt_deg=60"])
    assert cfg.task_config(0).max_tilt_deg == 60.0
    old = _unversioned(resolve("seed"))
    del old["task"]["kind"]  # a run saved before the walking task ...
    del old["task"]["max_tilt_deg"]  # ... and before the option existed
    assert RunConfig.from_dict(old).task_config(0).max_tilt_deg == 180.0
    with pytest.raises(ConfigError, match="task.max_tilt_deg"):
        resolve(None, sets=["task.max_tilt_deg=0"])
    assert resolve(None, sets=["task.min_height_frac=0.4"]).task_config(0).min_height_frac == 0.4
    del old["task"]["min_height_frac"]
    assert RunConfig.from_dict(old).task_config(0).min_height_frac == 0.0
    with pytest.raises(ConfigError, match="task.min_height_frac"):
        resolve(None, sets=["task.min_height_frac=1"])


def test_saved_walking_configs_from_before_retreat_and_exams_keep_their_values():
    """The default has the retreat term and exams; a committed run saved before them (results/walking's first
    study, in git history: a config with no 'retreat' weight and no 'exam_episodes') reads them as 0, and one
    saved since keeps what it saved."""
    now = resolve(None)
    assert now.task.rewards["retreat"] == 1.2 and now.curriculum.exam_episodes == 20
    assert resolve("seed").curriculum.exam_episodes == 0 and resolve("seed-model2").curriculum.exam_episodes == 0
    old = _unversioned(now)
    del old["task"]["rewards"]["retreat"], old["curriculum"]["exam_episodes"]
    read = RunConfig.from_dict(old)
    assert read.task.rewards["retreat"] == 0.0 and read.curriculum.exam_episodes == 0
    assert dict(read.task_config(0).rewards)["retreat"] == 0.0
    assert RunConfig.from_dict(now.to_dict()) == now  # saved today: unchanged
    assert now.champion_episodes == 4 and resolve("seed").champion_episodes == 0
    before_champions = _unversioned(now)
    del before_champions["champion_episodes"]
    assert RunConfig.from_dict(before_champions).champion_episodes == 0  # best/ stays the fittest body on resume
    with pytest.raises(ConfigError, match="champion_episodes=-1"):
        resolve(None, sets=["champion_episodes=-1"])
    # exams are ignored, not refused, under the seed's metric
    assert resolve(None, sets=["curriculum.metric=return"]).curriculum.exam_episodes == 20


def test_a_lessons_relief_reaches_its_task_and_a_saved_lesson_without_one_has_full_relief():
    ramp = [{"distance": 15.0, "angle": 0.0, "radius": 6.0, "threshold": 0.8, "relief": r} for r in (0.0, 0.5)]
    ramp[1]["relief_spread"] = 0.25
    c = resolve(None, overrides={"curriculum": {"lessons": ramp}})
    assert [(c.task_config(i).relief, c.task_config(i).relief_spread) for i in range(2)] == [(0.0, 0.0), (0.5, 0.25)]
    old = resolve(None).to_dict()
    for les in old["curriculum"]["lessons"]:
        les.pop("relief")
        les.pop("relief_spread")
    assert {(RunConfig.from_dict(old).task_config(i).relief, RunConfig.from_dict(old).task_config(i).relief_spread)
            for i in range(5)} == {(1.0, 0.0)}


# --------------------------------------------------------------------------- saved versions

#: One committed run of each distinct shape of an unversioned config.yaml in results/ (the set of keys it holds),
#: or a config of a shape no committed run holds any more (``saved-configs/NAME``: tests/data/saved-configs/NAME.yaml,
#: taken from a run's history), with the fingerprint of how the code before config versions read it
#: (``_reading``): today's must read it the same.
SAVED_SHAPES = {
    "generalisation/ceiling-body000-s0": "1e1914dea518",
    "generalisation/generalist-count-all-s0": "1419166c99dd",
    "generalisation/generalist-v1-s0": "556eebcadc09",
    "seed-reproduction/seed-model1-joint_motor-s0": "5643ef9795fe",
    "walking/coevo-s0": "ae79c607da6b",
    "saved-configs/amphibious-s0-before-retreat": "80f1b4694599",  # results/worlds/amphibious-s0 before 86450b8
    "worlds/biped-v06-s0": "56ce9ec50049",
    "worlds/hexapod-s0": "25a57016a81a",
    "worlds/rough-ramp25-s0": "b1922c684730",
    "worlds/rough-scan-s0": "cbad9f1881df",
}
_TASK_FIELDS = ("goal_distance", "max_goal_angle", "goal_radius", "relief", "relief_spread", "max_episode_steps",
                "frame_skip", "reset_noise", "max_tilt_deg", "min_height_frac")


#: keys that configs gained after the fingerprints were taken, with the value under which a run does as before
_ADDED_SINCE = [(("curriculum", "judged_share"), 1.0), (("body", "muscle_tone"), 0.0),
                (("body", "muscle_reflex_kp"), 0.0), (("body", "muscle_reflex_kv"), 0.0),
                (("world", "amphibious", "bank"), 2.0), (("drawn_bodies", "sigma_start"), 0.0),
                (("drawn_bodies", "widen_share"), 0.5), (("task", "rewards", "upright"), 0.0),
                (("ppo", "anneal_lr"), False), (("ppo", "genome_film"), False), (("push", "speed"), 0.0),
                (("push", "interval"), 5.0), (("task", "rewards", "ang_vel_xy"), 0.0),
                (("task", "rewards", "lin_vel_z"), 0.0), (("drawn_bodies", "replay"), 0),
                (("task", "history"), 0), (("ppo", "mirror_coef"), 0.0)]


def _reading(cfg: RunConfig) -> str:
    """md5 (12 hex digits) of a config as read: every value (less config_version) and each lesson's task settings."""
    import hashlib
    import json

    d = cfg.to_dict()
    d.pop("config_version", None)
    for path, neutral in _ADDED_SINCE:  # a key added since, at the value that does what the run did
        node = d
        for part in path[:-1]:
            node = node[part]
        if node.get(path[-1]) == neutral:
            del node[path[-1]]
    if d.get("push") == {}:  # a section added since, every key at its neutral value
        del d["push"]
    tasks = []
    for i in range(len(cfg.lesson_list())):
        t = cfg.task_config(i)
        td = {k: getattr(t, k) for k in _TASK_FIELDS}
        if cfg.task.kind == "walk":
            td.update(target_speed=t.target_speed, rewards=dict(t.rewards), height_scan=t.height_scan,
                      goal_obs_max=t.goal_obs_max)
        else:
            td.update({k: getattr(t, k) for k in ("progress_scale", "goal_bonus", "fall_penalty", "torque_cost")})
        tasks.append(td)
    return hashlib.md5(json.dumps([d, tasks], sort_keys=True).encode()).hexdigest()[:12]


def _leaf_keys(d, prefix=()):
    for k, v in d.items():
        if isinstance(v, dict) and v and k != "start_body":
            yield from _leaf_keys(v, prefix + (k,))
        elif k != "lessons":
            yield ".".join(prefix + (k,))


RESULTS = Path(__file__).parents[2] / "results"
SAVED_CONFIGS = Path(__file__).parents[1] / "data" / "saved-configs"


def _config_file(run: str) -> Path:
    if run.startswith("saved-configs/"):
        return SAVED_CONFIGS / f"{run.removeprefix('saved-configs/')}.yaml"
    return RESULTS / run / "config.yaml"


def _shape(run: str) -> tuple:
    """The keys a saved config.yaml holds (a lesson's apart)."""
    d = yaml.safe_load(_config_file(run).read_text())
    return frozenset(_leaf_keys(d)), frozenset(k for les in d.get("curriculum", {}).get("lessons", []) for k in les)


def test_the_saved_shapes_are_every_shape_in_results():
    runs = sorted(p.parent.relative_to(RESULTS).as_posix() for p in RESULTS.glob("*/*/config.yaml"))
    unversioned = [r for r in runs if "config_version" not in yaml.safe_load(_config_file(r).read_text())]
    in_results = [r for r in SAVED_SHAPES if not r.startswith("saved-configs/")]
    assert {_shape(r) for r in unversioned} == {_shape(r) for r in in_results}
    assert len({_shape(r) for r in SAVED_SHAPES}) == len(SAVED_SHAPES)


@pytest.mark.parametrize("run", sorted(SAVED_SHAPES))
def test_a_saved_config_of_every_earlier_shape_reads_as_before(run):
    saved = yaml.safe_load(_config_file(run).read_text())
    assert "config_version" not in saved  # saved before versions
    cfg = RunConfig.from_dict(saved)
    assert cfg.config_version == CONFIG_VERSION and _reading(cfg) == SAVED_SHAPES[run]
    assert RunConfig.from_dict(cfg.to_dict()) == cfg  # saved again, it reads the same


def test_migrations_are_ordered_and_each_adds_its_key_only_where_a_saved_config_lacks_it():
    from gaitforge.run.config import MIGRATIONS, migrate

    assert [m.to for m in MIGRATIONS] == list(range(1, CONFIG_VERSION + 1))
    now = resolve(None).to_dict()
    assert migrate(now) == now  # today's config: unchanged
    old = _unversioned(resolve(None))
    del old["task"]["rewards"]["retreat"], old["task"]["goal_obs_max"], old["champion_episodes"]
    new = migrate(old)
    assert new["config_version"] == CONFIG_VERSION and new["task"]["rewards"]["retreat"] == 0.0
    assert new["task"]["goal_obs_max"] == 0.0 and new["champion_episodes"] == 0
    assert new["curriculum"]["exam_episodes"] == 20  # present: kept
    # a config of version 2 has the retreat weight its day knew: step 2 is not applied again
    v2 = {**old, "config_version": 2}
    assert "retreat" not in migrate(v2)["task"]["rewards"] and migrate(v2)["champion_episodes"] == 0
    seed = _unversioned(resolve("seed"))
    del seed["task"]["kind"]
    assert migrate(seed)["task"]["kind"] == "seed"  # before the walking task: the seed's system
    ga = {"ga": {"mutate": False}}
    assert migrate(ga)["search"] == {"ga": {"mutate": False}} and "ga" not in migrate(ga)
    for bad in (-1, CONFIG_VERSION + 1, "1", True):
        with pytest.raises(ConfigError, match="config_version"):
            migrate({"config_version": bad})


def test_presets_are_named_typed_override_sets_with_their_help():
    from gaitforge.run.config import Preset

    for name, p in PRESETS.items():
        assert isinstance(p, Preset) and p.help, name
        resolve(name)  # every preset is a valid run
    with pytest.raises(ConfigError, match="unknown config key 'task.speed'"):
        Preset("typo", {"task": {"speed": 1.0}})


def test_the_slope_preset_is_walk_v2_on_the_slope_with_ramped_relief_and_more_time():
    slope, default = resolve("slope"), resolve("walk-v2")
    assert slope.world.kind == "slope" and slope.total_steps == default.total_steps
    lessons = [(x.distance, x.angle, x.radius, x.threshold) for x in slope.lesson_list()]
    assert lessons == [(x.distance, x.angle, x.radius, x.threshold) for x in default.lesson_list()]
    assert [x.relief for x in slope.lesson_list()] == [0.25, 0.5, 0.75, 1.0, 1.0]
    assert [x.time_limit for x in slope.lesson_list()] == [30.0, 30.0, 36.0, 40.0, 40.0]
    assert all(slope.episode_steps(i) <= slope.steps_per_individual for i in range(5))  # every episode can end
    a, b = slope.to_dict(), default.to_dict()
    assert {k for k in a if a[k] != b[k]} == {"world", "curriculum"}


def test_the_amphibious_preset_is_the_slope_presets_ramp_through_a_wading_pool():
    """The crossing of results/worlds' amphibious runs: a pool 0.4 m deep (its far bank over 4 m), its depth ramped
    as the slope's grade, with the slope's times."""
    amph, slope = resolve("amphibious"), resolve("slope")
    assert (amph.world.kind, amph.world.amphibious.depth, amph.world.amphibious.bank) == ("amphibious", 0.4, 4.0)
    assert amph.lesson_list() == slope.lesson_list() and [x.relief for x in amph.lesson_list()][0] == 0.25
    assert amph.world_model().graded  # so the ramp makes lesson 0 a pool of 0.1 m
    a, b = amph.to_dict(), slope.to_dict()
    assert {k for k in a if a[k] != b[k]} == {"world"}


def test_the_muscle_preset_is_walk_v2_with_reflex_driven_muscles():
    muscle, default = resolve("muscle"), resolve("walk-v2")
    assert (muscle.body.actuation, muscle.body.muscle_reflex_kp, muscle.body.muscle_reflex_kv) == ("muscle", 8.0, 0.8)
    a, b = muscle.to_dict(), default.to_dict()
    assert {k for k in a if a[k] != b[k]} == {"body"}
    assert {k for k in a["body"] if a["body"][k] != b["body"][k]} == {"actuation", "muscle_reflex_kp", "muscle_reflex_kv"}


def test_a_run_saved_before_config_versions_resumes_and_saves_todays_version(tmp_path, capsys):
    """The seed's system saved without config_version or the later keys (as results/seed-reproduction's runs are):
    train --resume reads it as the seed's run, trains on and writes the migrated config back."""
    from gaitforge.cli import main

    out = tmp_path / "old"
    sets = ["total_steps=1000", "round_steps=500", "population=4", "checkpoint_every=1", "ppo.minibatches=1"]
    assert main(["train", "--preset", "seed", "--threads", "1", "--no-progress", "--out", str(out),
                 *[a for s in sets for a in ("--set", s)]]) == 0, capsys.readouterr().err
    saved = yaml.safe_load((out / "config.yaml").read_text())
    for key in ("config_version", "champion_episodes"):
        del saved[key]
    del saved["task"]["goal_obs_max"], saved["curriculum"]["exam_episodes"]
    (out / "config.yaml").write_text(yaml.safe_dump(saved))
    read = RunConfig.from_dict(saved)
    assert read.task.kind == "seed" and read.champion_episodes == 0 and read.task.goal_obs_max == 0.0
    assert main(["train", "--resume", str(out), "--steps", "1500", "--threads", "1", "--no-progress"]) == 0
    rows = (out / "metrics.csv").read_text().splitlines()
    assert len(rows) == 1 + 3  # header and three rounds of 500 steps
    again = yaml.safe_load((out / "config.yaml").read_text())
    assert again["config_version"] == CONFIG_VERSION and again["total_steps"] == 1500
    assert RunConfig.from_dict(again) == RunConfig.from_dict({**saved, "total_steps": 1500})


def test_walk_v3_adds_two_drawn_bodies_and_a_longer_run_to_walk_v2_which_keeps_the_old_default():
    """walk-v2 is the default before drawn bodies (RunConfig's own values, which the world presets build on);
    walk-v3 draws 2 bodies near the default body a generation beside the 10 bred, for 2.5 M steps."""
    new, old = resolve("walk-v3").to_dict(), resolve("walk-v2").to_dict()
    assert old == RunConfig().to_dict()
    assert {k for k in new if new[k] != old[k]} == {"total_steps", "round_steps", "drawn_bodies"}
    cfg = resolve("walk-v3")
    assert (cfg.population, cfg.drawn_bodies.count, cfg.drawn_bodies.sigma, cfg.drawn_bodies.distribution) == \
        (10, 2, 0.2, "random")
    assert cfg.steps_per_individual == resolve("walk-v2").steps_per_individual == 1000  # the same rounds per body
    assert (cfg.generations, resolve("walk-v2").generations) == (209, 150)  # 2.5 M steps end in a whole round
    assert not cfg.drawn_bodies.curriculum  # the bred bodies alone pass the lessons, as in walk-v2


def test_the_default_is_walk_v3_with_the_generalists_target_speed_and_walk_v3_keeps_the_old_default():
    """The default differs from walk-v3 only in task.target_speed (0.7 m/s, the generalist's; walk-v3 keeps 1 m/s)."""
    new, old = resolve("default").to_dict(), resolve("walk-v3").to_dict()
    assert {k for k in new if new[k] != old[k]} == {"task"}
    assert {k for k in new["task"] if new["task"][k] != old["task"][k]} == {"target_speed"}
    assert (new["task"]["target_speed"], old["task"]["target_speed"]) == (0.7, 1.0)
    assert old["task"] == RunConfig().to_dict()["task"]
