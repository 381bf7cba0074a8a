"""drawn_bodies: bodies drawn afresh each generation train beside the population (the generalist mode)."""

import json

import numpy as np
import pytest

from cli_process import kill_at_rows, start_gaitforge
from gaitforge.body.genome import Genome, is_valid
from gaitforge.body.plan import get_plan
from gaitforge.config import ConfigError
from gaitforge.run.config import resolve
from gaitforge.run.body_search import DrawnBodiesConfig, draw_bodies, replayed
from gaitforge.run.store import RunDir

TINY_DRAWN = ["--preset", "tiny", "--set", "drawn_bodies.count=4", "--set", "round_steps=800"]


def _jsonl(path):
    return [json.loads(x) for x in path.read_text().splitlines() if x.strip()]


@pytest.mark.slow
def test_a_tiny_generalist_run_trains_on_bodies_it_did_not_breed(tmp_path, run_cli):
    out = tmp_path / "run"
    run_cli("train", *TINY_DRAWN, "--out", out, "--no-progress", check=True)
    pop, drawn = _jsonl(out / "population.jsonl"), _jsonl(out / "drawn.jsonl")
    gens = sorted({r["generation"] for r in pop})
    assert gens == [0, 1, 2] and len(pop) == 4 * 3 and len(drawn) == 4 * 3
    bred = {Genome.from_dict(r["genome"]) for r in pop}
    seen = [Genome.from_dict(r["genome"]) for r in drawn]
    assert not bred & set(seen) and len(set(seen)) == len(seen)  # none bred, and fresh every generation
    assert all(is_valid(g) for g in seen)
    assert all(r["episodes"] >= 1 for r in drawn)  # each played whole episodes in the round
    metrics = RunDir(out).metrics()
    assert [m["steps"] for m in metrics] == [800, 1600, 2400]
    # The round's episodes are every body's: more than the population's alone (8 bodies x 100-step rounds).
    assert all(m["episodes"] == sum(r["episodes"] for r in pop + drawn if r["generation"] == m["generation"])
               for m in metrics)


def test_draws_depend_on_seed_and_generation_only_and_around_stays_near_the_population():
    plan = get_plan("quadruped")
    cfg = DrawnBodiesConfig(count=6)
    pop = [Genome.default()] * 3
    a = draw_bodies(cfg, plan, pop, 7, 3)
    assert a == draw_bodies(cfg, plan, pop, 7, 3) and a != draw_bodies(cfg, plan, pop, 7, 4)
    assert a != draw_bodies(cfg, plan, pop, 8, 3)
    # 'random' is what gaitforge body --random draws: log-normal sigma 0.35 around the default
    logs = np.log(np.array([g.scales for g in draw_bodies(DrawnBodiesConfig(count=200), plan, pop, 0, 0)]))
    assert 0.25 < logs.std() < 0.45
    far = np.array(pop[0].scales) * 2.0
    near = draw_bodies(DrawnBodiesConfig(count=20, distribution="around", sigma=0.05), plan, [Genome(far)], 0, 0)
    assert all(np.abs(np.log(g.scales / far)).max() < 0.3 for g in near)
    assert draw_bodies(DrawnBodiesConfig(count=0), plan, pop, 0, 0) == []


def test_sigma_widens_from_sigma_start_over_the_widen_share_and_stays_fixed_without_it():
    plan = get_plan("quadruped")
    cfg = DrawnBodiesConfig(count=200, sigma=0.5, sigma_start=0.1, widen_share=0.5)
    assert [cfg.sigma_at(g, 100) for g in (0, 25, 50, 99)] == pytest.approx([0.1, 0.3, 0.5, 0.5])
    spread = [np.log(np.array([b.scales for b in draw_bodies(cfg, plan, [], 0, g, 100)])).std() for g in (0, 80)]
    assert spread[0] < 0.15 and spread[1] > 0.35  # near the default first, the whole width later
    fixed = DrawnBodiesConfig(count=3)
    assert {fixed.sigma_at(g, 100) for g in range(100)} == {0.35}
    assert draw_bodies(fixed, plan, [], 5, 60, 100) == draw_bodies(fixed, plan, [], 5, 60)


