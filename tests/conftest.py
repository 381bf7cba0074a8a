"""Import gaitforge before anything imports mujoco: it picks the headless GL backend and registers the env.

Fixtures shared by every test directory:

- ``run_cli``: ``gaitforge(...)``, the real CLI in a process of its own (``cli_process``: forked from a server
  that has the imports done, or ``python -m gaitforge.cli`` where a fork cannot stand in; ``GAITFORGE_TEST_SPAWN=1``
  makes every call the latter);
- ``one_line_error``: a ``gaitforge`` command in-process that must fail with one line and exit 2;
- ``train_once``: a real run trained once per test session, once across pytest-xdist's workers too, shared by
  the tests that only need a finished run; ``tiny_run`` and ``tiny_run_twin`` (each with its ``..._output``) are two;
  ``build_once``: the same for anything else slow that tests only read (a report of a run, its map).

The ``slow`` marker (pyproject.toml) marks the tests that train or run long, and every test that reads a run of
``train_once`` (``pytest_collection_modifyitems``); ``pytest -m "not slow"`` is the quick loop.
"""

import fcntl
import json
import os
import shutil
from pathlib import Path

import pytest

# One thread a training, in this process and in the CLI's (unless a test names its own): the two pytest-xdist
# workers fill the two cores, and a second thread of each would only wait for its turn (results do not depend on
# thread counts: tested).
os.environ.setdefault("GAITFORGE_THREADS", "1")

import gaitforge  # noqa: E402,F401
from cli_process import run_gaitforge  # noqa: E402


def pytest_collection_modifyitems(items):
    """A test that reads a run trained for the session (``train_once`` or ``build_once``, under any fixture) is
    slow, as one that trains its own.  Under pytest-xdist the slow tests go first (in their order), so that the workers' last tests
    are short ones and they end together."""
    for item in items:
        if {"train_once", "build_once"} & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)
    if os.environ.get("PYTEST_XDIST_WORKER"):
        items.sort(key=lambda item: item.get_closest_marker("slow") is None)


@pytest.fixture(scope="session")
def run_cli():
    return run_gaitforge


def _session_dir(tmp_path_factory) -> Path:
    """A folder of this test session, the same for all of pytest-xdist's workers (their common parent)."""
    base = tmp_path_factory.getbasetemp()
    return (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "shared-runs"


def _build_once(tmp_path_factory, name: str, build) -> tuple[Path, dict]:
    """``build(DIR)`` -> a JSON-able dict, done once per test session into DIR = the session's folder `name` (the
    first worker to ask builds it, under a file lock; the others wait and read it).  Returns (DIR, that dict)."""
    root = _session_dir(tmp_path_factory)
    root.mkdir(parents=True, exist_ok=True)
    out, done = root / name, root / f"{name}.json"
    with open(root / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(out, ignore_errors=True)  # a build that failed in another worker
            done.write_text(json.dumps(build(out)))
    return out, json.loads(done.read_text())


def _train_once(tmp_path_factory, name: str, *train_args, timeout=600, fresh=False) -> tuple[Path, dict]:
    """The run `name` of ``gaitforge train *train_args --out DIR --no-progress``, trained once per test session.
    Returns (DIR, {"stdout", "stderr"} of that training)."""
    def train(out: Path) -> dict:
        p = run_gaitforge("train", *train_args, "--out", out, "--no-progress", check=True, timeout=timeout,
                          fresh=fresh)
        return {"stdout": p.stdout, "stderr": p.stderr}

    return _build_once(tmp_path_factory, name, train)


@pytest.fixture(scope="session")
def train_once(tmp_path_factory):
    """train_once(name, *train_args) -> (run directory, {"stdout", "stderr"}): ``gaitforge train *train_args``
    trained once per test session under the name `name`, for every test that asks.  Read it; a test that changes
    a run copies it first (``shutil.copytree``: a run's files name each other by relative paths)."""
    return lambda name, *train_args, timeout=600, fresh=False: _train_once(tmp_path_factory, name, *train_args,
                                                                        timeout=timeout, fresh=fresh)


@pytest.fixture(scope="session")
def build_once(tmp_path_factory):
    """build_once(name, build) -> (DIR, build(DIR)'s dict): anything slow that tests only read (a report, a map),
    built once per test session, once across pytest-xdist's workers too."""
    return lambda name, build: _build_once(tmp_path_factory, name, build)


@pytest.fixture(scope="session")
def tiny_run(train_once):
    """A finished 'tiny' run directory (2,000 steps, 5 generations of 4 bodies, the preset's seed)."""
    return train_once("tiny", "--preset", "tiny")[0]


@pytest.fixture(scope="session")
def tiny_run_output(train_once):
    """{"stdout", "stderr"} of the training of ``tiny_run``."""
    return train_once("tiny", "--preset", "tiny")[1]


@pytest.fixture(scope="session")
def tiny_run_twin(train_once):
    """``tiny_run`` trained again, by a new interpreter (its own hash seed): what the same seed repeats."""
    return train_once("tiny-twin", "--preset", "tiny", fresh=True)[0]


@pytest.fixture(scope="session")
def tiny_run_twin_output(train_once):
    """{"stdout", "stderr"} of the training of ``tiny_run_twin``."""
    return train_once("tiny-twin", "--preset", "tiny", fresh=True)[1]


@pytest.fixture(scope="session")
def tiny_map_run(build_once):
    """A tiny MAP-Elites run (2,000 steps, 5 generations of 4 bodies) with the map its training drew, then drawn again
    by ``gaitforge map`` (1 episode a cell, 1 video), made once per test session: (run directory, a namespace of the
    map command's stdout and stderr).  Read it; copy it to change it."""
    from types import SimpleNamespace

    def build(out):
        t = run_gaitforge("train", "--preset", "tiny", "--set", "search.algorithm=map_elites", "--out", out,
                          "--no-progress", check=True, timeout=600)
        assert f"wrote {out / 'map' / 'index.html'}" in t.stdout
        assert "cells of leg_torso_length x mass hold a body" in t.stdout
        assert json.loads((out / "map" / "map.json").read_text())["episodes"] == 5  # the end of training draws it
        p = run_gaitforge("map", out, "--episodes", "1", "--videos", "1", "--no-progress", check=True, timeout=600)
        return {"stdout": p.stdout, "stderr": p.stderr}

    out, p = build_once("tiny-map", build)
    return out, SimpleNamespace(**p)


@pytest.fixture
def one_line_error(capsys):
    """check(argv) runs ``gaitforge argv`` in-process, asserts exit 2 (returned, or argparse's SystemExit) with one
    'gaitforge: error: ' line and no traceback on stderr, and returns that line."""
    from gaitforge.cli import main

    def check(argv):
        try:
            rc = main([str(a) for a in argv])
        except SystemExit as e:
            rc = e.code
        err = capsys.readouterr().err
        assert rc == 2, err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("gaitforge: error: "), err
        assert "Traceback" not in err
        return lines[0]

    return check
