"""The real report of the session's tiny run (``tiny_run``, tests/conftest.py), shared by the report tests."""

import pytest


@pytest.fixture(scope="session")
def report(tiny_run, run_cli, tmp_path_factory):
    """``gaitforge report`` of the tiny run: (output directory, CompletedProcess)."""
    out = tmp_path_factory.mktemp("report_out") / "report"
    p = run_cli("report", tiny_run, "--out", out, "--no-progress", check=True)
    return out, p
