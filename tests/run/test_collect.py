"""``gaitforge collect``: a collected run keeps what eval, gait, play and export need, and says what it lacks.

On the session's real tiny run (conftest), copied by collect alone: the copy answers ``eval`` exactly as the
run does, ``gait``, ``play`` and ``export`` work on it; without its policy or population the commands that need
them say so in one line (exit 2).
"""

from __future__ import annotations

import io
import json
import shutil
import zipfile

import numpy as np
import pytest

from gaitforge.cli import main
from gaitforge.run.collect import SMALL_FILES, collect

FULL = {f for f in SMALL_FILES if f != "drawn.jsonl" and not f.startswith("map/")}  # the tiny run: a GA's, no draws


def _files(d):
    return {str(p.relative_to(d)) for p in d.rglob("*") if p.is_file()}


@pytest.fixture(scope="module")
def collected(tiny_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("collected")
    assert main(["collect", str(tiny_run), "--out", str(out)]) == 0
    return out / tiny_run.name


def test_collect_copies_the_small_files_and_the_policy_without_its_optimizer(collected, tiny_run):
    from gaitforge.learn.policy import load_policy

    assert _files(collected) == FULL  # no population.jsonl, checkpoints, tb, train.lock
    for rel in FULL - {"best/policy.zip"}:
        assert (collected / rel).read_bytes() == (tiny_run / rel).read_bytes(), rel
        assert (collected / rel).stat().st_mtime == (tiny_run / rel).stat().st_mtime, rel
    full, kept = tiny_run / "best" / "policy.zip", collected / "best" / "policy.zip"
    assert kept.stat().st_size < 0.5 * full.stat().st_size < 1e6  # ~0.3 MB of ~0.9 MB: Adam's moments gone
    import torch

    with zipfile.ZipFile(kept) as z, zipfile.ZipFile(full) as f:
        assert z.namelist() == f.namelist() and z.read("policy.pth") == f.read("policy.pth")
        opt = torch.load(io.BytesIO(z.read("policy.optimizer.pth")), weights_only=True)
        assert opt["state"] == {} and opt["param_groups"]
    import stable_baselines3 as sb3

    n = sb3.PPO.load(str(full), device="cpu").observation_space.shape[0]
    obs = np.random.default_rng(0).normal(size=(64, n)).astype(np.float32)
    a = load_policy(full, tiny_run / "best" / "vecnormalize.pkl")
    b = load_policy(kept, collected / "best" / "vecnormalize.pkl")
    np.testing.assert_array_equal(a(obs), b(obs))  # the same policy, to the bit


def test_eval_gait_play_and_export_work_on_the_collected_run(collected, tiny_run, tmp_path):
    assert main(["eval", str(tiny_run), "--episodes", "2", "--json", str(tmp_path / "run.json")]) == 0
    assert main(["eval", str(collected), "--episodes", "2", "--json", str(tmp_path / "copy.json")]) == 0
    assert json.loads((tmp_path / "copy.json").read_text()) == json.loads((tmp_path / "run.json").read_text())
    assert main(["gait", str(collected), "--episodes", "1", "--out", str(tmp_path / "gait.json")]) == 0
    assert json.loads((tmp_path / "gait.json").read_text())["episodes"] == 1
    for extra in ([], ["--generation", "2"]):  # generation 2's fittest: from best/history.jsonl
        video = tmp_path / f"play{len(extra)}.mp4"
        assert main(["play", str(collected), "--video", str(video), "--steps", "5", "--no-progress", *extra]) == 0
        assert video.stat().st_size > 1000
    assert main(["export", str(collected), "--onnx", str(tmp_path / "p.onnx")]) == 0
    assert (tmp_path / "p.onnx").stat().st_size > 1000


def test_what_a_collected_run_lacks_is_one_line(collected, tmp_path, one_line_error):
    bare = tmp_path / "bare"
    shutil.copytree(collected, bare)
    line = one_line_error(["play", bare, "--generation", 99, "--video", tmp_path / "v.mp4"])
    assert "no generation 99 in best/history.jsonl (generations: 0..4)" in line and "keeps no population" in line
    assert "is a collected run" in one_line_error(["train", "--resume", bare])
    assert _files(bare) == FULL  # the resume touched nothing
    for rel in ("best/policy.zip", "best/vecnormalize.pkl"):
        (bare / rel).unlink()
    for argv in (["eval", bare, "--episodes", 1], ["gait", bare], ["play", bare, "--video", tmp_path / "v.mp4"],
                 ["export", bare, "--onnx", tmp_path / "p.onnx"]):
        line = one_line_error(argv)
        assert f"{bare} keeps no policy (best/policy.zip)" in line and "retrain it with gaitforge train --config" in line
    assert not (tmp_path / "v.mp4").exists() and not (tmp_path / "p.onnx").exists()


def test_collect_again_is_idempotent_and_follows_the_run(tiny_run, tmp_path, capsys, one_line_error):
    run = tmp_path / "runs" / "r"
    shutil.copytree(tiny_run, run, ignore=shutil.ignore_patterns("tb", "checkpoints", "play.mp4"))
    out = tmp_path / "out"
    collect([run], out)
    first = {f: (out / "r" / f).read_bytes() for f in _files(out / "r")}
    (out / "r" / "eval-near.json").write_text("{}")  # a file of the copy's own: left alone
    with open(run / "metrics.csv", "a") as f:
        f.write("5,2400,0")  # a row being written right now
    (run / "best" / "champion.json").unlink()  # vanished from the run
    collect([run], out, population=True)
    again = {f: (out / "r" / f).read_bytes() for f in _files(out / "r")}
    assert set(again) == (set(first) - {"best/champion.json"}) | {"population.jsonl", "eval-near.json"}
    assert all(again[f] == first[f] for f in first if f in again)  # the policy too, byte for byte; the cut row dropped
    assert again["population.jsonl"] == (run / "population.jsonl").read_bytes()
    collect([run], out)  # without --population the copy holds no stale table
    assert not (out / "r" / "population.jsonl").exists()
    capsys.readouterr()
    # bad input: one line, exit 2, nothing written
    assert "is not a gaitforge run (no run.json)" in one_line_error(["collect", run, tmp_path, "--out", tmp_path / "o"])
    assert "the same name" in one_line_error(["collect", run, run, "--out", tmp_path / "o"])
    assert "is its own copy" in one_line_error(["collect", out / "r", "--out", out])
    (tmp_path / "a_file").write_text("x")
    assert "not a directory" in one_line_error(["collect", run, "--out", tmp_path / "a_file"])
    assert not (tmp_path / "o").exists()


def test_collect_eval_far_and_gait_write_what_the_study_pages_read(tiny_run, tmp_path, capsys):
    """--eval/--far write eval-near.json and eval-far.json, --gait a finished run's gait.json, once: collecting
    again leaves a gait whose policy is not newer as it was."""
    from gaitforge.run.collect import judge_commands

    assert main(["collect", str(tiny_run), "--out", str(tmp_path), "--far", "--gait"]) == 0
    copy = tmp_path / tiny_run.name
    near, far = (json.loads((copy / f"eval-{w}.json").read_text()) for w in ("near", "far"))
    assert (near["episodes"], near["goal_distance_m"], near["goal_angle_deg"]) == (30, 15.0, 30.0)
    assert (far["episodes"], far["goal_angle_deg"]) == (30, 180.0) and far["goal_distance_m"] == 25.0
    gait = (copy / "gait.json").read_bytes()
    assert json.loads(gait)["episodes"] == 5
    assert [c[0] for c in judge_commands(copy, near=True, far=False, gait=True)] == ["eval"]  # the gait is newer
    assert main(["collect", str(tiny_run), "--out", str(tmp_path), "--gait"]) == 0
    assert (copy / "gait.json").read_bytes() == gait
    out = capsys.readouterr().out
    assert f"wrote {copy / 'eval-far.json'}" in out and "Traceback" not in out


@pytest.mark.slow
def test_a_map_elites_runs_map_is_collected_without_its_stills_and_eval_reads_a_cell_of_the_copy(tiny_map_run,
                                                                                                  tmp_path, capsys):
    run = tiny_map_run[0]
    assert (run / "map" / "cells").is_dir() and (run / "map" / "videos").is_dir()  # what the copy leaves out
    collect([run], tmp_path / "study")
    copy = tmp_path / "study" / run.name
    assert {f for f in _files(copy) if f.startswith("map/")} == {"map/map.json", "map/archive.jsonl",
                                                                 "map/arrivals.png", "map/speed.png"}
    assert (copy / "map" / "archive.jsonl").read_bytes() == (run / "map" / "archive.jsonl").read_bytes()
    first = json.loads((copy / "map" / "archive.jsonl").read_text().splitlines()[0])
    capsys.readouterr()
    i, j = first["index"]
    assert main(["eval", str(copy), "--body", f"map:{i},{j}", "--episodes", "1"]) == 0
    assert "arrivals" in capsys.readouterr().out
