"""The sweep file: parsing, checks (one line each), expansion into named runs; the shipped sweep files."""

import pytest
import yaml

from gaitforge.errors import UserError
from gaitforge.run.config import legacy_keys, resolve
from gaitforge.sweep.spec import check_runs, load_spec, spec_from_dict

from sweep_helpers import ROOT


def _spec(d):
    return spec_from_dict(d, "s.yaml")


def test_tiny_sweep_is_two_settings_by_two_seeds_of_the_tiny_preset():
    spec = load_spec(ROOT / "sweeps" / "tiny.yaml")
    runs = check_runs(spec, "tiny.yaml")
    assert [r.name for r, _ in runs] == ["n_epochs3-s0", "n_epochs1-s0", "n_epochs3-s1", "n_epochs1-s1"]
    for r, cfg in runs:
        assert cfg == resolve("tiny", None, r.sets, {"seed": r.seed}).to_dict()
        assert cfg["population"] == 4 and cfg["ppo"]["n_epochs"] == int(r.setting[-1])
    assert runs[1][0].train_args("D/x") == ["--preset", "tiny", "--set", "ppo.n_epochs=1", "--seed", "0",
                                           "--out", "D/x"]
    # --steps replaces every run's total steps
    assert {cfg["total_steps"] for _, cfg in check_runs(load_spec(ROOT / "sweeps" / "tiny.yaml", 800), "t")} == {800}


def _same_where_both_have(want, have, path=""):
    """Every key of a committed config.yaml (`have`) has the sweep's value (checkpoint_every aside)."""
    for k, v in have.items():
        if isinstance(v, dict):
            _same_where_both_have(want[k], v, f"{path}{k}.")
        elif f"{path}{k}" != "checkpoint_every":
            assert want[k] == v, (path + k, want[k], v)


def test_seed_reproduction_sweep_is_the_sixteen_runs_of_results_seed_reproduction():
    """Same names as the committed runs, the train arguments they were started with, and every key of
    their config.yaml the same (checkpoint_every aside: 1 then, 5 now; it does not change results)."""
    spec = load_spec(ROOT / "sweeps" / "seed-reproduction.yaml")
    runs = check_runs(spec, "seed-reproduction.yaml")
    committed = sorted(d.name for d in (ROOT / "results" / "seed-reproduction").iterdir() if d.is_dir())
    assert len(runs) == 16 and sorted(r.name for r, _ in runs) == committed
    # the order they were started in: seed, mode, then models 3 4 2 1
    assert [r.name for r, _ in runs[:5]] == ["seed-model3-joint_motor-s0", "seed-model4-joint_motor-s0",
                                            "seed-model2-joint_motor-s0", "seed-model1-joint_motor-s0",
                                            "seed-model3-limb_torque-s0"]

    for r, cfg in runs:
        model, mode, seed = r.name.rsplit("-", 2)
        assert r.train_args("OUT") == ["--preset", model, "--set", f"body.actuation={mode}", "--seed", seed[1:],
                                       "--out", "OUT"]
        have = yaml.safe_load((ROOT / "results" / "seed-reproduction" / r.name / "config.yaml").read_text())
        _same_where_both_have(cfg, legacy_keys(have))  # (their ga: section is today's search.ga)
        run_json = (ROOT / "results" / "seed-reproduction" / r.name / "run.json").read_text()
        assert f'"preset": "{model}"' in run_json


def test_walking_sweep_is_the_walking_study_of_results_walking():
    """coevo and default-body (no mutation) over seeds 0-2 at 3 M steps on the default preset (exams on):
    the committed runs of results/walking under the same names, with every key of their config.yaml."""
    runs = check_runs(load_spec(ROOT / "sweeps" / "walking.yaml"), "walking.yaml")
    assert [r.name for r, _ in runs] == [f"{s}-s{k}" for k in (0, 1, 2) for s in ("coevo", "default-body")]
    arms = [d for d in sorted((ROOT / "results" / "walking").iterdir()) if d.name.startswith(("coevo-", "default-body-"))]
    committed = [d for d in arms if d.name in {r.name for r, _ in runs}]
    assert arms and committed == arms  # every committed run of the study's two arms is one of the sweep's
    by_name = dict((r.name, cfg) for r, cfg in runs)
    for d in committed:
        cfg = by_name[d.name]
        assert cfg["task"]["kind"] == "walk" and cfg["search"]["ga"]["mutate"] == d.name.startswith("coevo")
        assert cfg["curriculum"]["exam_episodes"] > 0 and cfg["task"]["rewards"]["retreat"] > 0
        # the lessons' relief and its spread came later (saved configs without them read 1 and 0); flat ground
        # has none to scale
        assert cfg["world"]["kind"] == "flat"
        cfg["curriculum"]["lessons"] = [{k: v for k, v in les.items() if k not in ("relief", "relief_spread")}
                                        for les in cfg["curriculum"]["lessons"]]
        _same_where_both_have(cfg, legacy_keys(yaml.safe_load((d / "config.yaml").read_text())))


