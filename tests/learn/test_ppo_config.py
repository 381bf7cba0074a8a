"""PPOConfig's defaults are the default run's, and its checks name the key."""

import dataclasses

import pytest

from gaitforge.config import ConfigError
from gaitforge.learn.config import PPOConfig
from gaitforge.run.config import RunConfig, resolve


def test_defaults_are_the_default_runs():
    assert PPOConfig() == RunConfig().ppo == resolve("default").ppo == resolve("walk-v1").ppo
    assert (PPOConfig().n_epochs, PPOConfig().minibatches, PPOConfig().log_std_init) == (5, 8, -1.0)
    assert PPOConfig().net_arch == [128, 128]


def test_every_field_has_a_line_of_doc():
    import ast
    import inspect

    from gaitforge.learn import config

    body = next(n for n in ast.parse(inspect.getsource(config)).body if getattr(n, "name", "") == "PPOConfig").body
    documented = {a.target.id for a, doc in zip(body, body[1:])
                  if isinstance(a, ast.AnnAssign) and isinstance(doc, ast.Expr) and isinstance(doc.value, ast.Constant)}
    assert documented == {f.name for f in dataclasses.fields(PPOConfig)}


@pytest.mark.parametrize("bad, key", [({"n_epochs": 0}, "ppo.n_epochs"), ({"minibatches": 3}, "ppo.minibatches"),
                                      ({"gamma": 1.5}, "ppo.gamma"), ({"net_arch": [128, 0]}, "ppo.net_arch"),
                                      ({"train_threads": 0}, "ppo.train_threads"), ({"anneal_lr": 1}, "ppo.anneal_lr")])
def test_validate_names_the_key(bad, key):
    with pytest.raises(ConfigError, match=f"^{key}="):
        PPOConfig(**bad).validate("ppo", 10_000)
