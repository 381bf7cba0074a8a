"""``gaitforge export``: all three files at once; bad input is one line, exit 2, and nothing written."""

import json
import shutil
from pathlib import Path

import mujoco
import pytest

from gaitforge.cli import main

RESULTS = Path(__file__).resolve().parents[1] / "results"


def _collected(tmp: Path, rel: str) -> Path:
    dest = tmp / Path(rel).name
    shutil.copytree(RESULTS / rel, dest)
    (dest / "population.jsonl").touch()  # a collected run keeps its small files, not the population table
    return dest


@pytest.fixture(scope="module")
def walk_run(tmp_path_factory):
    return _collected(tmp_path_factory.mktemp("runs"), "walking/coevo-s0")


def test_writes_all_three_at_once(walk_run, tmp_path, capsys):
    from gaitforge.media.onnx_export import onnx_actions

    out = tmp_path / "out"
    out.mkdir()
    argv = ["export", str(walk_run), "--gltf", str(out / "walk.glb"), "--onnx", str(out / "policy.onnx"),
            "--mjcf", str(out / "body.xml"), "--seconds", "1.2", "--goal-distance", "20", "--goal-angle", "10"]
    assert main(argv) == 0, capsys.readouterr().err
    said = capsys.readouterr().out
    assert "after 30 steps (1.20 s)" in said  # --seconds 1.2 at 25 Hz
    assert sorted(p.name for p in out.iterdir()) == ["body.xml", "policy.json", "policy.onnx", "walk.glb"]
    m = mujoco.MjModel.from_xml_path(str(out / "body.xml"))
    assert m.nu == 33 and mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "torso") >= 0
    doc = json.loads((out / "policy.json").read_text())
    assert doc["observation"][-1] == {"name": "genome", "start": 116, "stop": 140}
    assert onnx_actions(out / "policy.onnx")([0.0] * 140).shape == (33,)


def _bad(argv, out: Path, capsys, *words):
    before = sorted(out.rglob("*")) if out.exists() else []
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("gaitforge: error: "), err
    for w in words:
        assert w in lines[0], lines[0]
    assert (sorted(out.rglob("*")) if out.exists() else []) == before  # nothing written, no temporary left


def test_a_run_with_no_policy(tmp_path, capsys):
    run = _collected(tmp_path, "walking/main-command-s0")
    (run / "best" / "policy.zip").unlink()  # a run collected before runs kept their policy
    out = tmp_path / "out"
    out.mkdir()
    _bad(["export", str(run), "--gltf", str(out / "w.glb"), "--onnx", str(out / "p.onnx")], out, capsys,
         "no trained policy")
    # --mjcf alone needs no policy
    assert main(["export", str(run), "--mjcf", str(out / "body.xml")]) == 0
    assert (out / "body.xml").is_file()


def test_a_genome_of_another_plan(walk_run, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    hexapod = RESULTS / "worlds" / "hexapod-s2" / "best" / "genome.json"
    _bad(["export", str(walk_run), "--gltf", str(out / "w.glb"), "--body", str(hexapod)], out, capsys,
         "hexapod", "quadruped")


@pytest.mark.parametrize("seconds", ["0", "-1", "nan", "inf"])
def test_seconds_must_be_positive(walk_run, tmp_path, capsys, seconds):
    out = tmp_path / "out"
    out.mkdir()
    _bad(["export", str(walk_run), "--gltf", str(out / "w.glb"), "--seconds", seconds], out, capsys, "--seconds")


def test_an_output_in_a_missing_folder(walk_run, tmp_path, capsys):
    _bad(["export", str(walk_run), "--onnx", str(tmp_path / "nope" / "p.onnx")], tmp_path, capsys,
         "does not exist")
    assert not (tmp_path / "nope").exists()


@pytest.mark.parametrize("flag, name", [("--gltf", "walk.obj"), ("--gltf", "walk.gltf"), ("--onnx", "policy.pb"),
                                        ("--mjcf", "body")])
def test_an_unknown_format(walk_run, tmp_path, capsys, flag, name):
    _bad(["export", str(walk_run), flag, str(tmp_path / name)], tmp_path, capsys, "unknown format")


def test_nothing_asked_and_not_a_run(walk_run, tmp_path, capsys):
    _bad(["export", str(walk_run)], tmp_path, capsys, "nothing to export")
    _bad(["export", str(tmp_path), "--mjcf", str(tmp_path / "b.xml")], tmp_path, capsys)