def test_settings_list_grid_templates_and_value_names():
    s = _spec({"preset": "tiny", "seeds": [3], "set": {"ga.mutation_rate": 0.2},
               "settings": [{"name": "base"}, {"name": "lt", "set": ["body.actuation=limb_torque"]},
                            {"name": "m4", "preset": "seed-model4", "set": {"ppo.net_arch": [64, 64]}}]})
    runs = s.runs()
    assert [(r.name, r.preset, r.sets) for r in runs] == [
        ("base-s3", "tiny", ["ga.mutation_rate=0.2"]),
        ("lt-s3", "tiny", ["ga.mutation_rate=0.2", "body.actuation=limb_torque"]),
        ("m4-s3", "seed-model4", ["ga.mutation_rate=0.2", "ppo.net_arch=[64, 64]"])]
    assert runs[2].resolve().ppo.net_arch == [64, 64] and runs[2].resolve().search.ga.mutate is False
    g = _spec({"seeds": [0], "grid": {"ppo.net_arch": [[128, 128]], "ppo.learning_rate": [3e-4, 1e-3],
                                      "body.actuation": ["joint_motor"]}})
    assert [r.name for r in g.runs()] == ["net_arch128x128-learning_rate0.0003-joint_motor-s0",
                                          "net_arch128x128-learning_rate0.001-joint_motor-s0"]
    assert g.runs()[1].resolve().ppo.learning_rate == 1e-3
    t = _spec({"seeds": [0, 1], "grid": {"body.actuation": ["joint_motor"], "preset": ["tiny", "default"]},
               "name": "{preset}-{body.actuation}"})
    assert [r.name for r in t.runs()] == ["tiny-joint_motor-s0", "default-joint_motor-s0",
                                          "tiny-joint_motor-s1", "default-joint_motor-s1"]
    assert _spec({"seeds": [0], "preset": "tiny"}).runs()[0].name == "tiny-s0"  # no grid: the base alone


@pytest.mark.parametrize("d, needle", [
    ({"seeds": [0], "bogus": 1}, "s.yaml: unknown key 'bogus'"),
    ({"preset": "tiny"}, "needs 'seeds'"),
    ({"seeds": []}, "must be a non-empty list of seeds"),
    ({"seeds": [0, 0]}, "must be distinct"),
    ({"seeds": [-1]}, "seeds=-1: must be a whole number in [0, 4294967295]"),
    ({"seeds": [0], "grid": {}}, "the grid is empty"),
    ({"seeds": [0], "grid": {"ppo.n_epochs": []}}, "the grid is empty: grid key 'ppo.n_epochs' has no values"),
    ({"seeds": [0], "grid": {"seed": [1, 2]}}, "seeds go in 'seeds'"),
    ({"seeds": [0], "grid": {"a": [1]}, "settings": [{"name": "x"}]}, "either 'grid' or 'settings'"),
    ({"seeds": [0], "settings": [{"name": "x"}, {"name": "x"}]}, "two settings are named 'x'"),
    ({"seeds": [0], "settings": [{"name": "a/b"}]}, "settings[0].name='a/b'"),
    ({"seeds": [0], "settings": [{"name": "a", "sets": []}]}, "settings[0]: unknown key 'sets'"),
    ({"seeds": [0], "grid": {"a": [1, 2]}, "name": "{b}"}, "must be a template of grid keys"),
    ({"seeds": [0], "steps": 0}, "steps=0"),
    ({"seeds": [0], "set": [3]}, "must be a list of KEY=VALUE strings"),
])
def test_bad_sweep_files_are_one_line_errors(d, needle):
    with pytest.raises(UserError) as e:
        _spec(d)
    assert needle in str(e.value) and "\n" not in str(e.value)


@pytest.mark.parametrize("d, needle", [
    ({"seeds": [0], "preset": "nope"}, "run nope-s0: unknown preset 'nope'"),
    ({"seeds": [0], "grid": {"preset": ["tiny", "nope"]}}, "run nope-s0: unknown preset 'nope'"),
    ({"seeds": [0], "grid": {"bogus.key": [1]}}, "unknown config key 'bogus'"),
    ({"seeds": [0], "grid": {"ga.mutation_rate": [0.5, 2]}}, "ga.mutation_rate=2"),
])
def test_every_run_config_is_checked_before_anything_starts(d, needle):
    with pytest.raises(UserError) as e:
        check_runs(_spec(d), "s.yaml")
    assert needle in str(e.value) and "\n" not in str(e.value)


def test_a_folder_of_only_this_sweeps_runs_is_adopted_anything_else_refused(tmp_path):
    """A folder of runs trained one by one under the sweep's names, as runs/seed-reproduction was: adopted."""
    from gaitforge.sweep.store import SweepDir

    (tmp_path / "a-s0").mkdir()
    (tmp_path / "a-s0" / "run.json").write_text('{"format": "gaitforge.run"}')
    (tmp_path / ".claims").mkdir()  # hidden: ignored
    SweepDir.check_new_or_ours(tmp_path, ["a-s0", "a-s1"])
    (tmp_path / "b-s0").mkdir()
    with pytest.raises(UserError, match="is not a sweep directory"):
        SweepDir.check_new_or_ours(tmp_path, ["a-s0", "a-s1"])
    (tmp_path / "b-s0").rmdir()
    (tmp_path / "a-s1").mkdir()
    (tmp_path / "a-s1" / "notes.txt").write_text("mine")
    with pytest.raises(UserError, match="a-s1 is not a gaitforge run"):
        SweepDir.check_new_or_ours(tmp_path, ["a-s0", "a-s1"])


def test_ppo_epochs_sweep_compares_four_ppo_settings_of_the_seed_preset_over_six_seeds():
    runs = check_runs(load_spec(ROOT / "sweeps" / "ppo-epochs.yaml"), "ppo-epochs.yaml")
    assert len(runs) == 24 and {cfg["total_steps"] for _, cfg in runs} == {1_000_000}
    got = {r.setting: (cfg["ppo"]["n_epochs"], cfg["ppo"]["net_arch"]) for r, cfg in runs}
    assert got == {"epochs5-net256": (5, [256, 256]), "epochs3-net256": (3, [256, 256]),
                   "epochs2-net256": (2, [256, 256]), "epochs3-net128": (3, [128, 128])}
    assert {cfg["task"]["kind"] for _, cfg in runs} == {"seed"}  # the preset the choice was made on
