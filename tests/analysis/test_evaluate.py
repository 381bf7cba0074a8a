"""``gaitforge eval`` and the Gymnasium env built from a run: figures, determinism, SB3 loading, bad input."""

import json

import gymnasium as gym
import numpy as np
import pytest

import gaitforge
from gaitforge.body.genome import Genome
from gaitforge.analysis.gait import LABELS


@pytest.fixture
def walk_run(tiny_run):
    """The report tests' tiny run: the walking task (the tiny preset's)."""
    return tiny_run


@pytest.fixture
def cli(run_cli):
    return run_cli


def test_eval_reports_arrivals_falls_and_a_label_and_is_deterministic(walk_run, cli, tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    for f in (a, b):
        p = cli("eval", str(walk_run), "--episodes", "3", "--goal-distance", "7", "--goal-angle", "180",
                "--time-limit", "2", "--json", str(f), check=True)
    assert "arrivals" in p.stdout and "gait:" in p.stdout
    assert a.read_bytes() == b.read_bytes()
    doc = json.loads(a.read_text())
    assert doc["episodes"] == 3 and len(doc["per_episode"]) == 3 and doc["body"] == "best"
    assert doc["goal_distance_m"] == 7.0 and doc["goal_angle_deg"] == 180.0 and doc["time_limit_s"] == 2.0
    for k in ("arrivals", "falls", "late_progress_share"):
        assert 0.0 <= doc[k] <= 1.0
    assert doc["arrivals"] == np.mean([e["outcome"] == "reached goal" for e in doc["per_episode"]])
    assert doc["label"] in LABELS
    assert all(e["duration_s"] <= 2.0 + 1e-9 for e in doc["per_episode"])


def test_eval_on_a_goal_inside_the_radius_arrives_every_time(walk_run, cli, tmp_path):
    f = tmp_path / "e.json"
    cli("eval", str(walk_run), "--body", "default", "--episodes", "2", "--goal-distance", "3", "--json", str(f),
        check=True)
    doc = json.loads(f.read_text())
    assert doc["arrivals"] == 1.0 and doc["median_time_to_goal_s"] == pytest.approx(0.04)


@pytest.mark.parametrize("args, needle", [
    (["--episodes", "0"], "--episodes must be >= 1"),
    (["--goal-angle", "200"], "--goal-angle must be in [0, 180]"),
    (["--goal-distance", "-1"], "--goal-distance must be a finite number > 0"),
    (["--body", "missing.json"], "--body missing.json: cannot read"),
])
def test_bad_eval_input_is_one_line(walk_run, cli, args, needle):
    p = cli("eval", str(walk_run), *args)
    assert p.returncode == 2 and needle in p.stderr and p.stderr.count("\n") == 1 and "Traceback" not in p.stderr


def test_eval_refuses_genomes_that_break_a_constraint_or_do_not_fit(walk_run, cli, tmp_path):
    bad = Genome.default().to_dict()
    bad["sections"]["front_lower_leg"] = [1.0, 2.5, 1.0]  # front legs longer than back legs
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(bad))
    p = cli("eval", str(walk_run), "--body", str(f))
    assert p.returncode == 2 and "violates: equal_leg_length" in p.stderr and p.stderr.count("\n") == 1
    wrong = tmp_path / "wrong.json"
    short = Genome.default().to_dict()
    del short["sections"]["tail"]  # a body of another plan: not this policy's 24 genome numbers
    wrong.write_text(json.dumps(short))
    p = cli("eval", str(walk_run), "--body", str(wrong))
    assert p.returncode == 2 and "Traceback" not in p.stderr and p.stderr.count("\n") == 1


def test_eval_of_a_directory_that_is_not_a_run(cli, tmp_path):
    p = cli("eval", str(tmp_path))
    assert p.returncode == 2 and "is not a gaitforge run" in p.stderr and list(tmp_path.iterdir()) == []


def test_gym_make_takes_a_run_a_genome_and_a_lesson_and_sb3_loads_the_policy(walk_run):
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    env = gym.make(gaitforge.ENV_ID, run=str(walk_run), goal_distance=9.0, max_goal_angle=45.0)
    base = env.unwrapped
    assert base.task_cfg.goal_distance == 9.0 and base.task_cfg.max_goal_angle == 45.0
    assert base.genome == Genome.load(walk_run / "best" / "genome.json")
    assert base.model.nu == 33 and base.data.qpos.shape == (base.model.nq,)
    venv = VecNormalize.load(str(walk_run / "best" / "vecnormalize.pkl"), DummyVecEnv([lambda: env]))
    venv.training, venv.norm_reward = False, False
    model = PPO.load(str(walk_run / "best" / "policy.zip"), device="cpu")
    obs = venv.reset()
    assert obs.shape == (1, 140)
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (1, 33)
    obs, reward, done, info = venv.step(action)
    assert set(info[0]["reward_terms"]) == {"walk", "arrival", "action", "fall", "healthy", "retreat", "upright",
                                            "ang_vel_xy", "lin_vel_z"}
    # the same body from its file, a dict and a lesson of the default preset
    g = walk_run / "best" / "genome.json"
    for spec in (str(g), json.loads(g.read_text())):
        e = gym.make(gaitforge.ENV_ID, genome=spec, lesson=2).unwrapped
        assert e.genome == base.genome and e.task_cfg.max_goal_angle == 60.0
    seed = gym.make(gaitforge.ENV_ID, preset="seed", lesson=1).unwrapped
    assert seed.observation_space.shape == (92,) and seed.task_cfg.kind == "seed"
