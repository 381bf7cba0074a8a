"""``gaitforge``'s parser: every flag or argument error is one line naming it, exit 2, no usage block."""

from __future__ import annotations

import pytest

from gaitforge.cli import main


@pytest.mark.parametrize("argv, needle", [
    ([], "the following arguments are required: COMMAND (see gaitforge --help)"),
    (["fly"], "argument COMMAND: invalid choice: 'fly'"),
    (["train", "--steps", "abc"], "argument --steps: invalid int value: 'abc' (see gaitforge train --help)"),
    (["train", "--seed", "-3"], "argument --seed: must be in [0, 4294967295], got -3"),
    (["train", "--bogus"], "unrecognized arguments: --bogus"),
    (["play"], "the following arguments are required: RUN (see gaitforge play --help)"),
    (["report", "somewhere"], "the following arguments are required: --out (see gaitforge report --help)"),
    (["bench", "--windows", "0"], "argument --windows: must be at least 1, got 0 (see gaitforge bench --help)"),
    (["body", "--out", "x.xml", "--actuation", "wings"], "argument --actuation: invalid choice: 'wings'"),
])
def test_parser_errors_are_one_line(argv, needle, capsys):
    with pytest.raises(SystemExit) as e:
        main(argv)
    out = capsys.readouterr()
    assert e.value.code == 2 and out.out == ""
    lines = out.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("gaitforge: error: ") and needle in lines[0], out.err


def test_help_and_version_still_exit_0(capsys):
    for argv in (["--help"], ["train", "--help"], ["--version"]):
        with pytest.raises(SystemExit) as e:
            main(argv)
        assert e.value.code == 0
    assert "usage: gaitforge train" in capsys.readouterr().out
