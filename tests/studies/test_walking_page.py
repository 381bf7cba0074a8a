"""``gaitforge walking-results``: the walking study's page from the committed small files of results/walking."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from gaitforge.studies.walking import build_walking, load_study

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "results" / "walking"


@pytest.fixture()
def study(tmp_path):
    """A copy of results/walking without the policy files (no video is made here)."""
    dest = tmp_path / "walking"
    shutil.copytree(STUDY, dest, ignore=shutil.ignore_patterns("*.zip", "*.pkl"))
    return dest


def _page(src, tmp_path) -> str:
    out = build_walking(src, tmp_path / "docs" / "WALKING.md", video=False, log=lambda *a: None)
    return out.read_text()


def _verdict(page: str) -> str:
    return page.split("## Does evolution help?", 1)[1].split("\n##", 1)[0]


def _shift_lessons(run: Path, factor: float) -> None:
    """Scale the steps at which `run` entered each lesson (as if it had learned faster or slower)."""
    doc = json.loads((run / "lessons.json").read_text())
    for les in doc["lessons"]:
        les["step"] = int(les["step"] * factor)
    (run / "lessons.json").write_text(json.dumps(doc))


def test_every_run_has_its_row_and_the_medians_are_those_of_its_files(study, tmp_path):
    page = _page(study, tmp_path)
    runs = load_study(study)
    assert {r.arm for r in runs} >= {"co-evolution", "default body"}
    for r in runs:
        assert f"| `{r.name}` |" in page
        near = r.evals["near"]
        row = next(line for line in page.splitlines() if line.startswith(f"| `{r.name}` |"))
        assert f"{100 * near['arrivals']:.0f} % / {100 * near['falls']:.0f} %" in row
    budget = max(r.config["total_steps"] for r in runs)  # the study's runs; the default run (1.5 M) has its own table
    for arm in ("co-evolution", "default body"):
        steps = [r.entered(4)[0] for r in runs if r.arm == arm and r.entered(4) and r.config["total_steps"] == budget]
        row = next(line for line in page.splitlines() if line.startswith(f"| {arm} |"))
        assert f"{np.median(steps) / 1000:,.0f} k" in row.split("|")[6]  # the lesson 4 column


def test_the_verdict_follows_the_lesson_steps(study, tmp_path):
    verdict = _verdict(_page(study, tmp_path))
    budget = max(r.config["total_steps"] for r in load_study(study))
    runs = [r for r in load_study(study) if r.config["total_steps"] == budget]
    coevo = [r.entered(4)[0] for r in runs if r.arm == "co-evolution"]
    default = [r.entered(4)[0] for r in runs if r.arm == "default body"]
    if max(coevo) < min(default):
        assert "**Evolution helped: it learned faster.**" in verdict and "once in 20" in verdict
    # the default body made to learn faster than every co-evolving seed: no longer a win for evolution
    for r in runs:
        if r.arm == "default body":
            _shift_lessons(r.path, 0.9 * min(coevo) / max(default))
    verdict = _verdict(_page(study, tmp_path))
    assert "**Evolution did not help here: the default body learned faster.**" in verdict
    assert "Evolution helped" not in verdict


def _beyond(page: str) -> str:
    return page.split("## Beyond the lessons", 1)[1].split("\n##", 1)[0]


def test_judgements_beyond_the_lessons_have_a_row_per_run_that_has_them_and_no_table_without(study, tmp_path):
    runs = [r for r in load_study(study) if "far100" in r.evals]
    assert runs, "results/walking holds no eval-far100.json"
    section = _beyond(_page(study, tmp_path))
    for r in runs:
        row = next(line for line in section.splitlines() if line.startswith(f"| `{r.name}` |"))
        far, course = r.evals["far100"], r.evals.get("course10")
        drawn = r.config.get("drawn_bodies", {}).get("count", 0)
        assert row.split("|")[3].strip().startswith(f"{r.config['population']} bred" + (f" + {drawn} drawn" if drawn else ""))
        assert f"{100 * far['arrivals']:.0f} % / {100 * far['falls']:.0f} %" in row.split("|")[4]
        if course:
            assert f"{100 * course['courses_completed']:.0f} % ({course['waypoints_reached_mean']:.1f} goals)" in row
    assert "--goal-distance 100 --goal-angle 180" in section
    for name in ("eval-far100.json", "eval-course10.json", "eval-default.json"):
        for f in study.glob(f"*/{name}"):
            f.unlink()
    assert "## Beyond the lessons" not in _page(study, tmp_path)


def test_the_default_runs_table_names_each_runs_bodies_and_what_it_sets_otherwise_than_walk_v3(study, tmp_path):
    def row_of(name: str) -> list[str]:
        section = _page(study, tmp_path).split("## The default run", 1)[1].split("\n##", 1)[0]
        return next(line for line in section.splitlines() if line.startswith(f"| `{name}` |")).split("|")

    every = load_study(study)
    runs = [r for r in every if r.config["total_steps"] != max(x.config["total_steps"] for x in every)]
    v3 = [r for r in runs if r.config["total_steps"] == 2_500_000 and r.config["task"]["target_speed"] == 1.0]
    assert v3
    for r in runs:
        assert row_of(r.name)[4].strip() == f"{r.steps:,}"
    config = study / v3[0].name / "config.yaml"
    assert row_of(v3[0].name)[3].strip() == "–"
    config.write_text(config.read_text().replace("target_speed: 1.0", "target_speed: 0.7"))
    assert row_of(v3[0].name)[3].strip() == "`task.target_speed` 1 → 0.7"


def test_the_default_runs_arms_table_gives_each_arms_median_and_range_over_its_seeds(study, tmp_path):
    from gaitforge.studies import spread

    section = _page(study, tmp_path).split("Per arm, median", 1)[1].split("\n##", 1)[0]
    runs = [r for r in load_study(study) if r.name.startswith("main-command-drawn-s")]
    assert len(runs) >= 2
    row = next(line for line in section.splitlines() if line.startswith("| `main-command-drawn` |")).split("|")
    assert row[2].strip() == str(len(runs))
    assert row[6].strip() == spread([r.evals["default"]["arrivals"] for r in runs])
    walked = sum(r.evals["default"]["arrivals"] >= 0.8 for r in runs)
    assert row[7].strip() == f"{walked} of {len(runs)}"

    def meets(e) -> bool:
        near = e["near"]
        beyond = (e["far100"]["arrivals"], e["course10"]["courses_completed"], e["default"]["arrivals"])
        return near["arrivals"] >= 0.8 and near["falls"] <= 0.1 and near["label"] == "steps" and min(beyond) >= 0.8
    assert row[8].strip() == f"{sum(meets(r.evals) for r in runs)} of {len(runs)}"
    # a seed's default body made to walk moves the count
    low = min(runs, key=lambda r: r.evals["default"]["arrivals"])
    f = low.path / "eval-default.json"
    doc = json.loads(f.read_text())
    f.write_text(json.dumps({**doc, "arrivals": 1.0}))
    section = _page(study, tmp_path).split("Per arm, median", 1)[1].split("\n##", 1)[0]
    row = next(line for line in section.splitlines() if line.startswith("| `main-command-drawn` |")).split("|")
    assert row[7].strip() == f"{walked + (doc['arrivals'] < 0.8)} of {len(runs)}"
    low.evals["default"]["arrivals"] = 1.0
    assert row[8].strip() == f"{sum(meets(r.evals) for r in runs)} of {len(runs)}"
