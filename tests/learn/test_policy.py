"""The one policy loader: an older run's saved policy acts as SB3's deterministic action on the normalised
observation; its torch module gives the same actions; the live policy's numpy actions agree."""

from pathlib import Path

import numpy as np
import pytest

from gaitforge.learn.normalise import load_vecnormalize
from gaitforge.learn.policy import SavedPolicy, deterministic_actions, load_policy

OLD_RUN = Path(__file__).resolve().parents[2] / "results" / "walking" / "coevo-s0"


@pytest.fixture(scope="module")
def saved():
    return load_policy(OLD_RUN / "best" / "policy.zip", OLD_RUN / "best" / "vecnormalize.pkl")


def _observations(n, seed=0):
    vn = load_vecnormalize(OLD_RUN / "best" / "vecnormalize.pkl")
    rng = np.random.default_rng(seed)
    return (vn.obs_rms.mean + rng.normal(0, 1.5, (n, vn.obs_rms.mean.shape[0])) * np.sqrt(vn.obs_rms.var)).astype(
        np.float32), vn


def test_an_older_runs_policy_acts_as_sb3s_deterministic_action(saved):
    from stable_baselines3 import PPO

    obs, vn = _observations(200)
    r = vn.obs_rms
    model = PPO.load(str(OLD_RUN / "best" / "policy.zip"), device="cpu")
    x = np.clip((obs - r.mean) / np.sqrt(r.var + vn.epsilon), -vn.clip_obs, vn.clip_obs).astype(np.float32)
    want, _ = model.predict(x, deterministic=True)
    assert (saved.obs_size, saved.nu) == (140, 33)
    assert np.array_equal(saved(obs), want)
    assert np.array_equal(saved(obs[7]), model.predict(x[7], deterministic=True)[0])  # one observation: one action
    assert np.abs(want).max() <= 1.0


def test_its_torch_module_gives_the_same_actions(saved):
    import torch

    obs, _ = _observations(300, seed=1)
    obs[:20] *= 40.0  # far outside the statistics: the observation clip and the action clip
    with torch.no_grad():
        got = saved.torch_module()(torch.from_numpy(obs)).numpy()
    assert np.abs(got - saved(obs)).max() < 1e-6
    assert (np.abs(got) == 1.0).any()


def test_without_statistics_the_raw_observation_goes_in(saved, tmp_path):
    raw = SavedPolicy(saved.model, None)
    assert load_policy(OLD_RUN / "best" / "policy.zip", tmp_path / "none.pkl").normaliser is None
    obs, _ = _observations(5)
    want, _ = saved.model.predict(obs, deterministic=True)
    assert np.array_equal(raw(obs), want)


def test_the_live_policys_actions_agree_with_the_saved_ones(make_learner, tmp_path):
    lr, venv = make_learner(n_steps=20)
    lr.learn_round()
    lr.env.training = False
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    obs = np.asarray(lr.env.get_original_obs(), dtype=np.float32)
    live = deterministic_actions(lr.model.policy, lr.env)(obs)
    assert live.dtype == np.float64 and live.shape == (3, 33)
    np.testing.assert_allclose(live, load_policy(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")(obs),
                               atol=1e-5)
