"""ppo.mirror_coef: the update is SB3's at weight 0 and pays for asymmetry above it; the normalised observation's
mirror is the mirror of the raw one; a mirror-trained policy saves as a plain one; bad settings are refused."""

import numpy as np
import pytest
import torch
from stable_baselines3 import PPO

from gaitforge.body.genome import Genome
from gaitforge.config import ConfigError
from gaitforge.learn.config import PPOConfig
from gaitforge.learn.mirror import Mirror, MirrorPPO, mirror_loss, mirror_maps
from gaitforge.learn.normalise import make_vec_normalize
from gaitforge.learn.policy import load_policy
from gaitforge.learn.ppo import Learner
from gaitforge.run.config import RunConfig
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task.walk import WalkConfig

MAPS = RunConfig.from_dict({}).mirror()  #: the quadruped's (observation perm, sign, action perm, sign)


@pytest.fixture
def make_walker():
    """``make(**ppo) -> Learner`` over 3 bodies of different proportions on the walking task (30-step episodes),
    with the quadruped's mirror maps."""
    envs = []

    def make(**ppo):
        genomes = [Genome(np.full(Genome.default().scales.shape, s)) for s in (1.0, 0.7, 1.4)]
        venv = PopulationVecEnv(genomes, task=WalkConfig(max_episode_steps=30), nthread=0, seed=0)
        envs.append(venv)
        cfg = PPOConfig(minibatches=2, n_epochs=2, **ppo)
        return Learner(make_vec_normalize(venv, cfg, 0.99), cfg, 40, seed=0, mirror=MAPS)

    yield make
    for venv in envs:
        venv.close()


def _params(lr):
    return [p.detach().clone() for p in lr.model.policy.parameters()]


def test_at_weight_zero_the_update_is_sb3s_bit_for_bit(make_walker):
    """MirrorPPO's train is SB3's with one term added: at weight 0 three rounds give SB3's parameters exactly."""
    plain = make_walker()  # each learner seeds the global generators SB3's minibatches draw from: run one, then
    assert type(plain.model) is PPO  # make the other
    for _ in range(3):
        s_plain = plain.learn_round()
    mirrored = make_walker()
    mirrored.model.__class__ = MirrorPPO  # the same model, updated by the copy of SB3's train
    mirrored.model.mirror = mirror_maps(MAPS, mirrored.env)
    for _ in range(3):
        s_mirror = mirrored.learn_round()
    for a, b in zip(_params(plain), _params(mirrored)):
        assert torch.equal(a, b)
    assert s_mirror["train/policy_gradient_loss"] == s_plain["train/policy_gradient_loss"]
    assert s_mirror["train/mirror_loss"] > 0  # measured, not paid


def test_the_mirror_term_makes_the_policy_symmetric(make_walker):
    """Eight rounds at weight 100 leave the action means of mirrored states closer to mirror images (under 0.4 of
    the squared gap) than the same rounds without the term; the update runs as MirrorPPO and logs the loss."""
    loss = {}
    for coef in (0.0, 100.0):
        lr = make_walker(mirror_coef=coef)
        assert isinstance(lr.model, MirrorPPO) is (coef > 0)
        for _ in range(8):
            scalars = lr.learn_round()
        obs_m, act_m = mirror_maps(MAPS, lr.env)
        obs = torch.from_numpy(lr.model.rollout_buffer.observations.reshape(-1, 140))
        with torch.no_grad():
            loss[coef] = float(mirror_loss(lr.model.policy, obs, obs_m, act_m))
        if coef:
            assert scalars["train/mirror_loss"] > 0
    assert loss[0.0] > 1e-4
    assert loss[100.0] < 0.4 * loss[0.0], loss


def test_the_normalised_mirror_is_the_normalised_raw_mirror_and_its_own_inverse(make_walker):
    lr = make_walker()
    lr.learn_round()
    perm, sign = MAPS[:2]
    raw = np.asarray(lr.env.get_original_obs(), dtype=np.float32)
    m = Mirror(perm, sign, lr.env)
    normalised = torch.from_numpy(lr.env.normalize_obs(raw))
    expected = lr.env.normalize_obs((sign * raw[:, perm]).astype(np.float32))
    np.testing.assert_allclose(m(normalised).numpy(), expected, atol=1e-4)
    np.testing.assert_allclose(m(m(normalised)).numpy(), normalised.numpy(), atol=1e-4)
    assert not np.allclose(expected, normalised.numpy(), atol=1e-2)  # the image differs from the body


def test_a_mirror_trained_policy_saves_as_a_plain_sb3_policy_and_resumes(make_walker, tmp_path):
    lr = make_walker(mirror_coef=10.0)
    lr.learn_round()
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    saved = load_policy(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    assert type(saved.model) is PPO
    again = make_walker(mirror_coef=10.0)
    again.load(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    for a, b in zip(_params(lr), _params(again)):
        assert torch.equal(a, b)
    assert again.model.mirror is not None and again.model.mirror_coef == 10.0


def test_bad_mirror_settings_are_refused():
    for bad in (-1.0, "yes", True, float("inf")):
        with pytest.raises(ConfigError, match="ppo.mirror_coef"):
            PPOConfig(mirror_coef=bad).validate("ppo", 800)
    with pytest.raises(ConfigError, match="ppo.mirror_coef.*left-right mirror"):
        RunConfig.from_dict({"task": {"kind": "seed"}, "ppo": {"mirror_coef": 1.0}})
    with pytest.raises(ValueError, match="mirror maps"):
        Learner(None, PPOConfig(mirror_coef=1.0), 40, seed=0)
    assert RunConfig.from_dict({"task": {"kind": "seed"}}).mirror() is None


def test_a_mirror_run_killed_and_resumed_ends_bit_for_bit(tmp_path):
    """ppo.mirror_coef 10: a tiny run killed after a checkpoint and resumed ends with the uninterrupted run's
    metrics, population and policy."""
    from kill_resume import killed_and_resumed

    from gaitforge.run.store import RunDir

    ref, run = killed_and_resumed(tmp_path, "ga", "--set", "ppo.mirror_coef=10")
    assert RunDir(run).config()["ppo"]["mirror_coef"] == 10.0
    a, b = (load_policy(d / "best" / "policy.zip", None).model.policy for d in (ref, run))
    for x, y in zip(a.parameters(), b.parameters()):
        assert torch.equal(x, y)
