"""Outcomes of whole runs of the walking task: a lesson advances, a resume repeats everything, a policy learns."""

import csv

import numpy as np
import pytest
import yaml

from gaitforge.run.store import RunDir

#: Lesson 0's goal starts inside its radius (every episode arrives on its first step), lesson 1's is far.
EASY_THEN_FAR = {
    "total_steps": 2400, "population": 4, "round_steps": 400, "checkpoint_every": 1, "drawn_bodies": {"count": 0},
    "curriculum": {"lessons": [{"distance": 5.0, "angle": 0.0, "radius": 6.0, "threshold": 0.8, "time_limit": 0.0},
                               {"distance": 30.0, "angle": 90.0, "radius": 6.0, "threshold": 0.8, "time_limit": 0.0}],
                   "min_lesson_length": 4, "window": 4},
    "task": {"max_episode_steps": 100},
}


def _table(path):
    """metrics.csv without its timing columns."""
    with open(path / "metrics.csv") as f:
        return [{k: v for k, v in r.items() if k not in ("steps_per_s", "wall_time")} for r in csv.DictReader(f)]


def _policy_params(path):
    from stable_baselines3 import PPO

    model = PPO.load(path / "best" / "policy.zip", device="cpu")
    return {k: v.numpy().copy() for k, v in model.policy.state_dict().items()}


@pytest.fixture(scope="session")
def easy_config(tmp_path_factory):
    p = tmp_path_factory.mktemp("easy") / "easy.yaml"
    p.write_text(yaml.safe_dump(EASY_THEN_FAR))
    return p


@pytest.fixture(scope="session")
def easy_run(train_once, easy_config):
    """(run directory, {"stdout", "stderr"}): EASY_THEN_FAR trained once for the session, uninterrupted."""
    return train_once("easy-then-far", "--config", easy_config)


def test_the_curriculum_advances_on_arrivals_and_the_goals_move(easy_run):
    out, p = easy_run
    assert "lesson 0 -> 1 at step 400 (generation 0, goal-reach rate 1.00)" in p["stdout"]
    run = RunDir.open(out)
    assert run.lessons() == [{"lesson": 0, "step": 0, "generation": 0, "goal_rate": None},
                             {"lesson": 1, "step": 400, "generation": 1, "goal_rate": 1.0}]
    rows = run.metrics()
    assert [r["lesson"] for r in rows] == [0, 1, 1, 1, 1, 1]
    assert [r["goal_distance"] for r in rows] == [5.0] + [30.0] * 5
    assert rows[0]["goal_rate"] == 1.0 and all(r["goal_rate"] == 0.0 for r in rows[1:])
    assert rows[0]["episode_length_mean"] == 1.0 and rows[1]["episode_length_mean"] > 1.0


def test_a_resume_across_a_lesson_change_repeats_the_whole_run(tmp_path, run_cli, easy_config, easy_run):
    """Stopped after the first generation (the one that passes lesson 0), then resumed: every table,
    the lessons, the best body and its history and the final policy's weights are the uninterrupted run's."""
    a, b = easy_run[0], tmp_path / "b"
    run_cli("train", "--config", str(easy_config), "--steps", "400", "--out", str(b), "--no-progress", check=True)
    assert [r["lesson"] for r in RunDir.open(b).metrics()] == [0]
    assert len(RunDir.open(b).lessons()) == 2  # lesson 1 was entered at the end of its only generation
    p = run_cli("train", "--resume", str(b), "--steps", "2400", "--no-progress", check=True)
    assert "resuming" in p.stdout
    assert _table(a) == _table(b)
    for f in ("population.jsonl", "lessons.json", "best/genome.json", "best/history.jsonl", "best/body.xml"):
        assert (a / f).read_bytes() == (b / f).read_bytes(), f
    pa, pb = _policy_params(a), _policy_params(b)
    assert pa.keys() == pb.keys() and all(np.array_equal(pa[k], pb[k]) for k in pa)


#: What the learning test trains: 80 k steps of the default task (lesson 0: 15 m straight ahead) on 4 bodies, all the
#: default one (the GA breeds no other, and none is drawn), so that PPO alone changes what the episodes earn.
LEARNING_RUN = ["--steps", "80000", "--set", "population=4", "--set", "round_steps=4000",
                "--set", "drawn_bodies.count=0", "--set", "search.ga.mutate=false", "--seed", "1"]
#: The rise it asserts, in mean episode return, from the first 5 generations to the last 10 (see the test).
LEARNED_RISE = 5.0


