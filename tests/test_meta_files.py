"""A run's run.json or a sweep's sweep.json that is garbage (binary, invalid UTF-8, not JSON, nested past
the parser's depth, a list, another format or version, a folder): every command that opens the directory
says so in one line and exits 2, with no traceback and nothing in the directory touched.  In-process
(``one_line_error``): the real entry point's exit is tested in tests/run/test_train_cli.py."""

from __future__ import annotations

import json
import random

import pytest

RUN, SWEEP = ("run.json", "gaitforge.run"), ("sweep.json", "gaitforge.sweep")

#: command -> (the meta file it reads, its argv with DIR and OUT to fill in)
COMMANDS = {
    "report RUN": (RUN, ["report", "DIR", "--out", "OUT"]),
    "eval": (RUN, ["eval", "DIR"]),
    "train --resume": (RUN, ["train", "--resume", "DIR"]),
    "sweep --resume": (SWEEP, ["sweep", "--resume", "DIR"]),
    "sweep-report": (SWEEP, ["sweep-report", "DIR"]),
    "report SWEEP": (SWEEP, ["report", "DIR", "--out", "OUT"]),
}


def _meta(fmt: str, **kv) -> bytes:
    return json.dumps({"format": fmt, "version": 1, "spec": {}, **kv}).encode()


#: what the meta file holds (None: it is a folder) -> (its bytes from the format name, what the error says)
BAD = {
    "random bytes": (lambda fmt: random.Random(0).randbytes(512), "is unreadable"),
    "invalid UTF-8": (lambda fmt: _meta(fmt)[:-1] + b', "note": "\xff\xfe"}', "is unreadable"),
    "empty": (lambda fmt: b"", "is unreadable"),
    "YAML, not JSON": (lambda fmt: f"format: {fmt}\nversion: 1\n".encode(), "is unreadable"),
    "nested too deep": (lambda fmt: b"[" * 100_000, "is unreadable"),
    "a JSON list": (lambda fmt: b"[" + _meta(fmt) + b"]", "has another format"),
    "another format": (lambda fmt: _meta("gaitforge.other"), "has another format"),
    "another version": (lambda fmt: _meta(fmt, version=99), "format version 99 is not supported"),
    "a folder": (None, "is not a file"),
}


def _snapshot(d):
    return {p.relative_to(d): p.read_bytes() if p.is_file() else None for p in sorted(d.rglob("*"))}


@pytest.mark.parametrize("content", BAD)
@pytest.mark.parametrize("command", COMMANDS)
def test_a_garbage_meta_file_is_a_one_line_error(one_line_error, tmp_path, command, content):
    (filename, fmt), argv = COMMANDS[command]
    make, needle = BAD[content]
    d = tmp_path / "dir"
    d.mkdir()
    if make is None:
        (d / filename).mkdir()
    else:
        (d / filename).write_bytes(make(fmt))
    before = _snapshot(d)
    line = one_line_error([{"DIR": d, "OUT": tmp_path / "out"}.get(a, a) for a in argv])
    assert needle in line and str(d) in line, line
    assert _snapshot(d) == before
