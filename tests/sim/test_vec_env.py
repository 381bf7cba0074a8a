"""PopulationVecEnv: SB3 VecEnv contract, auto-reset, round stats / fitness, body swaps."""

from __future__ import annotations

import numpy as np
import pytest

from gaitforge.body.builder import BodyConfig
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.sim.gym_env import GoalReachEnv
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task import seed_goal
from gaitforge.task.seed_goal import SeedGoalConfig
from gaitforge.body.plan import get_plan

QUADRUPED = get_plan("quadruped")

GENOMES = [Genome.default()] + [sample_mutated_default(np.random.default_rng(s)) for s in range(3)]


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def test_shapes_spaces_and_types():
    venv = PopulationVecEnv(GENOMES, task=SeedGoalConfig(), nthread=2, seed=0)
    assert venv.num_envs == 4
    assert venv.observation_space.shape == (92,) and venv.action_space.shape == (33,)
    obs = venv.reset()
    assert obs.shape == (4, 92) and obs.dtype == np.float32
    acts = np.stack([venv.action_space.sample() for _ in range(4)])
    obs, rew, done, infos = venv.step(acts)
    assert obs.shape == (4, 92) and rew.shape == (4,) and rew.dtype == np.float32
    assert done.shape == (4,) and done.dtype == bool
    assert isinstance(infos, list) and len(infos) == 4
    assert venv.get_attr("render_mode") == [None] * 4
    assert venv.env_is_wrapped(object) == [False] * 4
    venv.close()


def test_each_env_is_the_single_env_of_its_body():
    """Env i of the population (2 rollout threads) runs exactly the physics and task of GoalReachEnv(genome i).

    No reset noise and a goal straight ahead, so both start alike whatever their generators.
    """
    task = SeedGoalConfig(reset_noise=0.0, max_episode_steps=25)
    venv = PopulationVecEnv(GENOMES[:3], task=task, nthread=2, seed=11)
    obs = venv.reset()
    singles = [GoalReachEnv(genome=g, task=task, body=BodyConfig()) for g in GENOMES[:3]]
    np.testing.assert_array_equal(obs, np.stack([e.reset(seed=0)[0] for e in singles]))
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(60):
        a = rng.uniform(-1, 1, (3, 33))
        vobs, vrew, vdone, vinfos = venv.step(a)
        for i, e in enumerate(singles):
            o, r, term, trunc, _ = e.step(a[i])
            assert vdone[i] == (term or trunc)
            if term or trunc:
                ends += 1
                np.testing.assert_array_equal(vinfos[i]["terminal_observation"], o)
                o, _ = e.reset()
            np.testing.assert_array_equal(vobs[i], o)
            assert vrew[i] == np.float32(r)
    assert ends >= 3
    venv.close()
    for e in singles:
        e.close()


def test_auto_reset_gives_terminal_observation_and_episode_info():
    task = SeedGoalConfig(max_episode_steps=3)
    venv = PopulationVecEnv(GENOMES, task=task, nthread=2, seed=1)
    venv.reset()
    zeros = np.zeros((4, 33))
    for _ in range(2):
        obs, rew, done, infos = venv.step(zeros)
        assert not done.any() and all(info == {} for info in infos)
    before = obs.copy()
    obs, rew, done, infos = venv.step(zeros)
    assert done.all()
    for i, info in enumerate(infos):
        term = info["terminal_observation"]
        assert term.shape == (92,)
        assert info["TimeLimit.truncated"] is True
        assert info["episode"]["l"] == 3
        assert not info["fell"] and not info["reached_goal"] and not info["unstable"]
        # the terminal obs continues the episode; the returned obs is a fresh start
        assert np.abs(term[0:2] - before[i, 0:2]).max() < 0.2
        assert not np.array_equal(obs[i], term)
        np.testing.assert_allclose(obs[i][0:2], 0.0, atol=1e-9)  # back at the start
        assert np.abs(obs[i][seed_goal.observation_structure(QUADRUPED)["joint_pos"]]).max() <= 0.02 + 1e-7
    venv.close()


def test_terminated_episode_is_not_marked_truncated():
    task = SeedGoalConfig(goal_distance=1.0, goal_radius=6.0)
    venv = PopulationVecEnv(GENOMES[:2], task=task, nthread=0, seed=0)
    venv.reset()
    _, rew, done, infos = venv.step(np.zeros((2, 33)))
    assert done.all()
    for info, r in zip(infos, rew):
        assert info["reached_goal"] and info["TimeLimit.truncated"] is False
        assert info["episode"]["l"] == 1 and info["episode"]["r"] == pytest.approx(float(r), abs=1e-4)
        assert r > task.goal_bonus - 1.0
    venv.close()


