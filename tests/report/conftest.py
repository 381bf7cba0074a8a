"""The real report of the session's tiny run (``tiny_run``, tests/conftest.py), shared by the report tests."""

from types import SimpleNamespace

import pytest


@pytest.fixture(scope="session")
def report(tiny_run, run_cli, build_once):
    """``gaitforge report`` of the tiny run, made once per test session: (output directory, its stdout and
    stderr)."""
    def build(out):
        p = run_cli("report", tiny_run, "--out", out, "--no-progress", check=True)
        return {"stdout": p.stdout, "stderr": p.stderr}

    out, p = build_once("tiny-report", build)
    return out, SimpleNamespace(**p)
