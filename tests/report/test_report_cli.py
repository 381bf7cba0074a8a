"""``gaitforge play`` and the report's user errors, lesson table and charts, on a real tiny run."""

import json
import re
import shutil

import imageio.v2 as iio2
import imageio.v3 as iio
import numpy as np
import pytest

from gaitforge.cli import main
from gaitforge.report import build, plots, runs
from gaitforge.run.store import RunData


@pytest.fixture
def run_copy(tiny_run, tmp_path):
    dst = tmp_path / "copy"
    shutil.copytree(tiny_run, dst, ignore=shutil.ignore_patterns("tb", "checkpoints", "play.mp4"))
    return dst


def test_missing_run_dir_exits_2_with_one_line_from_the_real_cli(run_cli, tmp_path):
    p = run_cli("report", tmp_path / "no-such-run", "--out", tmp_path / "out")
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [f"gaitforge: error: {tmp_path / 'no-such-run'} is not a directory"]
    assert not (tmp_path / "out").exists()


def _spoil(path, how):
    if how == "empty dir":
        for x in path.iterdir():
            shutil.rmtree(x) if x.is_dir() else x.unlink()
    elif how == "foreign run.json":
        (path / "run.json").write_text(json.dumps({"format": "something.else", "version": 1}))
    elif how == "run.json not JSON":
        (path / "run.json").write_text("{not json")
    elif how == "metrics.csv garbage":
        with open(path / "metrics.csv", "a") as f:
            f.write("7,banana,1\n")
    elif how == "population.jsonl cut":
        with open(path / "population.jsonl", "a") as f:
            f.write('{"generation": 5, "id": 3, "genome": {"form\n')
    elif how == "population genome wrong":
        lines = (path / "population.jsonl").read_text().splitlines()
        rec = json.loads(lines[0])
        rec["genome"]["sections"].pop("head")
        (path / "population.jsonl").write_text("\n".join([json.dumps(rec)] + lines[1:]) + "\n")
    elif how == "config.yaml bad key":
        (path / "config.yaml").write_text("population: 4\nwings: 2\n")
    elif how == "lessons.json not JSON":
        (path / "lessons.json").write_text("[[[")
    elif how == "best genome not JSON":
        (path / "best" / "genome.json").write_text("nope")
    else:
        raise AssertionError(how)


@pytest.mark.parametrize("how", ["empty dir", "foreign run.json", "run.json not JSON", "metrics.csv garbage",
                                 "population.jsonl cut", "population genome wrong", "config.yaml bad key",
                                 "lessons.json not JSON", "best genome not JSON"])
def test_foreign_or_corrupt_run_dirs_are_one_line_errors(run_copy, tmp_path, capsys, how, one_line_error):
    _spoil(run_copy, how)
    line = one_line_error(["report", run_copy, "--out", tmp_path / "out", "--no-video"])
    assert str(run_copy) in line or "genome" in line
    one_line_error(["play", run_copy, "--video", tmp_path / "x.mp4", "--steps", 2])


def test_bad_flags_are_one_line_errors(tiny_run, tmp_path, capsys, one_line_error):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    assert "not a directory" in one_line_error(["report", tiny_run, "--out", a_file])
    assert "cannot write" in one_line_error(["report", tiny_run, "--out", a_file / "sub"])
    assert "--video-steps" in one_line_error(["report", tiny_run, "--out", tmp_path / "o",
                                                        "--video-steps", 0])
    assert "--milestones must be >= 0, got -1" in one_line_error(["report", tiny_run, "--out", tmp_path / "o",
                                                                  "--milestones", -1])
    assert not (tmp_path / "o").exists()
    line = one_line_error(["play", tiny_run, "--generation", 99, "--video", tmp_path / "v.mp4"])
    assert "no generation 99 (generations: 0..4)" in line
    assert "--lesson 9" in one_line_error(["play", tiny_run, "--lesson", 9, "--video", tmp_path / "v.mp4"])
    assert "--steps" in one_line_error(["play", tiny_run, "--steps", 0, "--video", tmp_path / "v.mp4"])
    assert ".mp4 or .gif" in one_line_error(["play", tiny_run, "--video", tmp_path / "v.avi"])
    assert "cannot write" in one_line_error(["play", tiny_run, "--video", a_file / "v.mp4"])
    nopolicy = _without_policy(tiny_run, tmp_path)
    assert "no trained policy" in one_line_error(["play", nopolicy, "--video", tmp_path / "v.mp4"])
    (nopolicy / "best" / "policy.zip").write_text("not a zip")
    assert "cannot load the policy" in one_line_error(["play", nopolicy, "--video", tmp_path / "v.mp4"])
    assert not (tmp_path / "v.mp4").exists()


def _without_policy(run, tmp_path):
    dst = tmp_path / "nopolicy"
    shutil.copytree(run, dst, ignore=shutil.ignore_patterns("tb", "checkpoints", "policy.zip", "play.mp4"))
    return dst


def _frames(path):
    r = iio2.get_reader(path)
    frames = [f for f in r]
    r.close()
    return frames


