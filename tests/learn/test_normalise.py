"""The one observation normaliser: the training wrapper's numbers, the frozen reader's and the torch module's agree
bit for bit with the numpy formulas; saved statistics of this version and of older runs load."""

from pathlib import Path

import numpy as np
import pytest

from gaitforge.body.genome import Genome
from gaitforge.learn.config import PPOConfig
from gaitforge.learn.normalise import FastVecNormalize, ObsNormaliser, _update_rms, load_vecnormalize, make_vec_normalize
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task.seed_goal import SeedGoalConfig

#: A run of results/ saved before learn/ was split (its pickle names gaitforge.learn.ppo.FastVecNormalize).
OLD_RUN = Path(__file__).resolve().parents[2] / "results" / "walking" / "coevo-s0"


def _numpy_norm(obs, rms, eps, clip):
    """The formula as numpy writes it (SB3's VecNormalize.normalize_obs), then float32."""
    return np.clip((obs - rms.mean) / np.sqrt(rms.var + eps), -clip, clip).astype(np.float32)


def _make_env():
    return PopulationVecEnv([Genome.default()] * 3, task=SeedGoalConfig(max_episode_steps=25), nthread=0, seed=4)


def test_fast_vec_normalize_keeps_its_numpy_numbers_and_sb3s_statistics():
    """The compiled normalisation gives bit for bit what the numpy formulas it replaced gave (float64
    moments, SB3's merge), observations, rewards, terminal observations and statistics alike, over
    episodes that end and restart; and agrees with SB3's VecNormalize (float32 moments) to rounding."""
    from stable_baselines3.common.vec_env import VecNormalize

    class NumpyReference(FastVecNormalize):
        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            _update_rms(self.obs_rms, obs)
            obs = _numpy_norm(obs, self.obs_rms, self.epsilon, 10.0)
            self.returns = self.returns * self.gamma + rewards
            _update_rms(self.ret_rms, self.returns)
            rewards = self.normalize_reward(rewards)
            for i in np.flatnonzero(dones):
                infos[i]["terminal_observation"] = _numpy_norm(infos[i]["terminal_observation"], self.obs_rms,
                                                               self.epsilon, 10.0)
            self.returns[dones] = 0
            return obs, rewards, dones, infos

    fast = make_vec_normalize(_make_env(), PPOConfig(), 0.99)
    ref = NumpyReference(_make_env(), norm_obs=True, norm_reward=True, gamma=0.99, clip_obs=10.0)
    sb3 = VecNormalize(_make_env(), norm_obs=True, norm_reward=True, gamma=0.99, clip_obs=10.0)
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
    want = _numpy_norm(o, fast.obs_rms, fast.epsilon, 10.0)
    assert np.array_equal(fast.normalize_obs(o), want, equal_nan=True)
    assert np.array_equal(fast.normalize_obs(o[1]), want[1])
    frozen = ObsNormaliser.of(fast)  # the readers' normaliser: the same numbers
    assert np.array_equal(frozen(o), want, equal_nan=True) and np.array_equal(frozen(o[1]), want[1])
    for venv in (fast, ref, sb3):
        venv.close()


@pytest.fixture(scope="module")
def old_stats():
    return load_vecnormalize(OLD_RUN / "best" / "vecnormalize.pkl")


def test_an_older_runs_statistics_load_and_normalise_as_the_numpy_formula(old_stats):
    assert type(old_stats) is FastVecNormalize and old_stats.norm_obs and old_stats.clip_obs == 10.0
    norm = ObsNormaliser.load(OLD_RUN / "best" / "vecnormalize.pkl")
    d = old_stats.obs_rms.mean.shape[0]
    rng = np.random.default_rng(1)
    obs = (old_stats.obs_rms.mean + rng.normal(0, 1, (500, d)) * np.sqrt(old_stats.obs_rms.var) * 4).astype(np.float32)
    obs[0, :5] = [np.nan, np.inf, -np.inf, 1e30, -1e30]
    want = _numpy_norm(obs, old_stats.obs_rms, old_stats.epsilon, old_stats.clip_obs)
    got = norm(obs)
    assert got.dtype == np.float32 and np.array_equal(got, want, equal_nan=True)
    assert (np.abs(want[1:]) == 10.0).any()  # the clip is exercised
    assert np.array_equal(norm(obs[3]), want[3])


def test_the_torch_module_is_the_same_numbers(old_stats):
    import torch

    norm = ObsNormaliser.of(old_stats)
    rng = np.random.default_rng(2)
    obs = rng.normal(0, 50, (300, norm.mean.shape[0])).astype(np.float32)
    with torch.no_grad():
        got = norm.torch_module()(torch.from_numpy(obs)).numpy()
    assert got.dtype == np.float32 and np.array_equal(got, norm(obs))


def test_no_statistics_no_normaliser(tmp_path):
    venv = _make_env()
    fast = make_vec_normalize(venv, PPOConfig(normalize_obs=False), 0.99)
    fast.save(str(tmp_path / "vn.pkl"))
    assert ObsNormaliser.load(tmp_path / "vn.pkl") is None
    assert ObsNormaliser.load(tmp_path / "missing.pkl") is None and ObsNormaliser.load(None) is None
    venv.close()


def test_saved_statistics_load_with_sb3_alone(tmp_path):
    """The file is SB3's own VecNormalize, so SB3's loader reads it wherever gaitforge keeps its wrapper."""
    from stable_baselines3.common.vec_env import VecNormalize

    venv = _make_env()
    fast = make_vec_normalize(venv, PPOConfig(), 0.99)
    fast.reset()
    for _ in range(5):
        fast.step(np.zeros((3, 33), np.float32))
    fast.save(str(tmp_path / "vn.pkl"))
    assert b"gaitforge" not in (tmp_path / "vn.pkl").read_bytes()
    plain = VecNormalize.load(str(tmp_path / "vn.pkl"), _make_env())
    ours = load_vecnormalize(tmp_path / "vn.pkl")
    for vn in (plain, ours):
        assert type(vn) is VecNormalize
        for a, b in ((vn.obs_rms, fast.obs_rms), (vn.ret_rms, fast.ret_rms)):
            assert np.array_equal(a.mean, b.mean) and np.array_equal(a.var, b.var) and a.count == b.count
    venv.close()
    plain.close()
