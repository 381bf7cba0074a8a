"""The fused collection path agrees with SB3's own policy maths, and a round fills the buffer."""

import numpy as np
import pytest
import torch

from gaitforge.body.genome import Genome
from gaitforge.learn.ppo import Learner, make_vec_normalize
from gaitforge.learn.ppo import PPOConfig
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task.goal_reach import TaskConfig


def _learner(n_steps=40, **ppo):
    venv = PopulationVecEnv([Genome.default()] * 3, task=TaskConfig(max_episode_steps=30), nthread=0, seed=0)
    cfg = PPOConfig(minibatches=2, n_epochs=2, **ppo)
    env = make_vec_normalize(venv, cfg, 0.99)
    return Learner(env, cfg, n_steps, seed=0), venv


def test_collect_matches_sb3_log_probs_values_and_bootstraps():
    lr, venv = _learner()
    lr.restart_episodes(lr.env.reset())
    lr.collect()
    buf, pol = lr.model.rollout_buffer, lr.model.policy
    assert buf.full and lr.num_timesteps == 40 * 3
    obs = torch.as_tensor(buf.observations.reshape(-1, buf.observations.shape[-1]))
    act = torch.as_tensor(buf.actions.reshape(-1, 33))
    with torch.no_grad():
        values, log_prob, _ = pol.evaluate_actions(obs, act)
    np.testing.assert_allclose(buf.log_probs.reshape(-1), log_prob.numpy(), rtol=1e-5, atol=1e-4)
    np.testing.assert_allclose(buf.values.reshape(-1), values.numpy().ravel(), rtol=1e-5, atol=1e-5)
    # episodes of 30 steps inside a 40-step rollout: each env restarted once (plus at step 0)
    assert buf.episode_starts.sum() >= 3 * 2
    assert np.all(np.isfinite(buf.returns)) and np.all(np.isfinite(buf.advantages))
    venv.close()


def _collect_step_by_step(lr):
    """The plain per-step loop that ``Learner.collect`` restructures: a noise draw, both nets and the
    truncation bootstrap at every step, SB3's ``add`` for the buffer."""
    from gaitforge.learn.ppo import _NumpyPolicy

    m, env, buf = lr.model, lr.env, lr.model.rollout_buffer
    buf.reset()
    net = _NumpyPolicy(m.policy)
    obs, starts = m._last_obs, m._last_episode_starts
    for _ in range(m.n_steps):
        o = np.asarray(obs, dtype=np.float32)
        mean, values = net(o)
        noise = np.random.standard_normal(mean.shape).astype(np.float32)
        a = mean + net.std * noise
        log_prob = net.lp_const - 0.5 * np.einsum("ij,ij->i", noise, noise)
        new_obs, rewards, dones, infos = env.step(a)
        idx = [i for i in np.flatnonzero(dones) if infos[i].get("TimeLimit.truncated", False)]
        if idx:
            rewards = np.array(rewards, dtype=np.float32)
            rewards[idx] += m.gamma * net(np.stack([infos[i]["terminal_observation"] for i in idx]))[1]
        buf.add(o, a, rewards, starts, torch.as_tensor(values), torch.as_tensor(log_prob))
        obs, starts = new_obs, dones
    buf.compute_returns_and_advantage(last_values=torch.as_tensor(net(obs)[1]), dones=dones)
    return buf


def test_collect_is_the_step_by_step_loop_bit_for_bit():
    """One noise draw per rollout; reward scaling, values and bootstraps after the loop; log-probs summed
    at the end: every buffer array and the normalisation's statistics equal those of the per-step loop,
    bit for bit, over episodes that end by time limit."""
    bufs, truncations, stats = [], [], []
    for fast in (True, False):
        lr, venv = _learner(n_steps=70)
        lr.restart_episodes(lr.env.reset())
        np.random.seed(7)
        if fast:
            lr.collect()
            bufs.append(lr.model.rollout_buffer)
        else:
            bufs.append(_collect_step_by_step(lr))
        truncations.append(sum(e.length == 30 and not e.fell and not e.reached for e in venv.stats.episodes()))
        e = lr.env
        stats.append([e.returns, e.ret_rms.mean, e.ret_rms.var, e.ret_rms.count, e.obs_rms.mean, e.obs_rms.var])
        assert e.scale_in_step  # back to SB3's behaviour after the rollout
        venv.close()
    assert truncations[0] == truncations[1] >= 3  # the bootstrap path ran
    for name in ("observations", "actions", "rewards", "episode_starts", "values", "log_probs", "returns", "advantages"):
        assert np.array_equal(getattr(bufs[0], name), getattr(bufs[1], name)), name
    for a, b in zip(*stats):  # the normalisation's state (checkpointed) as after per-step scaling
        assert np.array_equal(a, b)


def test_a_round_updates_the_policy_and_keeps_thread_setting():
    lr, venv = _learner()
    before = [p.detach().clone() for p in lr.model.policy.parameters()]
    stats = lr.learn_round()
    after = list(lr.model.policy.parameters())
    assert any(not torch.equal(a, b) for a, b in zip(after, before))
    assert "train/loss" in stats and np.isfinite(stats["train/loss"])
    assert torch.get_num_threads() == 1
    venv.close()


@pytest.mark.parametrize("ppo", [{"normalize_obs": False}, {"normalize_reward": False},
                                 {"normalize_obs": False, "normalize_reward": False}])