@pytest.mark.parametrize("sets, needle", [
    (["drawn_bodies.count=-1"], "drawn_bodies.count=-1"),
    (["drawn_bodies.sigma_start=-0.1"], "drawn_bodies.sigma_start=-0.1"),
    (["drawn_bodies.widen_share=0"], "drawn_bodies.widen_share=0"),
    (["drawn_bodies.distribution=everywhere"], "drawn_bodies.distribution='everywhere'"),
    (["drawn_bodies.sigma=0"], "drawn_bodies.sigma=0"),
    (["drawn_bodies.count=3"], "must be a multiple of population + drawn_bodies.count (13)"),
    (["task.goal_obs_max=-5"], "task.goal_obs_max=-5"),
    (["drawn_bodies.count=2", "drawn_bodies.replay=-1", "round_steps=12000"], "drawn_bodies.replay=-1"),
    (["drawn_bodies.count=2", "drawn_bodies.replay=2", "round_steps=12000"], r"drawn_bodies.replay=2: must be a whole"),
    (["drawn_bodies.replay=true"], "drawn_bodies.replay=True"),
])
def test_bad_drawn_bodies_and_goal_bound_settings_are_named(sets, needle):
    with pytest.raises(ConfigError, match=needle.replace("(", r"\(").replace(")", r"\)").replace("+", r"\+")):
        resolve("default", sets=sets)


def test_the_generalist_preset_is_saved_and_a_run_without_the_key_reads_no_drawn_bodies():
    g = resolve("generalist")
    assert g.drawn_bodies.count == 10 and g.n_bodies == 20 and g.steps_per_individual == 1000
    d = g.to_dict()
    del d["drawn_bodies"]
    del d["task"]["goal_obs_max"]
    del d["config_version"]  # a config.yaml of before the keys had no version either
    from gaitforge.run.config import RunConfig
    old = RunConfig.from_dict(d)  # a config.yaml of before the keys
    assert old.drawn_bodies.count == 0 and old.task.goal_obs_max == 0.0


def test_the_generalist_preset_starts_with_less_action_noise_and_a_slower_gait_and_generalist_v1_keeps_the_first():
    """generalist-v1 is the generalist as first released (the runs of results/generalisation/generalist-v1-s*);
    the generalist changes its initial action noise, from std 0.37 to 0.2, and its target speed, 1 to 0.7 m/s."""
    new, old = resolve("generalist").to_dict(), resolve("generalist-v1").to_dict()
    base = resolve("walk-v2").to_dict()
    assert {k for k in old if old[k] != base[k]} == {"total_steps", "round_steps", "drawn_bodies"}
    assert (old["total_steps"], old["round_steps"], old["drawn_bodies"]["count"]) == (3_000_000, 20_000, 10)
    assert (old["ppo"]["log_std_init"], old["task"]["target_speed"]) == (-1.0, 1.0)
    assert {k for k in new if new[k] != old[k]} == {"ppo", "task"}
    assert {k for k in new["ppo"] if new["ppo"][k] != old["ppo"][k]} == {"log_std_init"}
    assert {k for k in new["task"] if new["task"][k] != old["task"][k]} == {"target_speed"}
    assert (new["ppo"]["log_std_init"], new["task"]["target_speed"]) == (-1.6, 0.7)


