"""benchmarks/sample_efficiency.py: config parsing, lesson arithmetic, and a real two-config tiny sweep."""

import importlib.util
import json
import sys
from pathlib import Path

import pytest

_PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "sample_efficiency.py"
_spec = importlib.util.spec_from_file_location("sample_efficiency", _PATH)
se = importlib.util.module_from_spec(_spec)
sys.modules["sample_efficiency"] = se  # dataclasses look their module up there
_spec.loader.exec_module(se)


def test_parse_config():
    c = se.parse_config("epochs3=ppo.n_epochs=3,ppo.minibatches=2")
    assert c.name == "epochs3" and c.overrides == ["ppo.n_epochs=3", "ppo.minibatches=2"]
    assert se.parse_config("base=").overrides == []
    # a comma inside a list value does not split it
    c = se.parse_config("small=ppo.net_arch=[128,128],ppo.n_epochs=2")
    assert c.overrides == ["ppo.net_arch=[128,128]", "ppo.n_epochs=2"]
    for bad in ("noequals", "=ppo.n_epochs=3", "a b=x=1", "a=ppo.n_epochs"):
        with pytest.raises(ValueError):
            se.parse_config(bad)


def test_lesson_progress_is_the_step_weighted_mean_lesson():
    assert se._lesson_progress([(0, 1)], 1000) == 1.0
    assert se._lesson_progress([(0, 1), (500, 2)], 1000) == 1.5
    assert se._lesson_progress([(0, 1), (250, 2), (750, 4)], 1000) == pytest.approx(0.25 + 1.0 + 1.0)


def test_bad_configs_exit_2_in_one_line(capsys, tmp_path):
    assert se.main(["--configs", "x", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --configs 'x'")
    assert se.main(["--configs", "a=", "a=ppo.n_epochs=1", "--out", str(tmp_path)]) == 2
    assert se.main(["--configs", "a=", "--summary-only", "--seeds", "0", "--out", str(tmp_path)]) == 2
    assert "error:" in capsys.readouterr().err
    assert se.main(["--configs", "a=ppo.n_epochs=0", "--preset", "tiny", "--steps", "500", "--seeds", "0",
                    "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()  # checked before anything starts
    assert len(err) == 1 and "run a-s0: ppo.n_epochs=0: must be >= 1" in err[0]


def test_a_foreign_directory_where_a_run_goes_is_refused_and_kept(tmp_path, capsys):
    d = tmp_path / "a-s0"
    d.mkdir(parents=True)
    (d / "notes.txt").write_text("mine")
    assert se.main(["--configs", "a=", "--preset", "tiny", "--steps", "500", "--seeds", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is not a gaitforge run" in err[0] and "move it away" in err[0]
    assert (d / "notes.txt").read_text() == "mine"


def test_tiny_sweep_is_deterministic_and_reuses_finished_runs(tmp_path, capsys):
    argv = ["--preset", "tiny", "--steps", "1000", "--seeds", "0", "1", "--configs", "a=", "b=",
            "--out", str(tmp_path)]
    assert se.main(argv) == 0
    s = json.loads((tmp_path / "efficiency.json").read_text())
    assert set(s["configs"]) == {"a", "b"}
    for seed in ("0", "1"):
        a, b = s["configs"]["a"]["seeds"][seed], s["configs"]["b"]["seeds"][seed]
        assert a["steps"] == b["steps"] >= 1000  # whole rounds
        assert a["curve"] == b["curve"]  # same config, same seed, separate processes: same numbers
        assert 0.0 <= a["lesson_progress"] <= a["final_lesson"]
    assert s["configs"]["a"]["seeds"]["0"]["curve"] != s["configs"]["a"]["seeds"]["1"]["curve"]
    for f in ("efficiency.md", "lessons.png", "returns.png", "summary.md", "runs.md"):  # the last two: the sweep's
        assert (tmp_path / f).stat().st_size > 100
    metrics = tmp_path / "a-s0" / "metrics.csv"
    before = metrics.read_bytes()
    capsys.readouterr()
    assert se.main(argv) == 0  # a second call trains nothing
    assert "all 4 runs finished" in capsys.readouterr().out
    assert metrics.read_bytes() == before

    # The same NAME asked for another setting: refused in one line, nothing touched.
    bad = ["--preset", "tiny", "--steps", "1000", "--seeds", "0", "--configs", "a=ppo.n_epochs=1",
           "--out", str(tmp_path)]
    assert se.main(bad) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "was trained with ppo.n_epochs=5, not 1" in err[0]
    assert metrics.read_bytes() == before
    # More steps: the finished runs are extended, and the summary covers what was asked.
    assert se.main(argv[:3] + ["2000"] + argv[4:]) == 0
    s2 = json.loads((tmp_path / "efficiency.json").read_text())
    assert s2["configs"]["a"]["seeds"]["0"]["steps"] >= 2000
    assert s2["configs"]["a"]["seeds"]["0"]["curve"][:len(a["curve"])] == s["configs"]["a"]["seeds"]["0"]["curve"]
    assert se.main(argv) == 0  # asked for fewer again: summarised up to 1,000 (whole rounds), nothing trained
    s3 = json.loads((tmp_path / "efficiency.json").read_text())
    assert s3["configs"]["a"]["seeds"]["0"]["curve"] == s["configs"]["a"]["seeds"]["0"]["curve"]