def test_rounds_save_and_load_with_normalisation_switched_off(ppo, tmp_path):
    """ppo.normalize_obs / normalize_reward false: raw observations or rewards reach the buffer,
    and a learner saves and loads (SB3 keeps no observation statistics without normalisation)."""
    lr, venv = _learner(**ppo)
    stats = lr.learn_round()
    assert np.isfinite(stats["train/loss"])
    buf = lr.model.rollout_buffer
    if not ppo.get("normalize_obs", True):
        assert np.abs(buf.observations).max() > 10.0  # raw: positions, velocities unclipped
    if not ppo.get("normalize_reward", True):
        rewards = np.concatenate([[e.ret for e in eps] for eps in venv.stats.completed])
        assert np.isfinite(rewards).all() and np.abs(buf.rewards).max() > 0
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    lr2, venv2 = _learner(**ppo)
    lr2.load(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    for a, b in zip(lr.model.policy.parameters(), lr2.model.policy.parameters()):
        assert torch.equal(a, b)
    assert lr2.env.ret_rms.count == lr.env.ret_rms.count
    lr2.learn_round()
    venv.close()
    venv2.close()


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
    from gaitforge.learn.ppo import _warm_up_matmul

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


def test_a_learner_without_tb_dir_leaves_nothing_in_the_temp_dir(tmp_path, monkeypatch):
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    lr, venv = _learner(n_steps=8)
    lr.learn_round()
    assert list(tmp_path.iterdir()) == []  # SB3's configure(None, ...) made an SB3-<time> folder here
    venv.close()


def test_fast_vec_normalize_keeps_its_numpy_numbers_and_sb3s_statistics():
    """The compiled normalisation gives bit for bit what the numpy formulas it replaced gave (float64
    moments, SB3's merge), observations, rewards, terminal observations and statistics alike, over
    episodes that end and restart; and agrees with SB3's VecNormalize (float32 moments) to rounding."""
    from stable_baselines3.common.vec_env import VecNormalize

    from gaitforge.learn.ppo import FastVecNormalize, _update_rms

    class NumpyReference(FastVecNormalize):
        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            _update_rms(self.obs_rms, obs)
            obs = self._numpy_norm(obs)
            self.returns = self.returns * self.gamma + rewards
            _update_rms(self.ret_rms, self.returns)
            rewards = self.normalize_reward(rewards)
            for i in np.flatnonzero(dones):
                infos[i]["terminal_observation"] = self._numpy_norm(infos[i]["terminal_observation"])
            self.returns[dones] = 0
            return obs, rewards, dones, infos

        def _numpy_norm(self, obs):
            r = self.obs_rms
            return np.clip((obs - r.mean) / np.sqrt(r.var + self.epsilon), -10.0, 10.0).astype(np.float32)

    def make():
        return PopulationVecEnv([Genome.default()] * 3, task=TaskConfig(max_episode_steps=25), nthread=0, seed=4)

    fast = make_vec_normalize(make(), PPOConfig(), 0.99)
    ref = NumpyReference(make(), norm_obs=True, norm_reward=True, gamma=0.99, clip_obs=10.0)
    sb3 = VecNormalize(make(), norm_obs=True, norm_reward=True, gamma=0.99, clip_obs=10.0)
    f0 = fast.reset()  # (reset updates the statistics too: once each)
    assert np.array_equal(f0, ref.reset())
    np.testing.assert_allclose(f0, sb3.reset(), rtol=1e-4, atol=1e-4)
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(80):
        a = rng.uniform(-1.5, 1.5, (3, 33)).astype(np.float32)
        fo, fr, fd, fi = fast.step(a)
        ro, rr, rd, ri = ref.step(a)
        so, sr, _, _ = sb3.step(a)
        assert fo.dtype == ro.dtype == np.float32 and fr.dtype == rr.dtype == np.float32
        assert np.array_equal(fo, ro) and np.array_equal(fr, rr) and np.array_equal(fd, rd)
        np.testing.assert_allclose(fo, so, rtol=1e-4, atol=1e-4)
        np.testing.assert_allclose(fr, sr, rtol=1e-4, atol=1e-5)
        for i in np.flatnonzero(fd):
            ends += 1
            assert np.array_equal(fi[i]["terminal_observation"], ri[i]["terminal_observation"])
    assert ends >= 6
    for a, b in ((fast.obs_rms, ref.obs_rms), (fast.ret_rms, ref.ret_rms)):
        assert np.array_equal(a.mean, b.mean) and np.array_equal(a.var, b.var) and a.count == b.count
    fast.training = False  # frozen statistics: normalisation only
    o = rng.normal(0, 30, (3, fo.shape[1])).astype(np.float32)
    o[0, 0] = np.nan
    assert np.array_equal(fast.normalize_obs(o), ref._numpy_norm(o), equal_nan=True)
    assert np.array_equal(fast.normalize_obs(o[1]), ref._numpy_norm(o[1]))


def test_a_diverged_update_is_a_one_line_error():
    """A NaN in the policy (e.g. from a far too high learning rate) stops the round with a UserError, not a
    traceback from torch.distributions and not silent training on NaNs."""
    import pytest

    from gaitforge.errors import UserError

    lr, venv = _learner(n_steps=8)
    with torch.no_grad():
        lr.model.policy.action_net.weight[0, 0] = float("nan")
    with pytest.raises(UserError, match="training diverged"):
        lr.learn_round()
    venv.close()