def test_play_writes_an_mp4_with_one_frame_per_step(run_cli, tiny_run, tmp_path):
    video = tmp_path / "walk.mp4"
    p = run_cli("play", tiny_run, "--video", video, "--steps", 30, "--seed", 3, check=True)
    m = re.search(r"wrote (\S+) \((\d+) frames, ([\d.]+) s at 25 fps\)", p.stdout)
    assert m, p.stdout
    assert m.group(1) == str(video)
    n = int(m.group(2))
    ep = re.search(r"episode: (reached goal|fell|time out|unstable simulation) after (\d+) steps", p.stdout)
    assert ep, p.stdout
    steps = int(ep.group(2))
    assert n == steps + 1 and steps <= 30
    if ep.group(1) == "time out":
        assert steps == 30
    frames = _frames(video)
    assert len(frames) == n
    assert frames[0].shape == (480, 640, 3)
    assert np.abs(frames[0][120:].astype(float) - frames[-1][120:].astype(float)).mean() > 0.5


def test_play_without_display_or_video_writes_run_play_mp4(run_cli, run_copy, tmp_path):
    p = run_cli("play", run_copy, "--generation", 1, "--steps", 12, check=True)
    out = run_copy / "play.mp4"
    assert "no display" in p.stdout and str(out) in p.stdout
    assert "best body of generation 1" in p.stdout
    frames = _frames(out)
    n = int(re.search(r"\((\d+) frames", p.stdout).group(1))
    assert len(frames) == n <= 13


def _with_lessons(run_copy, preset, entries):
    """The tiny run relabelled as a run of `preset`, with the seed's curriculum and these lesson entries."""
    import yaml

    from gaitforge.run.config import resolve

    meta = json.loads((run_copy / "run.json").read_text())
    meta["preset"] = preset
    (run_copy / "run.json").write_text(json.dumps(meta))
    cfg = yaml.safe_load((run_copy / "config.yaml").read_text())
    seed = resolve("seed").to_dict()
    cfg["curriculum"], cfg["task"], cfg["fitness"] = seed["curriculum"], seed["task"], seed["fitness"]
    (run_copy / "config.yaml").write_text(yaml.safe_dump(cfg))
    (run_copy / "lessons.json").write_text(json.dumps({"lessons": [
        {"lesson": les, "step": step, "generation": step // 400, "goal_rate": None} for les, step in entries]}))
    return RunData(run_copy)


def test_lesson_table_counts_steps_in_each_lesson_beside_the_seed(run_copy):
    run = _with_lessons(run_copy, "seed-model3", [(1, 0), (2, 400), (3, 1200)])
    cells = [r.cell() for r in runs.lesson_rows(run)]
    assert cells == ["400", "800", "≥ 800 (not passed)", "not reached", "not reached"]
    assert run.final_lesson == 3
    html = build.lesson_table([run])
    assert "seed model 3 (T = 500, mutation)" in html
    for n in ("35,000", "80,000", "40,000", "380,000", "415,000", "≥ 800 (not passed)"):
        assert n in html
    other = _with_lessons(run_copy, "seed-model1", [(1, 0)])
    assert "not reached" in build.lesson_table([other]).split("seed Table 2")[1]
    assert "seed Table 2" not in build.lesson_table([_with_lessons(run_copy, "tiny", [(1, 0)])])


def test_learning_curves_overlay_several_runs(tiny_run, run_copy, tmp_path):
    rows = (run_copy / "metrics.csv").read_text().splitlines()
    head, body = rows[0], rows[1:]
    cols = head.split(",")
    k = cols.index("fitness_mean")
    shifted = []
    for line in body:
        v = line.split(",")
        v[k] = str(float(v[k]) + 30)
        shifted.append(",".join(v))
    (run_copy / "metrics.csv").write_text("\n".join([head] + shifted) + "\n")
    one = plots.learning_curves([RunData(tiny_run)], tmp_path / "one.png")
    two = plots.learning_curves([RunData(tiny_run), RunData(run_copy)], tmp_path / "two.png")
    a, b = iio.imread(one)[..., :3].astype(float), iio.imread(two)[..., :3].astype(float)
    assert a.shape == b.shape and np.abs(a - b).mean() > 0.2
    # The second run's colour (matplotlib orange) appears only in the overlay.
    orange = np.array([255, 127, 14])
    near = lambda img: (np.abs(img - orange).sum(axis=2) < 60).sum()  # noqa: E731
    assert near(a) == 0 and near(b) > 100


def test_play_with_an_unusable_display_is_a_one_line_error(run_cli, tiny_run):
    p = run_cli("play", tiny_run, "--steps", 3, display=True, env_extra={"DISPLAY": ":987"})
    assert p.returncode == 2, p.stderr
    assert p.stderr.strip().splitlines() == [
        "gaitforge: error: cannot open a window on DISPLAY=:987; use --video FILE to write a video instead"]


def test_report_of_a_run_that_has_not_finished_a_generation(tmp_path, capsys, one_line_error):
    from gaitforge.run.config import resolve
    from gaitforge.run.store import RunDir

    RunDir.create(tmp_path / "fresh", resolve("tiny").to_dict(), "tiny")
    assert main(["report", str(tmp_path / "fresh"), "--out", str(tmp_path / "out"), "--no-progress"]) == 0
    html = (tmp_path / "out" / "index.html").read_text()
    assert "No video: the run has no best body yet." in html and "No generation yet." in html
    assert (tmp_path / "out" / "body_default.png").is_file()
    assert "no best body yet" in one_line_error(["play", tmp_path / "fresh", "--video", tmp_path / "v.mp4"])