@pytest.mark.slow
def test_ppo_learns_a_return_well_above_a_random_policys(tmp_path, run_cli):
    """PPO raises the return it trains on: over 80 k steps (20 generations of 4,000) on the default body, the mean
    return of the training episodes of the last 10 generations is LEARNED_RISE above that of the first 5 (the
    randomly initialised policy and its first updates: -17 to -20, most episodes ending in a fall).

    Measured on an AMD EPYC (2 shared cores), last 10 minus first 5, this configuration, seeds 0-4, native numerics:
    13.2, 12.9, 9.5, 9.7, 11.1 (mean 11.3, sd 1.8; seed 1, the test's: 12.9); seed 1 under GAITFORGE_NUMERICS=portable
    11.6.  With PPO's update disabled (SB3's PPO.train a no-op; everything else as here), seeds 0 and 1: 1.0 and -2.8.
    (Last 5 minus first 3, for comparison: 17.4, 18.9, 14.2, 9.4, 13.6; portable 17.0; no update -1.9, -3.8.)

    It replaces one set of 4 deterministic episodes of the final policy on the GA's best body against random actions
    (learned > random + 10): with the GA breeding, over seeds 0-2 here that margin was 14.9, 2.7 and 0.8 (7.2 against
    -5.9 on the developers' machine), and policies never updated scored -1.4, 3.5 and 0.4: the luck of one seed and of
    the body it bred, on both sides."""
    out = tmp_path / "run"
    run_cli("train", *LEARNING_RUN, "--out", str(out), "--no-progress", check=True, timeout=900)
    ret = [r["episode_return_mean"] for r in RunDir.open(out).metrics()]
    assert len(ret) == 20 and np.all(np.isfinite(ret)), ret
    early, late = float(np.mean(ret[:5])), float(np.mean(ret[-10:]))
    assert late > early + LEARNED_RISE, (early, late, np.round(ret, 1).tolist())


def test_reward_config_errors_are_one_line_and_touch_nothing(tmp_path, one_line_error):
    for sets, needle in ((["task.rewards.speed=1"], "unknown reward term 'task.rewards.speed'"),
                         (["task.rewards.fall=-1"], "task.rewards.fall=-1: a weight must be a finite number >= 0"),
                         (["body.actuation=muscles"], "body.actuation='muscles': must be one of"),
                         (["task.kind=swim"], "task.kind='swim': must be one of"),
                         (["curriculum.metric=fun"], "curriculum.metric='fun'"),
                         (["fitness=best"], "fitness='best'"),
                         (["round_steps=6000"], "do not fit in a round's 500 steps per body")):
        out = tmp_path / "x"
        assert needle in one_line_error(["train", *[a for s in sets for a in ("--set", s)], "--out", out,
                                         "--no-progress"]), sets
        assert not out.exists()


def test_lessons_json_and_config_record_the_walking_defaults(tiny_run):
    out = tiny_run
    cfg = RunDir.open(out).config()
    assert cfg["task"]["kind"] == "walk" and cfg["body"]["actuation"] == "pd_target"
    assert cfg["curriculum"]["metric"] == "arrivals" and cfg["fitness"] == "mean_return"
    assert set(cfg["task"]["rewards"]) == {"walk", "arrival", "action", "fall", "healthy", "retreat", "upright",
                                           "ang_vel_xy", "lin_vel_z"}
    assert cfg["curriculum"]["exam_episodes"] == 20
    assert RunDir.open(out).lessons()[0]["lesson"] == 0


#: Two far lessons that training cannot pass in a few rounds; an exam after every generation.
FAR_WITH_EXAMS = {
    "total_steps": 1200, "population": 4, "round_steps": 400, "checkpoint_every": 1, "drawn_bodies": {"count": 0},
    "curriculum": {"lessons": [{"distance": 30.0, "angle": 0.0, "radius": 6.0, "threshold": 0.8, "time_limit": 0.0},
                               {"distance": 30.0, "angle": 90.0, "radius": 6.0, "threshold": 0.8, "time_limit": 0.0}],
                   "min_lesson_length": 4, "window": 4, "exam_episodes": 4, "exam_every": 1, "exam_from": 0.0},
    "task": {"max_episode_steps": 100},
}


@pytest.mark.slow
def test_exams_that_fail_change_nothing_of_training(tmp_path, run_cli):
    """Exams are taken (each generation here) and fail (the goals are 30 m away): every table is the run's without
    exams, bit for bit, so an exam touches none of training's state or random streams."""
    with_exams, without = tmp_path / "exam.yaml", tmp_path / "plain.yaml"
    with_exams.write_text(yaml.safe_dump(FAR_WITH_EXAMS))
    plain = {**FAR_WITH_EXAMS, "curriculum": {**FAR_WITH_EXAMS["curriculum"], "exam_episodes": 0}}
    without.write_text(yaml.safe_dump(plain))
    a, b = tmp_path / "a", tmp_path / "b"
    p = run_cli("train", "--config", str(with_exams), "--out", str(a), "--no-progress", check=True)
    assert p.stdout.count("exam of lesson 0, 0% arrived (not passed)") == 3
    run_cli("train", "--config", str(without), "--out", str(b), "--no-progress", check=True)
    assert _table(a) == _table(b)
    for f in ("population.jsonl", "lessons.json", "best/history.jsonl"):
        assert (a / f).read_bytes() == (b / f).read_bytes(), f


