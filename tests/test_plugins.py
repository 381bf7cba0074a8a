"""Plug-in points from outside the package: a body plan, a reward term and a task, each one module under
tests/plugins/, built, stepped and trained a few rounds through the real trainer and CLI."""

import csv
import importlib
import json
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from gaitforge.body.genome import Genome, is_valid
from gaitforge.body.plan import get_plan
from gaitforge.cli import main
from gaitforge.run.config import RunConfig, resolve, yaml_load
from gaitforge.sim.backend import make_backend
from gaitforge.config import ConfigError
from gaitforge.task import kinds, seed_goal, walk
from gaitforge.world.scene import build_model

PLUGINS = Path(__file__).parent / "plugins"
TOY_PLAN = "toy_body:PLAN"


@pytest.fixture
def plugins_on_path(monkeypatch):
    monkeypatch.syspath_prepend(str(PLUGINS))


@pytest.fixture
def toy_task(plugins_on_path):
    """The toy task, registered by whichever test imports it, forgotten after the test."""
    yield
    kinds.remove("stand")
    sys.modules.pop("toy_task", None)


@pytest.fixture
def toy_term(plugins_on_path):
    """The toy reward term added (by importing its module) for one test, and removed after it."""
    module = importlib.import_module("toy_reward")
    importlib.reload(module)  # registers again if an earlier test removed it
    yield module.TERM
    walk.remove_reward_term(module.TERM)
    sys.modules.pop("toy_reward", None)


# --------------------------------------------------------------------------- body plan

def test_toy_plan_builds_three_parts_with_its_sizes_and_stands_on_its_feet(plugins_on_path):
    plan = get_plan(TOY_PLAN)
    assert plan.parts == ("torso", "left_leg", "right_leg") and plan.genome_shape == (2, 3)
    assert plan.action_size == 6 and walk.observation_size(plan) == 13 + 3 * 6 + 2 + 6
    assert seed_goal.observation_size(plan) == 22 + 2 * 6 + 2
    g = Genome.default(plan)
    assert is_valid(g) and not is_valid(Genome(np.full((2, 3), 2.5), plan))  # out of the plan's bounds
    cfg = resolve("tiny", sets=[f"body.plan={TOY_PLAN}"])
    model = build_model(g, cfg.body_config())
    assert model.nu == 6 and model.nq == 7 + 6
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(model.nbody)]
    assert names == ["world", "goal", *plan.parts]  # the arena's bodies, then the creature's three
    bodies = [g, Genome(np.full((2, 3), 1.5), plan)]
    sim = make_backend(bodies, cfg.body_config(), cfg.task_config(0), seed=0)
    try:
        assert sim.obs_size == 39 and sim.nu == 6
        for i in range(2):
            obs = sim.reset_env(i)
            assert obs.shape == (39,)
            np.testing.assert_array_equal(sim.foot_contacts(i), [1.0, 1.0])  # both feet on the floor at rest
            assert sim.root_position(i)[2] == pytest.approx(plan.placement(bodies[i].scales).torso_height,
                                                            abs=1e-9)
            np.testing.assert_array_equal(obs[walk.observation_structure(plan)["foot_contact"]], [1.0, 1.0])
        r = sim.step(np.zeros((2, 6)))
        assert r.obs.shape == (2, 39) and set(r.terms) == set(walk.reward_terms())
    finally:
        sim.close()


