"""``gaitforge collect --eval`` then ``gaitforge worlds-results``: the worlds and plans page from collected small files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gaitforge.cli import main
from gaitforge.world.kinds import WORLD_KINDS

ROOT = Path(__file__).resolve().parents[2]
PACKAGE_PLANS = sorted(p.stem for p in (ROOT / "src" / "gaitforge" / "body" / "plans").glob("[!_]*.py"))


@pytest.fixture(scope="module")
def collected(tiny_run, tmp_path_factory):
    dest = tmp_path_factory.mktemp("worlds")
    assert main(["collect", "--eval", str(tiny_run), "--out", str(dest)]) == 0
    return dest


def test_collect_copies_the_small_files_and_evaluates(collected, tiny_run):
    run = collected / tiny_run.name
    for name in ("run.json", "config.yaml", "metrics.csv", "lessons.json", "best/genome.json",
                 "best/history.jsonl", "best/policy.zip", "best/vecnormalize.pkl"):
        assert (run / name).is_file(), name
    doc = json.loads((run / "eval-near.json").read_text())
    assert doc["episodes"] == 30 and doc["goal_distance_m"] == 15.0 and 0.0 <= doc["arrivals"] <= 1.0
    assert not (run / "eval-far.json").exists()  # only with --far


def test_collect_refuses_what_is_not_a_run(tmp_path, one_line_error):
    assert "(no run.json)" in one_line_error(["collect", "--eval", tmp_path, "--out", tmp_path / "d"])
    assert not (tmp_path / "d").exists()


def test_the_page_shows_every_world_and_plan_and_the_runs(run_cli, collected, tiny_run, tmp_path):
    (collected / "NOTES.md").write_text("The biped stood but did not walk.\n")
    out = tmp_path / "docs" / "WORLDS.md"
    run_cli("worlds-results", collected, "--out", out, check=True, timeout=900)
    page = out.read_text()
    figs = out.parent / "worlds"
    for kind in WORLD_KINDS:
        assert f"| `{kind}` |" in page and (figs / f"{kind}.png").stat().st_size > 1000
    for plan in PACKAGE_PLANS:  # known_plans() of this process may hold the plug-in tests' toy plans
        assert f"| `{plan}` |" in page and (figs / f"plan_{plan}.png").stat().st_size > 1000
    doc = json.loads((collected / tiny_run.name / "eval-near.json").read_text())
    row = next(line for line in page.splitlines() if line.startswith(f"| `{tiny_run.name}` |"))
    assert "| flat | quadruped | today's | – |" in row and f"{100 * doc['arrivals']:.0f} %" in row  # flat: no relief
    champ = json.loads((collected / tiny_run.name / "best" / "champion.json").read_text())
    arrivals = next(b["arrivals"] for b in champ["bodies"] if b["id"] == champ["champion"])
    assert f"| champion ({arrivals}/4) |" in row  # best/ is the run's champion, and the page says so
    assert "## What was tried" in page and "The biped stood but did not walk." in page
    assert (figs / f"{tiny_run.name}.mp4").stat().st_size > 1000  # the kept policy's video


def test_the_relief_column_reads_each_runs_lessons():
    """Committed rough runs: a ramp arm's lessons ramp the relief, a spread arm's draw it in a range; a run saved
    before the keys has 1 in every lesson; a flat run has none."""
    from gaitforge.studies.worlds import _run_row

    worlds = ROOT / "results" / "worlds"
    names = ("rough-ramp50-s0", "rough-spread05-s0", "rough-s0", "hexapod-s1")
    relief = {name: _run_row(worlds / name)[4] for name in names}
    assert relief == {"rough-ramp50-s0": "0.5-0.75-1-1-1", "rough-spread05-s0": "-".join(["0.5…1"] * 5),
                      "rough-s0": "1-1-1-1-1", "hexapod-s1": "–"}
    task = {name: _run_row(worlds / name)[3] for name in ("rough-s0", "rough-retreat0-s0", "muscle-s0")}
    assert task == {"rough-s0": "today's", "rough-retreat0-s0": "today's, no retreat term",
                    "muscle-s0": "before retreat and exams"}
    assert _run_row(worlds / "rough-scan-s0")[3] == "today's, height scan"
    best = {name: _run_row(worlds / name)[8] for name in ("rough-s0", "rough-ramp50-s0")}
    assert best["rough-s0"].startswith("champion (") and best["rough-ramp50-s0"] == "fittest"
