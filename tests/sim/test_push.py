"""Random shoves of the training bodies (sim/push.py): when they come, how hard, from which generator, and that
nothing else changes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.config import ConfigError
from gaitforge.run.config import RunConfig
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.sim.push import PushConfig, push

GENOMES = [Genome.default(), sample_mutated_default(np.random.default_rng(1))]


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def test_kicks_land_on_whole_intervals_within_the_speed_and_repeat_from_the_generator():
    steps = np.array([0, 10, 20, 7, 30, 11])
    rngs = [np.random.default_rng(k) for k in range(len(steps))]
    v = np.zeros((len(steps), 2))
    kicked = push(v, steps, 10, 0.8, lambda i: rngs[i])
    assert kicked.tolist() == [1, 2, 4]  # never at an episode's first step
    size = np.linalg.norm(v, axis=1)
    assert np.all(size[[0, 3, 5]] == 0.0) and np.all((size[kicked] > 0) & (size[kicked] <= 0.8))
    again = np.zeros_like(v)
    push(again, steps, 10, 0.8, lambda i: np.random.default_rng(int(i)))
    np.testing.assert_array_equal(again, v)
    angles = [math.atan2(v[i, 1], v[i, 0]) for i in kicked]
    assert len(set(np.round(angles, 6))) == 3  # each env its own direction


def _velocities(push_cfg, steps=120):
    task = RunConfig().task_config(0)
    b = GoalReachBatch(GENOMES, RunConfig().body_config(), task, seed=3)
    b.set_push(push_cfg)
    for i in range(b.n):
        b.reset_env(i)
    out = []
    for _ in range(steps):
        b.step(np.zeros((b.n, b.nu)))
        out.append(b.state[:, b._iv:b._iv + 3].copy())
    return np.array(out), b


def test_a_pushed_batch_is_the_plain_one_until_the_first_kick_then_moves_by_at_most_the_speed():
    plain, _ = _velocities(None)
    off, _ = _velocities(PushConfig(speed=0.0, interval=1.0))
    np.testing.assert_array_equal(off, plain)  # speed 0: bit for bit the unpushed batch
    pushed, b = _velocities(PushConfig(speed=0.6, interval=1.0))
    every = PushConfig(speed=0.6, interval=1.0).every(b.control_dt)
    assert every == 25
    np.testing.assert_array_equal(pushed[:every], plain[:every])  # the first kick: after one interval
    jump = np.linalg.norm(pushed[every, :, :2] - plain[every, :, :2], axis=1)
    assert np.all(jump > 0.01) and np.all(jump < 0.6 + 0.05)  # what a kick of <= 0.6 m/s leaves after a step
    assert np.abs(pushed[every, :, 2] - plain[every, :, 2]).max() < 0.05  # horizontal: no vertical kick


def test_the_run_config_validates_and_saves_the_section():
    cfg = RunConfig.from_dict({"push": {"speed": 0.5, "interval": 3}})
    assert cfg.push == PushConfig(speed=0.5, interval=3) and cfg.to_dict()["push"] == {"speed": 0.5, "interval": 3}
    assert RunConfig().push.on is False  # the default run is not pushed
    for bad, key in (({"speed": -0.1}, "push.speed"), ({"speed": 9.0}, "push.speed"), ({"interval": 0}, "push.interval"),
                     ({"interval": float("inf")}, "push.interval"), ({"speed": True}, "push.speed")):
        with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
            RunConfig.from_dict({"push": bad})


def test_eval_of_a_pushed_run_is_not_pushed(tiny_run, tmp_path, run_cli):
    """The judge's episodes are the same with push.speed set in the run's config: eval never pushes."""
    import json
    import shutil

    import yaml

    run = tmp_path / "run"
    shutil.copytree(tiny_run, run)
    args = ("eval", run, "--episodes", "2", "--seed", "5", "--json")
    plain = run_cli(*args, tmp_path / "plain.json", check=True)
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    cfg["push"] = {"speed": 2.0, "interval": 0.1}
    (run / "config.yaml").write_text(yaml.safe_dump(cfg))
    run_cli(*args, tmp_path / "pushed.json", check=True)
    a, b = (json.loads((tmp_path / f).read_text()) for f in ("plain.json", "pushed.json"))
    assert a == b and plain.returncode == 0


def test_a_pushed_run_resumes_bit_for_bit_and_is_not_the_plain_run(tmp_path, tiny_run):
    """Killed between checkpoints and resumed, a pushed tiny run writes what the uninterrupted one does; its
    generations are not the plain tiny run's (the trainer's bodies are pushed), though they start from the same
    bodies and seed."""
    from kill_resume import killed_and_resumed

    from gaitforge.run.store import RunDir

    ref, run = killed_and_resumed(tmp_path, "ga", "--set", "push.speed=1.5", "--set", "push.interval=0.2")
    assert RunDir(run).config()["push"] == {"speed": 1.5, "interval": 0.2}
    plain, pushed = RunDir(tiny_run).metrics(), RunDir(ref).metrics()
    keys = [k for k in plain[0] if k not in ("steps_per_s", "wall_time")]
    assert [plain[0][k] for k in ("generation", "steps")] == [pushed[0][k] for k in ("generation", "steps")]
    assert [[r[k] for k in keys] for r in plain[:5]] != [[r[k] for k in keys] for r in pushed[:5]]
