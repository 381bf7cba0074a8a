"""A small learner on three default bodies (episodes of 30 steps), shared by the learn tests."""

import pytest

from gaitforge.body.genome import Genome
from gaitforge.learn.config import PPOConfig
from gaitforge.learn.normalise import make_vec_normalize
from gaitforge.learn.ppo import Learner
from gaitforge.sim.vec_env import PopulationVecEnv
from gaitforge.task.seed_goal import SeedGoalConfig


@pytest.fixture
def make_learner():
    """``make_learner(n_steps=40, total_steps=None, n_bodies=3, **ppo) -> (Learner, its PopulationVecEnv)``; closed
    at the test's end."""
    envs = []

    def make(n_steps=40, total_steps=None, n_bodies=3, **ppo):
        venv = PopulationVecEnv([Genome.default()] * n_bodies, task=SeedGoalConfig(max_episode_steps=30), nthread=0,
                                seed=0)
        envs.append(venv)
        cfg = PPOConfig(minibatches=2, n_epochs=2, **ppo)
        return Learner(make_vec_normalize(venv, cfg, 0.99), cfg, n_steps, seed=0, total_steps=total_steps), venv

    yield make
    for venv in envs:
        venv.close()
