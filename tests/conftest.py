"""Import gaitforge before anything imports mujoco: it picks the headless GL backend and registers the env.

Shared by the report and studies tests: ``gaitforge(...)`` (the real CLI in a subprocess), ``run_cli`` and
``tiny_run`` (one real tiny run per session).
"""

import os
import subprocess
import sys

import pytest

import gaitforge  # noqa: F401


def run_gaitforge(*args, timeout=300, check=False, display=False, env_extra=None):
    """The real CLI in a subprocess (no DISPLAY unless asked); returns CompletedProcess (text)."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    if not display:
        env.pop("DISPLAY", None)
    env.update(env_extra or {})
    p = subprocess.run([sys.executable, "-m", "gaitforge.cli", *map(str, args)], capture_output=True, text=True,
                       timeout=timeout, env=env)
    if check and p.returncode != 0:
        raise AssertionError(f"gaitforge {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return p


@pytest.fixture(scope="session")
def run_cli():
    return run_gaitforge


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """A finished 'tiny' run directory (2,000 steps, 5 generations of 4 bodies)."""
    out = tmp_path_factory.mktemp("report_run") / "tiny"
    run_gaitforge("train", "--preset", "tiny", "--out", out, "--no-progress", check=True)
    return out


@pytest.fixture
def one_line_error(capsys):
    """check(argv) runs ``gaitforge argv`` in-process, asserts exit 2 with one 'gaitforge: error: ' line
    and no traceback on stderr, and returns that line."""
    from gaitforge.cli import main

    def check(argv):
        rc = main([str(a) for a in argv])
        err = capsys.readouterr().err
        assert rc == 2, err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("gaitforge: error: "), err
        assert "Traceback" not in err
        return lines[0]

    return check