def test_fitness_is_last_completed_return_else_partial():
    task = SeedGoalConfig(max_episode_steps=4)
    venv = PopulationVecEnv(GENOMES, task=task, nthread=2, seed=2)
    venv.reset()
    rng = np.random.default_rng(3)
    rewards = []
    # 3 steps: nothing completed yet, fitness is the running return
    for _ in range(3):
        _, rew, done, _ = venv.step(rng.uniform(-0.5, 0.5, (4, 33)))
        rewards.append(rew.astype(np.float64))
        assert not done.any()
    np.testing.assert_allclose(venv.stats.fitness(), np.sum(rewards, axis=0), rtol=1e-5, atol=1e-4)
    assert all(len(c) == 0 for c in venv.stats.completed)
    # steps 4..10: two episodes of 4 complete per env (at steps 4 and 8), steps 9 and 10 in progress
    all_r = list(rewards)
    returns = {i: [] for i in range(4)}
    for k in range(4, 11):
        _, rew, done, infos = venv.step(rng.uniform(-0.5, 0.5, (4, 33)))
        all_r.append(rew.astype(np.float64))
        for i in np.flatnonzero(done):
            returns[i].append(infos[i]["episode"]["r"])
    R = np.stack(all_r)
    assert all(len(c) == 2 for c in venv.stats.completed)
    ep2 = R[4:8].sum(axis=0)  # the second episode, steps 5..8
    np.testing.assert_allclose(venv.stats.fitness(), ep2, rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(venv.stats.partial_return, R[8:].sum(axis=0), rtol=1e-5, atol=1e-4)
    np.testing.assert_array_equal(venv.stats.partial_length, 2)
    for i in range(4):
        assert [e.ret for e in venv.stats.completed[i]] == returns[i]
        assert [e.length for e in venv.stats.completed[i]] == [4, 4]
    assert len(venv.stats.episodes()) == 8
    # a new round (reset) clears the stats
    venv.reset()
    assert all(len(c) == 0 for c in venv.stats.completed) and np.all(venv.stats.fitness() == 0)
    venv.close()


def test_set_bodies_keeps_models_of_unchanged_genomes():
    venv = PopulationVecEnv(GENOMES, task=SeedGoalConfig(), nthread=2, seed=0)
    venv.reset()
    old = list(venv.backend.models)
    venv.step(np.zeros((4, 33)))
    new_g = sample_mutated_default(np.random.default_rng(99))
    nxt = [GENOMES[0], new_g, GENOMES[2], Genome(GENOMES[3].scales.copy())]  # equal by value counts as unchanged
    venv.set_bodies(nxt)
    obs = venv.reset()
    assert obs.shape == (4, 92)
    models = venv.backend.models
    assert models[0] is old[0] and models[2] is old[2] and models[3] is old[3]
    assert models[1] is not old[1] and models[1] is not None
    assert venv.backend.genomes == nxt
    assert all(len(c) == 0 for c in venv.stats.completed)  # a new round
    # swapped genomes move with their model
    venv.set_bodies([nxt[2], nxt[0], nxt[1], nxt[3]])
    obs = venv.reset()
    assert venv.backend.models[0] is old[2] and venv.backend.models[1] is old[0]
    with pytest.raises(ValueError):
        venv.set_bodies(GENOMES[:3])
    # the new body is really simulated: its rest height is its own
    np.testing.assert_allclose(obs[2][2], new_g.plan.placement(new_g.scales).torso_height, atol=1e-9)
    venv.close()


def test_seeding_is_reproducible():
    def run(seed):
        venv = PopulationVecEnv(GENOMES[:3], task=SeedGoalConfig(), nthread=2)
        venv.seed(seed)
        out = [venv.reset()]
        rng = np.random.default_rng(0)
        for _ in range(20):
            out.append(venv.step(rng.uniform(-1, 1, (3, 33)))[0])
        venv.close()
        return np.stack(out)

    a, b, c = run(5), run(5), run(6)
    assert np.array_equal(a, b)
    assert not np.array_equal(a[0], c[0])


def test_works_under_sb3_wrappers_and_ppo():
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    torch.set_num_threads(1)
    venv = VecNormalize(VecMonitor(PopulationVecEnv(GENOMES[:2], task=SeedGoalConfig(max_episode_steps=16),
                                                    nthread=2, seed=0)))
    model = PPO("MlpPolicy", venv, n_steps=32, batch_size=32, n_epochs=1, seed=0, device="cpu",
                policy_kwargs={"net_arch": [16]})
    model.learn(total_timesteps=128)
    assert model.num_timesteps >= 128
    assert len(model.ep_info_buffer) >= 4  # VecMonitor saw the episodes end (16 steps each)
    venv.close()


def test_an_episodes_progress_is_how_much_nearer_the_goal_it_ended_and_speed_counts_a_fall_at_full_time():
    from gaitforge.sim.vec_env import EpisodeRecord, RoundStats

    venv = PopulationVecEnv(GENOMES, task=SeedGoalConfig(max_episode_steps=5), nthread=2, seed=4)
    venv.reset()
    be = venv.backend
    assert all(be.goal_progress(i) == 0.0 for i in range(4))
    rng = np.random.default_rng(5)
    for k in range(4):
        venv.step(rng.uniform(-0.5, 0.5, (4, 33)))
    mid = [be.goal_progress(i) for i in range(4)]
    assert all(p != 0.0 for p in mid)
    assert [be.goal_progress(i) for i in range(4)] == pytest.approx([15.0 - be.goal_distance(i) for i in range(4)])
    venv.step(rng.uniform(-0.5, 0.5, (4, 33)))  # the fifth step ends every episode; each env starts again
    for i, eps in enumerate(venv.stats.completed):
        assert len(eps) == 1 and abs(eps[0].progress) < 1.0 and eps[0].progress != 0.0  # random actions move little
    assert all(be.goal_progress(i) == 0.0 for i in range(4))
    venv.close()
    st = RoundStats([[EpisodeRecord(0.0, 100, True, False, False, 5.0)],
                     [EpisodeRecord(0.0, 10, False, True, False, 1.0), EpisodeRecord(0.0, 50, False, False, False, 2.0)],
                     []], np.zeros(3), np.array([0, 0, 20]))
    v = st.speed(0.04, 500, np.array([0.0, 0.0, 0.4]))
    # 5 m in 4 s; a fall of 1 m counted over 500 steps (20 s) beside 2 m in 2 s; the episode in progress: 0.4 m in 0.8 s
    np.testing.assert_allclose(v, [1.25, (0.05 + 1.0) / 2, 0.5])
