"""Bad input to gaitforge sweep / sweep-report: one line, exit 2, nothing written or started.
And: Ray is imported by the sweep command only."""

import subprocess
import sys
import time

import pytest

from cli_process import run_gaitforge
from sweep_helpers import ROOT, free_port


def _cli(*args, cwd=None):
    # (a CLI start takes a minute on a starved machine)
    return run_gaitforge(*args, timeout=900, cwd=cwd or ROOT)


def _one_line_2(p, needle):
    assert p.returncode == 2, (p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("gaitforge: error: ") and needle in lines[0], p.stderr


@pytest.mark.parametrize("text, needle", [
    ("preset: tiny\nseeds: [0]\ncolour: blue\n", "unknown key 'colour'"),
    ("preset: nope\nseeds: [0]\n", "unknown preset 'nope'"),
    ("preset: tiny\nseeds: [0]\ngrid: {}\n", "the grid is empty"),
    ("preset: tiny\nseeds: [0]\ngrid:\n  ppo.n_epochs: []\n", "grid key 'ppo.n_epochs' has no values"),
    ("preset: tiny\nseeds: [0]\ngrid:\n  ppo.bogus: [1]\n", "unknown config key 'ppo.bogus'"),
    ("seeds: [0]\n  bad: [yaml\n", "is not valid YAML"),
])
def test_bad_sweep_file(tmp_path, text, needle):
    f = tmp_path / "s.yaml"
    f.write_text(text)
    p = _cli("sweep", str(f), "--out", str(tmp_path / "out"))
    _one_line_2(p, needle)
    assert not (tmp_path / "out").exists()


def test_missing_sweep_file_and_bad_flags(tmp_path):
    _one_line_2(_cli("sweep", str(tmp_path / "none.yaml"), "--out", str(tmp_path / "o")), "cannot read sweep file")
    _one_line_2(_cli("sweep", "sweeps/tiny.yaml", "--jobs", "0", "--out", str(tmp_path / "o")), "--jobs 0: must be >= 1")
    _one_line_2(_cli("sweep", "--out", str(tmp_path / "o")), "give a sweep file")
    assert not (tmp_path / "o").exists()


def test_unreachable_address_fails_in_seconds_and_starts_nothing(tmp_path):
    from gaitforge.errors import UserError
    from gaitforge.sweep.runner import check_address

    port = free_port()  # nothing listens there
    t0 = time.monotonic()  # the check itself (in this process: a CLI's own start-up is not what is timed)
    with pytest.raises(UserError, match="no Ray head answers there"):
        check_address(f"127.0.0.1:{port}")
    assert time.monotonic() - t0 < 10
    p = _cli("sweep", "sweeps/tiny.yaml", "--out", str(tmp_path / "o"), "--address", f"127.0.0.1:{port}")
    _one_line_2(p, f"--address 127.0.0.1:{port}: no Ray head answers there")
    assert not (tmp_path / "o").exists()
    _one_line_2(_cli("sweep", "sweeps/tiny.yaml", "--out", str(tmp_path / "o"), "--address", "nohost"),
                "must be HOST:PORT")


def test_a_directory_that_is_not_a_sweep_is_refused_and_kept(tmp_path):
    d = tmp_path / "mine"
    d.mkdir()
    (d / "notes.txt").write_text("keep")
    _one_line_2(_cli("sweep", "--resume", str(d)), "is not a sweep directory (no sweep.json)")
    _one_line_2(_cli("sweep", "sweeps/tiny.yaml", "--out", str(d)), "is not a sweep directory (no sweep.json)")
    _one_line_2(_cli("sweep-report", str(d)), "is not a sweep directory")
    _one_line_2(_cli("sweep", "--resume", str(tmp_path / "absent")), "is not a directory")
    assert sorted(x.name for x in d.iterdir()) == ["notes.txt"] and (d / "notes.txt").read_text() == "keep"


def test_something_else_where_a_run_goes_is_refused_before_anything_starts(tmp_path):
    """Where a run goes, something that is not a run: refused before anything starts."""
    out = tmp_path / "sw"
    p = _cli("sweep", "sweeps/tiny.yaml", "--out", str(out), "--dry-run")
    assert p.returncode == 0 and p.stdout.count("gaitforge train --preset tiny") == 4
    assert not out.exists()  # a dry run writes nothing
    (out / "n_epochs1-s0").mkdir(parents=True)
    (out / "n_epochs1-s0" / "x").write_text("")
    _one_line_2(_cli("sweep", "sweeps/tiny.yaml", "--out", str(out)), "n_epochs1-s0 is not a gaitforge run; a sweep puts its runs there")


def test_ray_is_imported_by_the_sweep_command_only():
    code = ("import sys\n"
            "from gaitforge.cli import build_parser\n"
            "import gaitforge.run.trainer, gaitforge.sweep.cli, gaitforge.sweep.runner, gaitforge.sweep.summary\n"
            "build_parser()\n"
            "print('ray' in sys.modules)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    assert p.returncode == 0 and p.stdout.strip() == "False", p.stderr


def test_report_on_a_sweep_directory_writes_its_summary(tmp_path):
    """gaitforge report DIR --out OUT on a sweep (here: two committed runs of one setting) is sweep-report."""
    import json

    sweep = tmp_path / "sw"
    sweep.mkdir()
    for s in (0, 1):
        (sweep / f"seed-model3-joint_motor-s{s}").symlink_to(ROOT / "results" / "seed-reproduction" / f"seed-model3-joint_motor-s{s}")
    (sweep / "sweep.json").write_text(json.dumps({
        "format": "gaitforge.sweep", "version": 1, "source": None, "spec": {"seeds": [0, 1]},
        "runs": [{"name": f"seed-model3-joint_motor-s{s}", "setting": "seed-model3-joint_motor", "seed": s} for s in (0, 1)]}))
    p = _cli("report", str(sweep), "--out", str(tmp_path / "out"))
    assert p.returncode == 0, p.stderr
    table = (tmp_path / "out" / "summary.md").read_text()
    # lesson 2 at 215,000 and 355,000 (their lessons.json): median 285,000
    assert "| seed-model3-joint_motor | 2 (2) | 285,000 (215,000–355,000), 2/2 |" in table
    assert (tmp_path / "out" / "curves-seed-model3-joint_motor.png").stat().st_size > 5000