@pytest.mark.slow
def test_a_lesson_passed_on_its_exam_is_recorded(tmp_path, monkeypatch, capsys):
    """The trainer's side of an exam that passes (the exam stubbed at 100 %): the lesson advances after the
    generation, lessons.json records the exam's share, and the next rounds play the next lesson."""
    from gaitforge.cli import main
    from gaitforge.run.trainer import Trainer

    monkeypatch.setattr(Trainer, "_exam", lambda self, pop, gen: 1.0)
    cfg = tmp_path / "exam.yaml"
    cfg.write_text(yaml.safe_dump(FAR_WITH_EXAMS))
    assert main(["train", "--config", str(cfg), "--out", str(tmp_path / "r"), "--no-progress"]) == 0
    assert "lesson 0 -> 1 at step 400 (generation 0, goal-reach rate 0.00, exam 100% arrived)" in capsys.readouterr().out
    run = RunDir.open(tmp_path / "r")
    assert run.lessons()[1] == {"lesson": 1, "step": 400, "generation": 1, "goal_rate": 0.0, "exam": 1.0}
    assert [r["lesson"] for r in run.metrics()] == [0, 1, 1]


def test_best_is_the_champion_of_deterministic_episodes_at_the_end(tiny_run, tiny_run_output, tiny_run_twin,
                                                                  tiny_run_twin_output):
    """At the end best/ holds the body of the last generation that the final policy walks best in deterministic
    episodes (most arrivals, then mean return), not the fittest of its stochastic round; champion.json says so, and
    a second run of the seed picks the same."""
    import json

    for p in (tiny_run_output, tiny_run_twin_output):
        assert "the champion of generation 4" in p["stdout"]
    a, b = tiny_run, tiny_run_twin
    doc = json.loads((a / "best" / "champion.json").read_text())
    assert doc == json.loads((b / "best" / "champion.json").read_text())
    last = [json.loads(x) for x in (a / "population.jsonl").read_text().splitlines()]
    last = [r for r in last if r["generation"] == doc["generation"]]
    assert doc["episodes_per_body"] == 4 and [x["id"] for x in doc["bodies"]] == [r["id"] for r in last]
    assert [x["fitness"] for x in doc["bodies"]] == [round(r["fitness"], 6) for r in last]
    assert all(0 <= x["arrivals"] <= 4 for x in doc["bodies"])
    top = max(doc["bodies"], key=lambda x: (x["arrivals"], x["mean_return"]))
    assert doc["champion"] == top["id"]
    champ = next(r for r in last if r["id"] == doc["champion"])
    assert json.loads((a / "best" / "genome.json").read_text())["sections"] == champ["genome"]["sections"]


def test_the_champion_rule_ranks_arrivals_then_return(monkeypatch):
    """A body with more deterministic arrivals wins over a fitter one; equal arrivals go to the higher return."""
    from gaitforge.run import trainer
    from gaitforge.run.config import resolve

    cfg = resolve("tiny", sets=["champion_episodes=2"])
    arrived = np.array([1, 1, 1, 0, 0, 1], bool)  # bodies 0, 1, 2: 2, 1 and 1 arrivals
    returns = np.array([5.0, 5.0, 9.0, 1.0, 1.0, 8.0])
    monkeypatch.setattr(trainer, "deterministic_episodes", lambda cfg, task, genomes, act, seed: (arrived, returns))
    k, doc = trainer.pick_champion(cfg, None, ["g0", "g1", "g2"], [7, 8, 9], [1.0, 50.0, 2.0], 0, 3)
    assert k == 0 and doc["champion"] == 7
    assert [(b["arrivals"], b["mean_return"]) for b in doc["bodies"]] == [(2, 5.0), (1, 5.0), (1, 4.5)]
    arrived[:2] = [True, False]  # 1 arrival each now: the highest mean return (5, 6, 4.5) wins
    returns[3] = 3.0
    k, doc = trainer.pick_champion(cfg, None, ["g0", "g1", "g2"], [7, 8, 9], [1.0, 50.0, 2.0], 0, 3)
    assert k == 1 and [b["mean_return"] for b in doc["bodies"]] == [5.0, 6.0, 4.5]
