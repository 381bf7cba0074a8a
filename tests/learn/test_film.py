"""ppo.genome_film: a new FiLM policy is the plain MLP of its layers; after updates the genome modulates its
hidden units; its numpy copy (the rollout's), its saved file and its torch module (ONNX's) agree; bad settings
are refused."""

import numpy as np
import pytest
import torch

from gaitforge.body.genome import Genome
from gaitforge.config import ConfigError
from gaitforge.learn.config import PPOConfig
from gaitforge.learn.film import FiLMPolicy
from gaitforge.learn.normalise import make_vec_normalize
from gaitforge.learn.policy import NumpyPolicy, deterministic_actions, load_policy
from gaitforge.learn.ppo import Learner
from gaitforge.run.config import RunConfig
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task.walk import WalkConfig, observation_structure


@pytest.fixture
def film_learner():
    """A FiLM learner over 3 bodies of different proportions on the walking task (30-step episodes)."""
    scales = [1.0, 0.7, 1.4]
    genomes = [Genome(np.full(Genome.default().scales.shape, s)) for s in scales]
    venv = PopulationVecEnv(genomes, task=WalkConfig(max_episode_steps=30), nthread=0, seed=0)
    cols = observation_structure(genomes[0].plan)["genome"]
    cfg = PPOConfig(minibatches=2, n_epochs=2, genome_film=True)
    lr = Learner(make_vec_normalize(venv, cfg, 0.99), cfg, 40, seed=0, genome=(cols.start, cols.stop))
    yield lr, cols
    venv.close()


def _obs(n, d, seed=0):
    return np.random.default_rng(seed).standard_normal((n, d)).astype(np.float32)


def test_a_new_film_policy_is_the_plain_mlp_of_its_own_layers(film_learner):
    lr, cols = film_learner
    pol = lr.model.policy
    assert isinstance(pol, FiLMPolicy) and pol.genome == (cols.start, cols.stop) == (116, 140)

    def plain(x):  # the plain MLP of the FiLM net's own layers
        for lin in pol.mlp_extractor.policy_net.layers:
            x = torch.tanh(lin(x))
        return pol.action_net(x)

    x = torch.from_numpy(_obs(50, 140))
    x2 = x.clone()
    x2[:, cols] = 0.0  # another genome: still the plain MLP while the films are zero
    with torch.no_grad():
        film, film2 = (pol.action_net(pol.mlp_extractor.forward_actor(o)) for o in (x, x2))
        assert torch.equal(film, plain(x))
        assert not torch.equal(film2, film)  # the genome columns are inputs of the first layer too
        assert torch.equal(film2, plain(x2))


def test_after_updates_the_genome_scales_the_hidden_units_and_the_numpy_copy_agrees(film_learner):
    lr, cols = film_learner
    for _ in range(3):
        lr.learn_round()
    pol = lr.model.policy
    net = pol.mlp_extractor.policy_net
    assert all(float(f.weight.detach().abs().max()) > 0 for f in net.films)
    x = _obs(64, 140, seed=1)
    with torch.no_grad():
        e_a = torch.tanh(net.encoder(torch.from_numpy(x[:, cols])))
        e_b = torch.tanh(net.encoder(torch.from_numpy(-x[:, cols])))
        gamma_a, gamma_b = net.films[0](e_a).chunk(2, -1)[0], net.films[0](e_b).chunk(2, -1)[0]
        mean = pol.action_net(pol.mlp_extractor.forward_actor(torch.from_numpy(x))).numpy()
        value = pol.value_net(pol.mlp_extractor.forward_critic(torch.from_numpy(x))).numpy()[:, 0]
    assert float((gamma_a - gamma_b).abs().max()) > 1e-4  # two genomes, two gains
    mirror = NumpyPolicy(pol)
    assert mirror.mean(x).dtype == np.float32
    np.testing.assert_allclose(mirror.mean(x), mean, atol=1e-5)
    np.testing.assert_allclose(mirror.value(x), value, atol=1e-5)


def test_a_saved_film_policy_loads_as_one_and_acts_as_the_live_one(film_learner, tmp_path):
    lr, cols = film_learner
    lr.learn_round()
    lr.env.training = False
    lr.save(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    saved = load_policy(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    assert isinstance(saved.model.policy, FiLMPolicy) and saved.model.policy.genome == (cols.start, cols.stop)
    for a, b in zip(lr.model.policy.parameters(), saved.model.policy.parameters()):
        assert torch.equal(a, b)
    obs = np.asarray(lr.env.get_original_obs(), dtype=np.float32)
    live = deterministic_actions(lr.model.policy, lr.env)(obs)
    np.testing.assert_allclose(live, saved(obs), atol=1e-5)
    with torch.no_grad():
        module = saved.torch_module()(torch.from_numpy(obs)).numpy()
    np.testing.assert_allclose(module, saved(obs), atol=1e-5)
    resumed = Learner(lr.env, lr.cfg, 40, seed=0, genome=(cols.start, cols.stop))
    resumed.load(tmp_path / "policy.zip", tmp_path / "vecnormalize.pkl")
    for a, b in zip(lr.model.policy.parameters(), resumed.model.policy.parameters()):
        assert torch.equal(a, b)


def test_film_needs_the_genome_columns_and_a_task_that_observes_them():
    with pytest.raises(ConfigError, match="ppo.genome_film"):
        PPOConfig(genome_film="yes").validate("ppo", 800)
    with pytest.raises(ConfigError, match="ppo.genome_film.*observes the genome"):
        RunConfig.from_dict({"task": {"kind": "seed"}, "ppo": {"genome_film": True}})
    cfg = RunConfig.from_dict({"ppo": {"genome_film": True}})
    assert cfg.genome_columns() == (116, 140)
    assert RunConfig.from_dict({"task": {"kind": "seed"}}).genome_columns() is None
