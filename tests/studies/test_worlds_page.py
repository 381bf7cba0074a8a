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
    from gaitforge.studies.worlds import Run, _run_row as row_of

    worlds = ROOT / "results" / "worlds"

    def _run_row(path):
        return row_of(Run.load(path))

    names = ("rough-ramp50-s0", "rough-spread05-s0", "rough-s0", "hexapod-s1")
    relief = {name: _run_row(worlds / name)[4] for name in names}
    assert relief == {"rough-ramp50-s0": "0.5-0.75-1-1-1", "rough-spread05-s0": "-".join(["0.5…1"] * 5),
                      "rough-s0": "1-1-1-1-1", "hexapod-s1": "–"}
    task = {name: _run_row(worlds / name)[3] for name in ("rough-s0", "rough-retreat0-s0", "muscle-s0")}
    assert task == {"rough-s0": "today's", "rough-retreat0-s0": "today's, no retreat term", "muscle-s0": "today's"}
    assert _run_row(worlds / "rough-scan-s0")[3] == "today's, height scan"
    best = {name: _run_row(worlds / name)[8] for name in ("rough-s0", "rough-ramp50-s0")}
    assert best["rough-s0"].startswith("champion (") and best["rough-ramp50-s0"] == "fittest"


def _synthetic_run(root: Path, name: str, arrivals: float, sets: tuple[str, ...] = (), lesson: int = 0,
                   speed: float = 0.5, label: str = "steps") -> Path:
    """A run folder with the small files the page reads, its figures made up (no training)."""
    import yaml

    from gaitforge.run.config import resolve
    from gaitforge.run.store import METRIC_COLUMNS

    run = root / name
    run.mkdir(parents=True)
    (run / "config.yaml").write_text(yaml.safe_dump(resolve("walk-v2", sets=["world.kind=rough", *sets]).to_dict()))
    (run / "run.json").write_text(json.dumps({"format": "gaitforge.run", "version": 1, "status": "finished"}))
    row = {**dict.fromkeys(METRIC_COLUMNS, 0), "steps": 1_500_000, "lesson": lesson, "wall_time": 600}
    (run / "metrics.csv").write_text(",".join(METRIC_COLUMNS) + "\n" + ",".join(str(row[c]) for c in METRIC_COLUMNS) + "\n")
    lessons = [{"lesson": i, "step": 1_000_000 + 100_000 * i if i else 0} for i in range(lesson + 1)]
    (run / "lessons.json").write_text(json.dumps({"lessons": lessons}))
    (run / "eval-near.json").write_text(json.dumps({
        "episodes": 30, "goal_distance_m": 15.0, "goal_angle_deg": 30.0, "arrivals": arrivals, "falls": 1 - arrivals,
        "speed_to_goal_mps": speed, "label": label}))
    return run


def _summary(root: Path, tmp_path: Path) -> str:
    from gaitforge.studies.worlds import Run, summary_blocks, world_kinds

    runs = [Run.load(p) for p in sorted(root.iterdir())]
    return "\n".join(summary_blocks(runs, world_kinds(), tmp_path / "figs"))


def _row(page: str, arm: str, section: str = "## Trained worlds and plans") -> list[str]:
    part = page.split(section, 1)[1].split("\n## ", 1)[0]
    line = next(x for x in part.splitlines() if x.startswith(f"| **`{arm}`** |") or x.startswith(f"| `{arm}` |"))
    return [c.strip() for c in line.strip("|").split("|")]


def test_runs_group_into_arms_by_their_name_less_the_seed():
    from gaitforge.studies.worlds import arm_name

    assert [arm_name(n) for n in ("rough-s3", "rough-ramp25-s1", "rough-s0-3M", "biped-v06-s12", "odd")] == [
        "rough", "rough-ramp25", "rough-3M", "biped-v06", "odd"]


