"""``gaitforge sweep-report``'s numbers, on a sweep of hand-made runs: lesson entries over seeds, the mean lesson
over a run's steps, the late return, and the tables that compare settings for sample efficiency."""

import json
import math

import pytest

from gaitforge.run.store import METRIC_COLUMNS, RunDir
from gaitforge.sweep.store import SweepDir
from gaitforge.sweep.summary import late_return, mean_lesson, summarize, write_summary


def _rows(lessons: list[int], returns: list[float], per_gen: int = 1000) -> list[dict]:
    return [{**{c: 0.0 for c in METRIC_COLUMNS}, "generation": g, "steps": per_gen * (g + 1), "lesson": le,
             "episode_return_mean": ret, "fitness_mean": ret, "fitness_max": ret + 1, "episodes": 2}
            for g, (le, ret) in enumerate(zip(lessons, returns))]


def test_mean_lesson_weights_each_generation_by_its_steps():
    assert mean_lesson(_rows([1, 1, 2, 2], [0] * 4)) == 1.5
    assert mean_lesson(_rows([1, 2, 4, 4], [0] * 4)) == pytest.approx((1 + 2 + 4 + 4) / 4)
    rows = _rows([1, 3], [0, 0])
    rows[1]["steps"] = 4000  # a generation of 3,000 steps
    assert mean_lesson(rows) == pytest.approx((1 * 1000 + 3 * 3000) / 4000)


def test_late_return_is_the_mean_over_the_last_fifth_of_the_steps():
    rows = _rows([1] * 10, [float(i) for i in range(10)])
    assert late_return(rows) == pytest.approx((8 + 9) / 2)  # steps 9,000 and 10,000 are past 8,000
    rows[-1]["episode_return_mean"] = math.nan  # a generation without episodes counts for nothing
    assert late_return(rows) == 8.0
    assert late_return([]) is None


def _run(path, lessons, entries, returns):
    run = RunDir.create(path, {"seed": 0}, "tiny")
    for r in _rows(lessons, returns):
        run.append_generation(r, [{"generation": r["generation"], "reached_goal": 1}], {})
    run.write_lessons([{"lesson": le, "step": st} for le, st in entries])
    run.unlock()


@pytest.fixture
def sweep(tmp_path):
    d = tmp_path / "sw"
    d.mkdir()
    s = SweepDir(d)
    runs = [("a", 0, [1, 2, 3, 3], [(1, 0), (2, 1000), (3, 2000)], [0, 1, 2, 3]),
            ("a", 1, [1, 1, 2, 2], [(1, 0), (2, 2000)], [0, 1, 2, 5]),
            ("b", 0, [1, 1, 1, 1], [(1, 0)], [0, 0, 0, 0]),
            ("b", 1, [1, 1, 1, 2], [(1, 0), (2, 3000)], [0, 0, 0, 1])]
    for setting, seed, lessons, entries, returns in runs:
        _run(d / f"{setting}-s{seed}", lessons, entries, returns)
    s.write_meta(None, {"preset": "tiny", "seeds": [0, 1]},
                 [{"name": f"{st}-s{sd}", "setting": st, "seed": sd} for st, sd, *_ in runs])
    return s


def test_summary_compares_settings_over_seeds(sweep):
    s = summarize(sweep)["settings"]
    a, b = s["a"], s["b"]
    assert a["lessons"]["2"] == {"n": 2, "median": 1500.0, "min": 1000.0, "max": 2000.0}
    assert a["lessons"]["3"]["n"] == 1 and a["lessons"]["3"]["median"] is None  # one seed of two: not reached
    assert b["lessons"]["2"] == {"n": 1, "median": None, "min": 3000.0, "max": 3000.0}
    assert a["mean_lesson"]["median"] == pytest.approx((9 / 4 + 6 / 4) / 2)
    assert a["late_return"] == {"n": 2, "median": 4.0, "min": 3.0, "max": 5.0}
    assert b["late_return"]["median"] == 0.5 and a["arrivals"]["median"] == 4


def test_the_report_has_a_row_per_setting_and_one_per_seed(sweep, tmp_path):
    paths = write_summary(sweep.path, tmp_path / "out")
    assert sorted(p.name for p in paths) == ["curves-a.png", "curves-b.png", "summary.json", "summary.md"]
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "| a | 2 (0) | 1,500 (1,000–2,000), 2/2 | not reached, 1/2 | 4 | " in md
    assert "| a | 0 | 1,000 | 2,000 | 2.25 | 3.0 |" in md and "| b | 0 | - | - | 1.00 | 0.0 |" in md
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["settings"]["b"]["mean_lesson"]["max"] == 1.25
