"""A round updates the shared policy; a learner saves, loads and keeps its thread settings."""

import numpy as np
import pytest
import torch

from gaitforge.body.genome import Genome
from gaitforge.learn.config import PPOConfig
from gaitforge.learn.normalise import make_vec_normalize
from gaitforge.learn.ppo import Learner, _warm_up_matmul
from gaitforge.sim.vec_env import PopulationVecEnv


def test_a_round_updates_the_policy_and_keeps_thread_setting(make_learner):
    lr, venv = make_learner()
    before = [p.detach().clone() for p in lr.model.policy.parameters()]
    stats = lr.learn_round()
    after = list(lr.model.policy.parameters())
    assert any(not torch.equal(a, b) for a, b in zip(after, before))
    assert "train/loss" in stats and np.isfinite(stats["train/loss"])
    assert torch.get_num_threads() == 1


@pytest.mark.parametrize("ppo", [{"normalize_obs": False}, {"normalize_reward": False},
                                 {"normalize_obs": False, "normalize_reward": False}])
def test_rounds_save_and_load_with_normalisation_switched_off(make_learner, ppo, tmp_path):
    """ppo.normalize_obs / normalize_reward false: raw observations or rewards reach the buffer,
    and a learner saves and loads (SB3 keeps no observation statistics without normalisation)."""
    lr, venv = make_learner(**ppo)
    stats = lr.learn_round()
    assert np.isfinite(stats["train/loss"])
    buf = lr.model.rollout_buffer
    if not ppo.get("normalize_obs", True):
        assert np.abs(buf.observations).max() > 10.0  # raw: positions, velocities unclipped
    if not ppo.get("normalize_reward", True):
        rewards = np.concatenate([[e.ret for e in eps] for eps in venv.stats.completed])
        assert np.isfinite(rewards).all() and np.abs(buf.rewards).max() > 0
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    lr2, venv2 = make_learner(**ppo)
    lr2.load(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    for a, b in zip(lr.model.policy.parameters(), lr2.model.policy.parameters()):
        assert torch.equal(a, b)
    assert lr2.env.ret_rms.count == lr.env.ret_rms.count
    assert lr2.num_timesteps == lr.num_timesteps and lr2.model._n_updates == lr.model._n_updates > 0
    lr2.learn_round()


def test_update_maths_is_the_same_on_one_and_two_torch_threads():
    """gaitforge turns on MKL's strict reproducible mode, so a 2-thread gradient equals the 1-thread one
    bit for bit (without it, an AVX-512 Xeon split the minibatch sum differently and the runs drifted)."""
    import os

    import gaitforge  # noqa: F401  (sets MKL_CBWR)

    assert os.environ["MKL_CBWR"].endswith("STRICT")
    torch.manual_seed(0)
    net = torch.nn.Sequential(torch.nn.Linear(120, 256), torch.nn.Tanh(), torch.nn.Linear(256, 256),
                              torch.nn.Tanh(), torch.nn.Linear(256, 33))
    before = torch.get_num_threads()
    try:
        for batch in (1, 64, 1000, 2500):
            x = torch.randn(batch, 120)
            grads = []
            for nt in (1, 2):
                torch.set_num_threads(nt)
                grads.append(torch.autograd.grad(net(x).pow(2).mean(), list(net.parameters())))
            assert all(torch.equal(a, b) for a, b in zip(*grads)), batch
    finally:
        torch.set_num_threads(before)


def test_matmul_warm_up_leaves_random_states_and_results_alone():
    """The Learner's start-up matrix product (see _warm_up_matmul) draws nothing from any generator
    and leaves the thread count it was given; two learners built alike start from the same policy."""
    t0, n0 = torch.get_rng_state(), np.random.get_state()[1].copy()
    _warm_up_matmul(2)
    assert torch.get_num_threads() == 2
    assert torch.equal(torch.get_rng_state(), t0) and np.array_equal(np.random.get_state()[1], n0)
    params = []
    for _ in range(2):
        venv = PopulationVecEnv([Genome.default()] * 2, nthread=1, seed=0)
        lr = Learner(make_vec_normalize(venv, PPOConfig(), 0.99), PPOConfig(), steps_per_env=8, seed=4)
        assert torch.get_num_threads() == PPOConfig().torch_threads
        params.append(torch.cat([p.detach().flatten() for p in lr.model.policy.parameters()]))
        venv.close()
    assert torch.equal(params[0], params[1])


def test_a_learner_without_tb_dir_leaves_nothing_in_the_temp_dir(make_learner, tmp_path, monkeypatch):
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    lr, venv = make_learner(n_steps=8)
    lr.learn_round()
    assert list(tmp_path.iterdir()) == []  # SB3's configure(None, ...) made an SB3-<time> folder here


def test_anneal_lr_lowers_the_step_size_round_by_round_and_the_policy_still_saves(make_learner, tmp_path):
    """Under ppo.anneal_lr each round's update runs at learning_rate x the share of the run left when its rollout
    began (3 rounds of 3 envs x 8 steps: 1, 2/3, 1/3); off, every update runs at learning_rate.  The schedule
    saves and loads with the policy."""
    from gaitforge.learn.policy import load_policy

    rates = {}
    for anneal in (False, True):
        lr, venv = make_learner(n_steps=8, total_steps=72, anneal_lr=anneal, learning_rate=3e-4)
        rates[anneal] = []
        for _ in range(3):
            lr.learn_round()
            rates[anneal].append(lr.model.policy.optimizer.param_groups[0]["lr"])
    np.testing.assert_allclose(rates[False], [3e-4] * 3)
    np.testing.assert_allclose(rates[True], [3e-4, 2e-4, 1e-4], rtol=1e-9)
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    assert load_policy(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl") is not None
    # resumed after the third round into a run of twice the steps: the rate follows the restored step counter
    resumed, _ = make_learner(n_steps=8, total_steps=144, anneal_lr=True, learning_rate=3e-4)
    resumed.load(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    resumed.learn_round()
    assert resumed.num_timesteps == 96
    np.testing.assert_allclose(resumed.model.policy.optimizer.param_groups[0]["lr"], 1.5e-4, rtol=1e-9)
    with pytest.raises(ValueError, match="total_steps"):
        make_learner(n_steps=8, anneal_lr=True)


def test_a_diverged_update_is_a_one_line_error(make_learner):
    """A NaN in the policy (e.g. from a far too high learning rate) stops the round with a UserError, not a
    traceback from torch.distributions and not silent training on NaNs."""
    from gaitforge.errors import UserError

    lr, venv = make_learner(n_steps=8)
    with torch.no_grad():
        lr.model.policy.action_net.weight[0, 0] = float("nan")
    with pytest.raises(UserError, match="training diverged"):
        lr.learn_round()


def test_an_older_runs_saved_policy_and_statistics_load_into_a_learner():
    """What resuming an older run reads: results/walking/coevo-s0's policy.zip and its vecnormalize.pkl (pickled
    before learn/ was split) load into a learner of that run's config, whose policy then acts as the saved one."""
    from pathlib import Path

    import yaml

    from gaitforge.learn.policy import deterministic_actions, load_policy
    from gaitforge.run.config import RunConfig

    run = Path(__file__).resolve().parents[2] / "results" / "walking" / "coevo-s0"
    cfg = RunConfig.from_dict(yaml.safe_load((run / "config.yaml").read_text()))
    venv = PopulationVecEnv([Genome.default(cfg.body.body_plan())] * 2, body=cfg.body_config(), task=cfg.task_config(0),
                            nthread=0, seed=0)
    lr = Learner(make_vec_normalize(venv, cfg.ppo, cfg.ppo.gamma), cfg.ppo, steps_per_env=8, seed=0)
    lr.load(run / "best" / "policy.zip", run / "best" / "vecnormalize.pkl")
    assert lr.num_timesteps > 1_000_000
    saved = load_policy(run / "best" / "policy.zip", run / "best" / "vecnormalize.pkl")
    assert np.array_equal(lr.env.obs_rms.mean, saved.normaliser.mean)
    obs = np.asarray(venv.reset(), dtype=np.float32)
    lr.env.training = False
    np.testing.assert_allclose(deterministic_actions(lr.model.policy, lr.env)(obs), saved(obs), atol=1e-5)
    venv.close()
