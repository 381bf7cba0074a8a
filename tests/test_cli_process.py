"""The tests' CLI processes (``cli_process``): a call forked from the fork server gives what a new interpreter
gives, in its own process and folder, and one past its timeout is killed."""

from __future__ import annotations

import subprocess

import pytest

from cli_process import run_gaitforge


@pytest.mark.parametrize("argv", [["eval", "/no/such/run"], ["train", "--preset", "nope"], ["--version"],
                                  ["body", "--help"]])
def test_a_forked_call_gives_what_a_new_interpreter_gives(argv, tmp_path):
    forked, fresh = run_gaitforge(*argv, cwd=tmp_path), run_gaitforge(*argv, cwd=tmp_path, fresh=True)
    assert (forked.returncode, forked.stdout, forked.stderr) == (fresh.returncode, fresh.stdout, fresh.stderr)
    assert forked.returncode in (0, 2) and forked.stdout + forked.stderr


def test_a_forked_call_runs_in_its_folder_and_writes_its_files_there(tmp_path):
    p = run_gaitforge("body", "--random", 1, "--out", "b", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "b" / "body_000.xml").read_text().lstrip().startswith("<mujoco")


def test_a_forked_call_past_its_timeout_is_killed(tmp_path):
    with pytest.raises(subprocess.TimeoutExpired):
        run_gaitforge("train", "--preset", "tiny", "--steps", "100000", "--out", tmp_path / "r", "--no-progress",
                      timeout=3)
    p = run_gaitforge("eval", "/no/such/run")  # the server serves on
    assert p.returncode == 2 and "gaitforge: error:" in p.stderr
