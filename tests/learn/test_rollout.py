"""The fused rollout agrees with SB3's own policy maths and, bit for bit, with the plain per-step loop."""

import numpy as np
import torch

from gaitforge.learn import sb3_adapter
from gaitforge.learn.policy import NumpyPolicy
from gaitforge.learn.rollout import collect


def test_collect_matches_sb3_log_probs_values_and_bootstraps(make_learner):
    lr, venv = make_learner()
    lr.restart_episodes(lr.env.reset())
    collect(lr.model, lr.env)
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


def _collect_step_by_step(lr):
    """The plain per-step loop that ``collect`` restructures: a noise draw, both nets and the truncation
    bootstrap at every step, SB3's ``add`` and ``compute_returns_and_advantage`` for the buffer."""
    m, env, buf = lr.model, lr.env, lr.model.rollout_buffer
    buf.reset()
    net = NumpyPolicy(m.policy)
    obs, starts = sb3_adapter.rollout_start(m)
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


def test_collect_is_the_step_by_step_loop_bit_for_bit(make_learner):
    """One noise draw per rollout; reward scaling, values and bootstraps after the loop; log-probs summed
    at the end: every buffer array and the normalisation's statistics equal those of the per-step loop,
    bit for bit, over episodes that end by time limit."""
    bufs, truncations, stats = [], [], []
    for fast in (True, False):
        lr, venv = make_learner(n_steps=70)
        lr.restart_episodes(lr.env.reset())
        np.random.seed(7)
        if fast:
            collect(lr.model, lr.env)
            bufs.append(lr.model.rollout_buffer)
        else:
            bufs.append(_collect_step_by_step(lr))
        truncations.append(sum(e.length == 30 and not e.fell and not e.reached for e in venv.stats.episodes()))
        e = lr.env
        stats.append([e.returns, e.ret_rms.mean, e.ret_rms.var, e.ret_rms.count, e.obs_rms.mean, e.obs_rms.var])
        assert e.scale_in_step  # back to SB3's behaviour after the rollout
    assert truncations[0] == truncations[1] >= 3  # the bootstrap path ran
    for name in ("observations", "actions", "rewards", "episode_starts", "values", "log_probs", "returns", "advantages"):
        assert np.array_equal(getattr(bufs[0], name), getattr(bufs[1], name)), name
    for a, b in zip(*stats):  # the normalisation's state (checkpointed) as after per-step scaling
        assert np.array_equal(a, b)


def test_the_next_rollout_starts_where_this_one_ended(make_learner):
    lr, venv = make_learner(n_steps=10)
    lr.restart_episodes(lr.env.reset())
    collect(lr.model, lr.env)
    obs, starts = sb3_adapter.rollout_start(lr.model)
    assert obs.shape == (3, lr.model.observation_space.shape[0]) and starts.shape == (3,) and not starts.any()
    first = lr.model.rollout_buffer.observations.copy()
    collect(lr.model, lr.env)
    assert np.array_equal(lr.model.rollout_buffer.observations[0], obs)
    assert not np.array_equal(lr.model.rollout_buffer.observations[0], first[0])
    assert lr.num_timesteps == 2 * 10 * 3


def test_the_rollout_does_not_depend_on_how_many_threads_numpys_blas_may_use(make_learner):
    """24 bodies and 256-wide layers, where a product on several BLAS threads can sum in another order: the
    rollout pins BLAS to one thread, so the buffer is the same whatever the process allows."""
    from threadpoolctl import threadpool_limits

    bufs = []
    for threads in (1, 4):
        lr, _ = make_learner(n_steps=20, n_bodies=24, net_arch=[256, 256])
        lr.restart_episodes(lr.env.reset())
        np.random.seed(3)
        with threadpool_limits(threads, user_api="blas"):
            collect(lr.model, lr.env)
        bufs.append(lr.model.rollout_buffer)
    for name in ("observations", "actions", "values", "log_probs", "advantages"):
        assert np.array_equal(getattr(bufs[0], name), getattr(bufs[1], name)), name