def test_two_seeds_of_an_arm_are_one_row_of_medians_and_ranges(tmp_path):
    root = tmp_path / "runs"
    _synthetic_run(root, "rough-s0", 0.6, ("seed=0",), lesson=0, speed=0.4)
    _synthetic_run(root, "rough-s1", 1.0, ("seed=1",), lesson=2, speed=0.8)
    page = _summary(root, tmp_path)
    assert page.count("| **`rough`** |") == 1 and "| `rough-s" not in page  # no row of its own per seed
    cells = _row(page, "rough")
    # seeds, walk, arrivals, falls, speed, last lesson, entered at, gait
    assert cells[5:] == ["2", "1 of 2", "80 % (60 %–100 %)", "20 % (0 %–40 %)", "0.60 (0.40–0.80)", "1 (0–2)",
                         "1.20", "steps"]
    assert "## Experiments" not in page  # no arm but the default


def test_an_arm_with_a_suffix_is_an_experiment_with_what_its_config_changes(tmp_path):
    root = tmp_path / "runs"
    _synthetic_run(root, "rough-s0", 0.9, ("seed=0",))
    _synthetic_run(root, "rough-e3-s0", 0.5, ("seed=0", "ppo.n_epochs=3"), label="fell")
    _synthetic_run(root, "rough-e3-s1", 0.7, ("seed=1", "ppo.n_epochs=3"), label="steps")
    _synthetic_run(root, "rough-s0-3M", 1.0, ("seed=0", "total_steps=3000000"))
    page = _summary(root, tmp_path)
    main = page.split("## Experiments")[0]
    assert "rough-e3" not in main and "rough-3M" not in main and _row(page, "rough")[5:8] == ["1", "1 of 1", "90 %"]
    e3 = _row(page, "rough-e3", "## Experiments")
    assert e3[1] == "`ppo.n_epochs` 5 → 3" and e3[2:5] == ["2", "1 of 2", "60 % (50 %–70 %)"]
    assert e3[-1] == "fell (1 of 2)"  # the gait most seeds have, with the count where they differ
    assert _row(page, "rough-3M", "## Experiments")[1] == "`total_steps` 1,500,000 → 3,000,000"
    assert _row(page, "rough", "## Experiments")[1] == "the default"


def test_a_run_under_an_older_task_is_left_out_of_the_medians(tmp_path):
    root = tmp_path / "runs"
    _synthetic_run(root, "rough-s0", 0.9, ("seed=0",))
    _synthetic_run(root, "rough-s1", 0.1, ("seed=1", "task.rewards.retreat=0", "curriculum.exam_episodes=0"))
    _synthetic_run(root, "water-s0", 0.2, ("seed=0", "world.kind=water", "task.rewards.retreat=0",
                                            "curriculum.exam_episodes=0"))
    page = _summary(root, tmp_path)
    assert _row(page, "rough")[5:8] == ["1", "1 of 1", "90 %"]  # one seed: its value, no range
    assert _row(page, "water")[5:] == ["0", "–", "–", "–", "–", "–", "–", "–"]  # none left to count
    left = next(x for x in page.splitlines() if x.startswith("Left out of the medians"))
    assert "older task" in left and "`rough-s1`" in left and "`water-s0`" in left and "`rough-s0`" not in left


def test_only_a_default_arms_first_run_without_a_video_is_filmed():
    from gaitforge.studies.worlds import to_film

    runs = ["amphibious-deep-s0", "amphibious-s1", "amphibious-s0", "rough-s0", "rough-s1", "slope-ramp-s0", "tiny"]
    assert to_film(runs, set()) == {"amphibious-s0", "rough-s0", "tiny"}  # not experiments, not a second seed
    assert to_film(runs, {"rough-s1", "amphibious-deep-s0"}) == {"amphibious-s0", "tiny"}  # rough has its video
    assert to_film(runs, set(runs)) == set()  # nothing filmed again


def test_without_filming_the_videos_beside_the_page_stay_with_their_outcomes(tmp_path):
    from gaitforge.studies.worlds import _kept_video

    figs = tmp_path / "worlds"
    figs.mkdir()
    assert _kept_video(tmp_path / "rough-s0", figs) == ""  # never filmed: no block
    for ext in ("mp4", "png"):
        (figs / f"rough-s0.{ext}").write_bytes(b"x")
    (figs / "rough-s0.json").write_text(json.dumps({"distance": 15.0, "angle": 30.0, "seed": 1,
                                                    "outcome": "reached goal after 402 steps"}))
    block = _kept_video(tmp_path / "rough-s0", figs)
    assert "(seed 1): reached goal after 402 steps." in block and "(worlds/rough-s0.mp4)" in block