@pytest.mark.slow
def test_toy_plan_trains_a_few_rounds_through_the_cli(plugins_on_path, tmp_path, capsys):
    out = tmp_path / "toy"
    rc = main(["train", "--preset", "tiny", "--set", f"body.plan={TOY_PLAN}", "--threads", "1", "--no-progress",
               "--out", str(out)])
    assert rc == 0, capsys.readouterr().err
    with open(out / "metrics.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["generation"]) for r in rows] == [0, 1, 2, 3, 4]
    assert all(int(r["episodes"]) >= 4 for r in rows)
    pop = [json.loads(x) for x in (out / "population.jsonl").read_text().splitlines()]
    assert len(pop) == 5 * 4
    assert {p["genome"]["plan"] for p in pop} == {"toy_biped"}
    assert all(list(p["genome"]["sections"]) == ["torso", "leg"] for p in pop)
    # the search bred within the plan's bounds: some body differs from the default
    scales = np.array([[p["genome"]["sections"][s] for s in ("torso", "leg")] for p in pop])
    assert scales.min() >= 0.5 and scales.max() <= 2.0 and np.any(scales != 1.0)
    best = Genome.load(out / "best" / "genome.json")
    assert best.plan is get_plan(TOY_PLAN) and is_valid(best)
    assert mujoco.MjModel.from_xml_path(str(out / "best" / "body.xml")).nu == 6


def test_an_unknown_body_plan_is_a_one_line_error(one_line_error, tmp_path):
    line = one_line_error(["train", "--preset", "tiny", "--set", "body.plan=dragon", "--out", tmp_path / "x"])
    assert "body.plan='dragon'" in line and "quadruped" in line and "hexapod" in line
    line = one_line_error(["train", "--preset", "tiny", "--set", "body.plan=no_such_module:PLAN", "--out",
                           tmp_path / "y"])
    assert "body.plan='no_such_module:PLAN'" in line


# --------------------------------------------------------------------------- reward term

def test_toy_term_is_a_weighted_named_term_of_the_step(toy_term):
    cfg = resolve("default", sets=[f"task.rewards.{toy_term}=2.0"])
    assert cfg.task.rewards[toy_term] == 2.0 and resolve("default").task.rewards[toy_term] == 0.5
    env = __import__("gaitforge.sim.gym_env", fromlist=["GoalReachEnv"]).GoalReachEnv(
        task=cfg.task_config(0), body=cfg.body_config(), seed=0)
    try:
        env.reset(seed=0)
        for _ in range(5):
            _, reward, _, _, info = env.step(np.zeros(33))
            terms = info["reward_terms"]
            assert list(terms) == list(walk.REWARD_TERMS) + ["ang_vel_xy", "lin_vel_z", toy_term]
            z = float(env.data.qpos[2])
            assert terms[toy_term] == 2.0 * z and z > 0.5  # the torso's height, weighted, positive
            assert reward == pytest.approx(sum(terms.values()), abs=1e-12)
    finally:
        env.close()


def test_toy_term_adds_to_the_returns_a_run_trains_on(toy_term, tmp_path):
    """The first round's episodes are the same with or without the term (the policy has not learned yet):
    their lengths match, and their returns grow by the term, the torso's height every step."""
    from gaitforge.run.store import RunDir
    from gaitforge.run.trainer import Trainer

    first = {}
    for w in (0.0, 1.0):
        cfg = resolve("tiny", sets=[f"task.rewards.{toy_term}={w}", "total_steps=800", "nthread=1"])
        run = RunDir.create(tmp_path / f"w{w}", cfg.to_dict(), "tiny")
        trainer = Trainer(cfg, run)
        try:
            trainer.restore()
            trainer.train(progress=False)
        finally:
            trainer.close()
        first[w] = run.metrics()[0]
        assert len(run.metrics()) == 2
    assert first[1.0]["episode_length_mean"] == first[0.0]["episode_length_mean"]
    gain = first[1.0]["episode_return_mean"] - first[0.0]["episode_return_mean"]
    # each step pays the torso's height, about 0.6-1.3 m for the tiny run's bodies
    assert 0.3 * first[0.0]["episode_length_mean"] < gain < 1.5 * first[0.0]["episode_length_mean"]


# --------------------------------------------------------------------------- task

def test_a_toy_task_is_one_module_and_its_registration(toy_task):
    cfg = resolve("tiny", sets=["task.kind=toy_task:TASK", "task.height_weight=2.0"])
    assert cfg.task.kind == "toy_task:TASK" and cfg.task.height_weight == 2.0 and "stand" in kinds.known_tasks()
    task = cfg.task_config(0)
    assert task.kind == "stand" and task.height_weight == 2.0 and task.max_episode_steps == 100
    assert resolve("tiny", sets=["task.kind=stand"]).task.height_weight == 1.0  # registered: known by its name
    with pytest.raises(ConfigError, match="task.height_weight=-1"):
        resolve("tiny", sets=["task.kind=stand", "task.height_weight=-1"])
    plan = cfg.body.body_plan()
    sim = make_backend([Genome.default(plan)] * 2, cfg.body_config(), task, seed=0)
    try:
        obs = [sim.reset_env(i) for i in range(2)]
        assert sim.obs_size == 2 + 2 * plan.n_joints + len(plan.feet) == len(obs[0])
        assert obs[0][0] == pytest.approx(1.0) and obs[0][1] == pytest.approx(1.0)  # at its reset height, upright
        r = sim.step(np.zeros((2, sim.nu)))
        assert r.term_names == ("height", "action") and not r.reached.any()
        z = np.array([sim.root_position(i)[2] for i in range(2)])
        np.testing.assert_allclose(r.terms["height"], 2.0 * z / sim.start_z)
        np.testing.assert_array_equal(r.terms["action"], 0.0)
        np.testing.assert_allclose(r.reward, r.terms["height"] + r.terms["action"])
        np.testing.assert_allclose(r.obs[:, 0], z / sim.start_z, rtol=1e-6)
    finally:
        sim.close()


def test_a_toy_task_trains_a_tiny_run_through_the_cli(toy_task, tmp_path, capsys):
    out = tmp_path / "stand"
    rc = main(["train", "--preset", "tiny", "--set", "task.kind=toy_task:TASK", "--threads", "1", "--no-progress",
               "--out", str(out)])
    assert rc == 0, capsys.readouterr().err
    with open(out / "metrics.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["generation"]) for r in rows] == [0, 1, 2, 3, 4] and sum(int(r["steps"]) > 0 for r in rows) == 5
    # every episode stood for some steps at about its reset height: its return is near its length
    for r in rows:
        if int(r["episodes"]):
            length, ret = float(r["episode_length_mean"]), float(r["episode_return_mean"])
            assert 0.5 * length < ret < 1.2 * length
    saved = RunConfig.from_dict(yaml_load((out / "config.yaml").read_text()))
    assert saved.task.kind == "toy_task:TASK" and saved.task.height_weight == 1.0
