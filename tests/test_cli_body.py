"""``gaitforge body``: MJCF export, refusal of invalid genomes (exit 2, one line), --repair, --random.

The command runs in-process (``_cli``); one test runs the real entry point in a subprocess (``_spawn``)."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout

import mujoco
import numpy as np
import pytest

from gaitforge.body.plans import quadruped
from gaitforge.body.genome import Genome, repair, violations
from gaitforge.cli import main


def _cli(*args):
    """``gaitforge body *args`` in-process, as a CompletedProcess (its exit code, stdout and stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            rc = main(["body", *map(str, args)])
        except SystemExit as e:  # argparse's errors
            rc = e.code
    return subprocess.CompletedProcess(args, rc, out.getvalue(), err.getvalue())


def _spawn(*args):
    """``gaitforge body *args`` through the real entry point, in a subprocess."""
    return subprocess.run([sys.executable, "-m", "gaitforge.cli", "body", *map(str, args)],
                          capture_output=True, text=True, timeout=300)


def _one_error_line(res):
    assert res.returncode == 2, (res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith("gaitforge: error: ")
    assert "Traceback" not in res.stderr
    return lines[0]


def _creature(m):
    ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, p) for p in quadruped.PARTS]
    assert min(ids) >= 0
    return ids


def test_export_loads_in_mujoco(tmp_path):
    g = Genome.default()
    g.save(tmp_path / "g.json")
    res = _cli("--genome", tmp_path / "g.json", "--out", tmp_path / "sub" / "body.xml")
    assert res.returncode == 0, res.stderr
    assert "body.xml" in res.stdout
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "sub" / "body.xml"))
    assert len(_creature(m)) == 12
    assert m.nu == 33 and m.nq == 40
    assert all(m.actuator_trntype == mujoco.mjtTrn.mjTRN_JOINT)
    head = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "head_jx_act")
    assert m.actuator_gear[head, 0] == pytest.approx(250 * np.pi * 0.1**2 / 0.05, rel=1e-5)  # T = 250
    assert not (tmp_path / "sub" / "body.json").exists()  # only --repair writes a genome


def test_export_honours_actuation_and_torque(tmp_path):
    Genome.default().save(tmp_path / "g.json")
    res = _cli("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml", "--actuation", "limb_torque",
               "--torque", "125")
    assert res.returncode == 0, res.stderr
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "b.xml"))
    assert all(m.actuator_trntype == mujoco.mjtTrn.mjTRN_SITE)
    head = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "head_jx_act")
    assert m.actuator_gear[head, 3] == pytest.approx(125 * np.pi * 0.1**2 / 0.05, rel=1e-5)


def test_export_knows_every_actuation_mode(tmp_path):
    from gaitforge.body.builder import ACTUATIONS
    from gaitforge.cli import build_parser

    action = next(a for a in build_parser()._subparsers._group_actions[0].choices["body"]._actions
                  if a.dest == "actuation")
    assert list(action.choices) == list(ACTUATIONS)
    Genome.default().save(tmp_path / "g.json")
    res = _cli("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml", "--actuation", "muscle")
    assert res.returncode == 0, res.stderr
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "b.xml"))
    assert m.nu == 66 and (m.actuator_dyntype == mujoco.mjtDyn.mjDYN_MUSCLE).all()


def test_invalid_genome_exits_2_naming_the_constraints_and_repair_fixes_it(tmp_path):
    s = np.ones((8, 3))
    s[quadruped.SECTION_INDEX["front_upper_leg"], 1] = 1.5  # legs of unequal length
    s[quadruped.SECTION_INDEX["head"]] = [2, 1, 2]  # head wider than the torso
    g = Genome(s)
    assert violations(g) == ["equal_leg_length", "head_neck_tail_within_torso_width"]
    g.save(tmp_path / "bad.json")
    out = tmp_path / "bad.xml"
    line = _one_error_line(_cli("--genome", tmp_path / "bad.json", "--out", out))
    assert "equal_leg_length" in line and "head_neck_tail_within_torso_width" in line
    assert "torso_holds_legs" not in line
    assert not out.exists()

    res = _cli("--genome", tmp_path / "bad.json", "--out", tmp_path / "fixed.xml", "--repair")
    assert res.returncode == 0, res.stderr
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "fixed.xml"))
    assert len(_creature(m)) == 12 and m.nu == 33
    written = Genome.load(tmp_path / "fixed.json")  # --repair also writes the repaired genome beside the MJCF
    assert violations(written) == [] and written == repair(g)
    assert Genome.load(tmp_path / "bad.json") == g


def test_repair_does_not_overwrite_the_input_genome(tmp_path):
    """The CLI promises that nothing already saved is touched: --repair with --out G.xml next to G.json
    must not replace the user's G.json by the repaired genome."""
    s = np.ones((8, 3))
    s[quadruped.SECTION_INDEX["front_upper_leg"], 1] = 1.5
    g = Genome(s)
    g.save(tmp_path / "body.json")
    before = (tmp_path / "body.json").read_text()
    res = _cli("--genome", tmp_path / "body.json", "--out", tmp_path / "body.xml", "--repair")
    assert res.returncode in (0, 2), res.stderr
    assert (tmp_path / "body.json").read_text() == before


