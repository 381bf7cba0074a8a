"""Collected runs of results/ (their small files and final policy) copied into a temporary folder, with the empty
population.jsonl a run directory has, and the one real episode the ONNX and glTF tests share."""

import shutil
from dataclasses import replace
from pathlib import Path

import pytest

RESULTS = Path(__file__).resolve().parents[2] / "results"
WEB = Path(__file__).resolve().parents[2] / "web"


def collected(tmp: Path, rel: str) -> Path:
    """results/<rel> as a run directory under `tmp`."""
    dest = tmp / Path(rel).name
    if not dest.exists():
        shutil.copytree(RESULTS / rel, dest)
        (dest / "population.jsonl").touch()
    return dest


@pytest.fixture(scope="session")
def runs_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("collected")


@pytest.fixture(scope="session")
def walk_run(runs_dir):
    """The walking task's co-evolved run (seed 0): a policy that reaches held-out goals."""
    return collected(runs_dir, "walking/coevo-s0")


def episode_task(run, goal_distance=15.0, goal_angle=30.0, steps=500):
    cfg = run.cfg
    last = cfg.task_config(len(cfg.lesson_list()) - 1)
    return replace(last.at_full_relief(), goal_distance=goal_distance, max_goal_angle=goal_angle,
                   max_episode_steps=steps)


@pytest.fixture(scope="session")
def walk_episode(walk_run):
    """(run data, SB3 policy, recording): one deterministic episode of the best body to a goal 15 m away."""
    from gaitforge.media.episode import record
    from gaitforge.analysis.evaluate import load_body
    from gaitforge.run.store import RunData

    run = RunData(walk_run)
    act, _ = run.load_policy()
    rec = record(load_body(run, "best"), run.cfg.body_config(), episode_task(run), act, seed=0,
                 world=run.cfg.world_model())
    return run, act, rec


def validate(*files):
    """The Khronos glTF validator's report per file (web/validate.mjs): a list of dicts."""
    import json
    import subprocess

    assert (WEB / "node_modules" / "gltf-validator").is_dir(), "gltf-validator missing: bash scripts/setup.sh --test"
    p = subprocess.run(["node", str(WEB / "validate.mjs"), *map(str, files)], capture_output=True, text=True,
                       timeout=300)
    assert p.stdout, p.stderr
    return [json.loads(line) for line in p.stdout.splitlines()]


@pytest.fixture(scope="session")
def gltf_validator():
    return validate


@pytest.fixture(scope="session")
def collect(runs_dir):
    return lambda rel: collected(runs_dir, rel)