@pytest.mark.parametrize("replay", [0, 1])
@pytest.mark.slow
def test_a_generalist_run_killed_between_checkpoints_resumes_bit_for_bit(tmp_path, run_cli, replay):
    """Also with a replayed body a generation: the replays are in the checkpoint."""
    out, args = tmp_path / "run", [*TINY_DRAWN, "--set", f"drawn_bodies.replay={replay}"]
    kill_at_rows(start_gaitforge("train", *args, "--steps", "4000", "--set", "checkpoint_every=2", "--out", out,
                                 "--no-progress"), out / "metrics.csv", 3, timeout=180)
    assert RunDir.open(out).latest_checkpoint()[0] in (1, 3)
    run_cli("train", "--resume", out, "--no-progress", check=True)
    ref = tmp_path / "ref"
    run_cli("train", *args, "--steps", "4000", "--set", "checkpoint_every=2", "--out", ref, "--no-progress",
            check=True)
    for name in ("population.jsonl", "drawn.jsonl"):
        assert (ref / name).read_text() == (out / name).read_text()
    strip = lambda rows: [{k: v for k, v in r.items() if k not in ("steps_per_s", "wall_time")} for r in rows]  # noqa
    assert strip(RunDir(ref).metrics()) == strip(RunDir(out).metrics())


@pytest.mark.parametrize("counted", [False, True])
@pytest.mark.slow
def test_the_lessons_pass_mark_counts_the_drawn_bodies_only_when_asked(tmp_path, run_cli, counted):
    import pickle

    out = tmp_path / "run"
    run_cli("train", *TINY_DRAWN, "--set", f"drawn_bodies.curriculum={str(counted).lower()}",
            "--set", "curriculum.min_lesson_length=100000", "--out", out, "--no-progress", check=True)
    run = RunDir.open(out)
    with open(run.latest_checkpoint()[1] / "state.pkl", "rb") as f:
        window = pickle.load(f)["curriculum"]["returns"]  # one 0/1 arrival per counted episode (lesson 0 throughout)
    pop, drawn = _jsonl(out / "population.jsonl"), _jsonl(out / "drawn.jsonl")
    expected = sum(r["episodes"] for r in pop) + (sum(r["episodes"] for r in drawn) if counted else 0)
    assert len(window) == expected and sum(r["episodes"] for r in drawn) > 0


def test_replays_are_the_worst_fresh_draws_fewest_arrivals_then_lowest_return():
    from types import SimpleNamespace as E

    fresh = [Genome.default()] + draw_bodies(DrawnBodiesConfig(count=4), get_plan("quadruped"), [], 0, 0)
    episodes = [[E(reached=True, ret=5.0)], [E(reached=False, ret=3.0), E(reached=True, ret=9.0)],
                [E(reached=False, ret=-2.0)], [], [E(reached=False, ret=1.0)]]
    pick = lambda n: replayed(DrawnBodiesConfig(count=10, replay=n), fresh, episodes)  # noqa: E731
    assert pick(0) == [] and pick(1) == [fresh[3]]  # no episode completed: none arrived, the lowest return
    assert pick(3) == [fresh[3], fresh[2], fresh[4]] and pick(4)[3] is fresh[1]  # then 1 of 2 arrived, then all


@pytest.mark.slow
def test_a_replayed_body_is_last_generations_worst_fresh_draw_once(tmp_path, run_cli):
    out = tmp_path / "run"
    run_cli("train", *TINY_DRAWN, "--set", "drawn_bodies.replay=1", "--out", out, "--no-progress", check=True)
    drawn = _jsonl(out / "drawn.jsonl")
    gens = [[r for r in drawn if r["generation"] == g] for g in range(3)]
    assert [len(g) for g in gens] == [4, 4, 4]
    for g in (1, 2):
        fresh = gens[g - 1][1:] if g > 1 else gens[0]  # a replay is not replayed again
        worst = min(fresh, key=lambda r: (r["reached_goal"] / max(r["episodes"], 1), r["mean_return"]))
        assert gens[g][0]["genome"] == worst["genome"]
        assert all(r["genome"] != x["genome"] for r in gens[g][1:] for x in gens[g - 1])  # the others: fresh draws
    assert draw_bodies(DrawnBodiesConfig(count=4), get_plan("quadruped"), [], 0, 1)[0] == \
        Genome.from_dict(gens[1][1]["genome"])  # the fresh draws are the generation's own, less the last