def test_random_writes_valid_genomes_and_mjcf_reproducibly(tmp_path):
    res = _cli("--random", 3, "--seed", 7, "--out", tmp_path / "a")
    assert res.returncode == 0, res.stderr
    jsons = sorted((tmp_path / "a").glob("*.json"))
    xmls = sorted((tmp_path / "a").glob("*.xml"))
    assert len(jsons) == 3 and len(xmls) == 3
    genomes = [Genome.load(p) for p in jsons]
    for g, x in zip(genomes, xmls):
        assert violations(g) == []
        assert x.stem == jsons[xmls.index(x)].stem
        m = mujoco.MjModel.from_xml_path(str(x))
        assert len(_creature(m)) == 12 and m.nu == 33
    assert len(set(genomes)) == 3
    assert _cli("--random", 3, "--seed", 7, "--out", tmp_path / "b").returncode == 0
    assert [p.read_text() for p in jsons] == [p.read_text() for p in sorted((tmp_path / "b").glob("*.json"))]
    assert _cli("--random", 1, "--seed", 8, "--out", tmp_path / "c").returncode == 0
    assert (tmp_path / "c" / "body_000.json").read_text() != jsons[0].read_text()


@pytest.mark.parametrize("content", ["{not json", '{"format": "gaitforge.genome", "version": 1}',
                                     "", '{"format": "gaitforge.genome", "version": 1, "sections": '
                                         '{"head": [1, 1, 1]}}'])
def test_corrupt_genome_file_exits_2_with_one_line(tmp_path, content):
    (tmp_path / "g.json").write_text(content)
    _one_error_line(_cli("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml"))
    assert not (tmp_path / "b.xml").exists()


def test_usage_errors_exit_2_with_one_line(tmp_path):
    Genome.default().save(tmp_path / "g.json")
    cases = [
        ("--genome", tmp_path / "missing.json", "--out", tmp_path / "b.xml"),
        ("--genome", tmp_path / "g.json", "--random", 2, "--out", tmp_path / "b.xml"),
        ("--out", tmp_path / "b.xml"),
        ("--genome", tmp_path / "g.json", "--out", tmp_path / "b.txt"),
        ("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml", "--torque", "-5"),
        ("--random", 0, "--out", tmp_path / "d"),
        ("--random", 2, "--out", tmp_path / "g.json"),  # exists, not a directory
        ("--random", 2, "--seed", -1, "--out", tmp_path / "e"),
        ("--random", 2, "--out", tmp_path / "g.json" / "sub"),  # under a file
        ("--genome", tmp_path / "g.json", "--out", tmp_path / "g.json" / "b.xml"),
        ("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml", "--torque", "inf"),
    ]
    for args in cases:
        line = _one_error_line(_cli(*args))
        assert len(line) < 300, line
    assert json.loads((tmp_path / "g.json").read_text())["format"] == "gaitforge.genome"  # untouched
    assert not (tmp_path / "d").exists() and not (tmp_path / "e").exists() and not (tmp_path / "b.xml").exists()


def test_binary_genome_file_exits_2_with_one_line(tmp_path):
    (tmp_path / "g.json").write_bytes(b"\xff\xfe\x00\x80\x00garbage")
    _one_error_line(_cli("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml"))
    res = _spawn("--genome", tmp_path / "g.json", "--out", tmp_path / "b.xml")  # the real entry point: no traceback
    _one_error_line(res)
    assert res.stdout == "" and not (tmp_path / "b.xml").exists()


@pytest.mark.parametrize("plan, parts, actions", [("hexapod", 16, 45), ("biped", 8, 21)])
def test_random_bodies_of_another_plan(tmp_path, plan, parts, actions):
    from gaitforge.body.plan import get_plan

    res = _cli("--random", 2, "--plan", plan, "--out", tmp_path / "a")
    assert res.returncode == 0, res.stderr
    for j in sorted((tmp_path / "a").glob("*.json")):
        g = Genome.load(j)
        assert g.plan is get_plan(plan) and violations(g) == []
        m = mujoco.MjModel.from_xml_path(str(j.with_suffix(".xml")))
        ids = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, p) for p in g.plan.parts]
        assert len(ids) == parts and min(ids) >= 0 and m.nu == actions
    # a genome file names its plan; --plan only checks it
    j = tmp_path / "a" / "body_000.json"
    assert _cli("--genome", j, "--plan", plan, "--out", tmp_path / "ok.xml").returncode == 0
    line = _one_error_line(_cli("--genome", j, "--plan", "quadruped", "--out", tmp_path / "no.xml"))
    assert f"body plan '{plan}', not 'quadruped'" in line and not (tmp_path / "no.xml").exists()
    line = _one_error_line(_cli("--random", 1, "--plan", "dragon", "--out", tmp_path / "d"))
    assert "unknown body plan 'dragon'" in line and not (tmp_path / "d").exists()
