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


def test_a_library_that_sets_environment_variables_on_import_does_not_stop_the_forks(monkeypatch, tmp_path):
    """torch._dynamo and sklearn (through ribs) set variables in os.environ on import: a test that imports them
    in-process used to make every later call of its worker a new interpreter (about 6 s of CPU each)."""
    import ribs  # noqa: F401
    import torch._dynamo  # noqa: F401
    import cli_process

    for key in ("TORCHINDUCTOR_CACHE_DIR", "KMP_DUPLICATE_LIB_OK", "KMP_INIT_AT_FORK"):
        monkeypatch.setenv(key, "as an import set it")

    def spawn(*args, **kwargs):
        raise AssertionError(f"a new interpreter for {args[0]}")

    monkeypatch.setattr(cli_process.subprocess, "run", spawn)
    p = run_gaitforge("body", "--random", 1, "--out", "b", cwd=tmp_path)
    assert p.returncode == 0 and (tmp_path / "b" / "body_000.xml").is_file(), p.stderr
    monkeypatch.setenv("GAITFORGE_SOMETHING_ELSE", "1")  # any other change still gets a new interpreter
    with pytest.raises(AssertionError, match="a new interpreter"):
        run_gaitforge("--version")
