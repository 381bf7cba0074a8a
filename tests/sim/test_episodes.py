"""The one episode loop (sim.episodes.play): ends, returns, watchers, limits, on a scripted backend and a real one."""

from types import SimpleNamespace

import numpy as np
import pytest

from gaitforge.sim.episodes import OUTCOMES, Episodes, episode_rng_state, outcome_of, play


class Scripted:
    """A backend whose env i ends at step ends[i] with flags flags[i] (reached, fell, unstable); reward = step."""

    def __init__(self, ends, flags, nu=2):
        self.n, self.nu, self.ends, self.flags = len(ends), nu, ends, flags
        self.k, self.resets, self.actions = 0, [], []

    def reset_env(self, i):
        self.resets.append(i)
        return np.full(3, float(i), dtype=np.float32)

    def step(self, action):
        self.actions.append(np.array(action))
        self.k += 1
        f = np.zeros((5, self.n), bool)  # reached, fell, terminated, truncated, unstable (as a StepResult's)
        for i, (end, (reached, fell, unstable)) in enumerate(zip(self.ends, self.flags)):
            if self.k == end:
                f[:, i] = reached, fell, reached or fell, unstable or not (reached or fell), unstable
        return SimpleNamespace(obs=np.full((self.n, 3), float(self.k), dtype=np.float32),
                               reward=np.full(self.n, float(self.k)), reached=f[0], fell=f[1], terminated=f[2],
                               truncated=f[3], unstable=f[4])


def test_each_env_ends_on_its_own_step_with_its_outcome_and_the_rewards_up_to_it():
    sim = Scripted([3, 1, 5, 2], [(True, False, False), (False, True, False), (False, False, False),
                                  (False, False, True)])
    eps = play(sim, lambda obs: np.zeros((len(obs), 2)), batched=True)
    assert sim.resets == [0, 1, 2, 3] and sim.k == 5  # ended envs step on unread until the last one ends
    assert eps.outcomes == ["reached goal", "fell", "time out", "unstable simulation"]
    assert eps.steps.tolist() == [3, 1, 5, 2]
    assert eps.returns.tolist() == [1 + 2 + 3, 1, 15, 3]
    assert eps.reached.tolist() == [True, False, False, False] and eps.done


def test_a_limit_ends_an_episode_as_a_time_out_and_an_unbatched_policy_gets_one_observation():
    sim = Scripted([50], [(True, False, False)])
    seen = []
    eps = play(sim, lambda obs: seen.append(obs.shape) or [0.5, -0.5], limit=4)
    assert eps.outcomes == ["time out"] and eps.steps.tolist() == [4] and sim.k == 4
    assert seen == [(3,)] * 4 and sim.actions[0].tolist() == [[0.5, -0.5]]
    with pytest.raises(ValueError, match="one env"):
        play(Scripted([1, 1], [(True, False, False)] * 2), lambda obs: [0, 0])


def test_watchers_see_the_reset_and_every_step_and_may_replace_the_observation():
    sim = Scripted([3], [(False, True, False)])
    calls, acted = [], []

    def watch(sim, eps, r):
        calls.append((None if r is None else int(eps.steps[0]), eps.outcomes[0]))
        eps.obs = np.full((1, 3), 100.0 + len(calls))

    play(sim, lambda obs: acted.append(float(obs[0])) or [0, 0], watch=[watch])
    assert calls == [(None, None), (1, None), (2, None), (3, "fell")]
    assert acted == [101.0, 102.0, 103.0]  # the policy acts on what the watcher left


def test_a_watcher_can_stop_every_episode():
    sim = Scripted([100], [(True, False, False)])
    eps = play(sim, lambda obs: [0, 0], watch=[lambda sim, eps, r: r is not None and eps.stop()])
    assert eps.outcomes == ["stopped"] and sim.k == 1


def test_outcome_of_checks_the_flags_in_the_order_of_outcomes():
    assert outcome_of(True, True, True, True) == OUTCOMES[0]
    assert [outcome_of(False, True, True, True), outcome_of(False, False, True, True),
            outcome_of(False, False, False, True)] == list(OUTCOMES[1:])
    assert outcome_of(False, False, False, False) is None
    assert Episodes(np.zeros((2, 3))).outcomes == [None, None]


def test_on_the_real_backend_play_matches_a_hand_written_loop_and_episode_0_is_the_backends_first():
    from gaitforge.body.builder import BodyConfig
    from gaitforge.body.genome import Genome
    from gaitforge.run.config import resolve
    from gaitforge.sim.backend import make_backend

    cfg = resolve(None, None, [])
    task = cfg.task_config(0)
    genomes = [Genome.default(cfg.body.body_plan())] * 3
    w = np.random.default_rng(0).normal(scale=0.3, size=(140, 33))
    act = lambda obs: np.tanh(obs @ w)  # noqa: E731

    def reference():
        sim = make_backend(genomes, BodyConfig(), task, nthread=0, seed=4, textures=False)
        obs = np.stack([sim.reset_env(i) for i in range(sim.n)])
        done, arrived, returns = np.zeros(3, bool), np.zeros(3, bool), np.zeros(3)
        while not done.all():
            r = sim.step(act(obs))
            arrived |= r.reached & ~done
            returns += np.where(done, 0.0, r.reward)
            done |= r.terminated | r.truncated
            obs = r.obs
        sim.close()
        return arrived, returns

    sim = make_backend(genomes, BodyConfig(), task, nthread=0, seed=4, textures=False)
    eps = play(sim, act, batched=True)
    sim.close()
    arrived, returns = reference()
    assert np.array_equal(eps.returns, returns) and np.array_equal(eps.reached, arrived)
    one, again = (make_backend(genomes[:1], BodyConfig(), task, nthread=0, seed=4) for _ in range(2))
    again.set_rng_states([episode_rng_state(4, 0)])
    assert np.array_equal(one.reset_env(0), again.reset_env(0))
    one.close()
    again.close()
