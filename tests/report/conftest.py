"""The real report of the session's tiny run (``tiny_run``, tests/conftest.py), shared by the report tests."""

import pytest


@pytest.fixture(scope="session")
def report(tiny_run, run_cli, tmp_path_factory):
    """``gaitforge report`` of the tiny run: (output directory, CompletedProcess)."""
    out = tmp_path_factory.mktemp("report_out") / "report"
    p = run_cli("report", tiny_run, "--out", out, "--no-progress", check=True)
    return out, p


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
