"""Fast checks of ``gaitforge bench``: the paired physics stage, the sandwich order, the table, the CLI."""

import math

import pytest

from gaitforge import bench
from gaitforge.cli import main as cli_main


def test_physics_stage_pairs_windows():
    r = bench.stage_physics(2, 500.0, windows=3, window_s=0.05)
    raw, bat = r["raw2"], r["batched"]
    for v in (raw["steps_per_s"], raw["physics_steps_per_s"], bat["steps_per_s"], bat["vs_raw_median"]):
        assert math.isfinite(v) and v > 0
    assert len(raw["windows_steps_per_s"]) == len(bat["windows_steps_per_s"]) == len(bat["vs_raw_windows"]) == 3
    assert bat["vs_raw_min"] <= bat["vs_raw_median"] <= bat["vs_raw_max"]
    assert bat["vs_raw_windows"] == pytest.approx(
        [b / a for a, b in zip(raw["windows_steps_per_s"], bat["windows_steps_per_s"])])


def test_env_stage_compares_one_env_with_a_raw_loop_on_its_model():
    r = bench.stage_env(500.0, steps=200, repeats=2)
    assert len(r["runs_steps_per_s"]) == len(r["raw_runs_steps_per_s"]) == 2
    assert r["steps_per_s"] > 0 and r["raw_steps_per_s"] > 0 and r["episode_steps"] >= 1
    assert r["vs_raw"] == pytest.approx(r["steps_per_s"] / r["raw_steps_per_s"])
    assert r["python_us"] == pytest.approx(1e6 * (1 / r["steps_per_s"] - 1 / r["raw_steps_per_s"]))


def _fake_stage(calls: list[str]):
    def run(name: str, p: int, steps: int, torque: float, windows: int) -> dict:
        calls.append(name)
        if name == "physics":
            return {"raw2": {"steps_per_s": 10.0, "physics_steps_per_s": 40.0, "windows_steps_per_s": [10.0] * windows},
                    "batched": {"steps_per_s": 6.0, "windows_steps_per_s": [6.0] * windows, "vs_raw_median": 0.6,
                                "vs_raw_min": 0.6, "vs_raw_max": 0.6, "vs_raw_windows": [0.6] * windows},
                    "windows": windows, "window_s": 1.0, "peak_mb": 100.0}
        return {"steps_per_s": 2.0 * calls.count(name), "peak_mb": 50.0 + len(calls)}
    return run


def test_run_all_sandwiches_train_around_sb3(monkeypatch):
    calls: list[str] = []
    monkeypatch.setattr(bench, "_run_stage", _fake_stage(calls))
    res = bench.run_all(2, 100, 500.0, bench.STAGES, windows=4)
    assert calls == ["physics", "train", "sb3", "train", "env"]
    assert list(res) == ["raw2", "batched", "train", "sb3", "env"]
    assert res["train"]["runs_steps_per_s"] == [2.0, 4.0] and res["train"]["steps_per_s"] == 3.0
    assert res["train"]["peak_mb"] == 54.0
    assert res["raw2"]["peak_mb"] == res["batched"]["peak_mb"] == 100.0
    assert len(res["batched"]["vs_raw_windows"]) == 4


def test_only_maps_user_stage_names(monkeypatch):
    calls: list[str] = []
    monkeypatch.setattr(bench, "_run_stage", _fake_stage(calls))
    assert set(bench.run_all(2, 100, 500.0, ["batched"])) == {"raw2", "batched"}
    assert bench.run_all(2, 100, 500.0, ["train"])["train"]["runs_steps_per_s"] == [2.0]
    assert calls == ["physics", "train"]


@pytest.mark.parametrize("given, expect", [([], None), (["--torque", "500"], 500.0)])
def test_bench_bodies_are_a_default_runs_unless_told(monkeypatch, capsys, given, expect):
    from gaitforge.run.config import resolve

    seen: list[float] = []

    def run(name: str, p: int, steps: int, torque: float, windows: int) -> dict:
        seen.append(torque)
        return _fake_stage([])(name, p, steps, torque, windows)

    monkeypatch.setattr(bench, "_run_stage", run)
    assert bench.main([*given, "--only", "train"]) == 0
    default = resolve(None).body.torque_multiplier
    assert default == 250.0 and seen == [expect if expect is not None else default]


def test_format_table_synthetic():
    res = {"raw2": {"steps_per_s": 10.0, "physics_steps_per_s": 40.0, "windows_steps_per_s": [9.0, 11.0],
                    "peak_mb": 100.0, "windows": 2, "window_s": 1.0},
           "batched": {"steps_per_s": 6.0, "windows_steps_per_s": [5.0, 7.0], "vs_raw_median": 0.6,
                       "vs_raw_min": 0.55, "vs_raw_max": 0.65, "vs_raw_windows": [0.55, 0.65], "peak_mb": 100.0},
           "train": {"steps_per_s": 3.0, "runs_steps_per_s": [2.0, 4.0], "peak_mb": 60.0},
           "sb3": {"steps_per_s": 1.5, "peak_mb": 70.0},
           "env": {"steps_per_s": 800.0, "raw_steps_per_s": 1000.0, "vs_raw": 0.8, "python_us": 250.0,
                   "episode_steps": 40, "peak_mb": 80.0}}
    t = bench.format_table(res)
    lines = t.splitlines()
    assert lines[0].split() == ["stage", "control", "steps/s", "vs", "limit", "vs", "SB3", "vs", "seed", "peak", "MB"]
    assert bench.LABELS["batched"] in lines[2] and " 0.60 " in lines[2] and " 4.00 " in lines[2]
    assert bench.LABELS["train"] in lines[3] and " 2.00 " in lines[3]  # train mean 3.0 vs sb3 1.5
    assert "median 0.600" in t and "min-max 0.550-0.650" in t
    assert "2, 4 steps/s" in t and "share one process" in t
    assert lines[-1] == (f"{bench.LABELS['env']}: 800 control steps/s, 0.80 of a raw mj_step loop on its model "
                         "(1,000); 250 us of Python and numpy per step (episodes of 40 steps under random actions)")


@pytest.mark.parametrize("run", [lambda a: bench.main(a), lambda a: cli_main(["bench", *a])])
@pytest.mark.parametrize("bad", [["--windows", "0"], ["--population", "0"], ["--population", "1"],
                                 ["--population", "x"],
                                 ["--steps", "10"], ["--torque", "nan"], ["--torque", "-5"]])
def test_bad_numbers_exit_2_naming_the_flag(run, bad, capsys):
    with pytest.raises(SystemExit) as e:
        run([*bad, "--only", "raw2"])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert bad[0] in err and "Traceback" not in err and len(err.strip().splitlines()[-1]) < 200


def test_a_failing_stage_is_one_line_and_exit_1(monkeypatch, capsys):
    """A stage process that dies (here: a real subprocess given a population it refuses) ends the
    bench with its last line, after the progress lines, not a traceback."""
    monkeypatch.setattr(bench, "_whole", lambda least: int)  # let --population 1 through argparse
    ap = bench.argparse.ArgumentParser()
    bench._add_args(ap)
    rc = bench._execute(ap.parse_args(["--population", "1", "--only", "train", "--steps", "1000"]))
    err = capsys.readouterr().err
    last = err.strip().splitlines()[-1]
    assert rc == 1 and "stage train failed" in last and "--population" in last and "at least 2" in last
    assert "Traceback" not in err
