"""The one episode loop: a policy plays every env of a backend from a reset (or a given state) to its episode's end.

The trainer's exams and champion pick, ``gaitforge eval`` (goals, courses, morphs), ``gait``, ``play``, the report's
video and the glTF export all run their episodes here; what each keeps of an episode (poses, frames, a new goal when
one is reached) is a watcher, called after the reset and after every control step.

An episode ends at the goal, in a fall, when the simulation goes unstable, at the task's time limit or after
``limit`` control steps; its outcome is one of ``OUTCOMES`` (``outcome_of``).  An env whose episode has ended steps on,
unread, until every env's has: the batch is stepped as one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Iterable

import numpy as np

#: How an episode ends, in the order ``outcome_of`` checks the step's flags.
OUTCOMES = ("reached goal", "fell", "unstable simulation", "time out")


def outcome_of(reached: bool, fell: bool, unstable: bool, truncated: bool) -> str | None:
    """The outcome (``OUTCOMES``) of a step with these flags; None while the episode goes on."""
    if reached:
        return "reached goal"
    if fell:
        return "fell"
    if unstable:
        return "unstable simulation"
    if truncated:
        return "time out"
    return None


def episode_rng_state(seed: int, episode: int) -> dict:
    """The reset generator's state for episode `episode` of seed `seed`: ``SeedSequence(seed, spawn_key=(i,))``
    (episode 0's is the one a backend made with ``seed`` starts with)."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(episode,))).bit_generator.state


@dataclass
class Episodes:
    """The episodes of a backend's N envs as ``play`` runs them; a watcher reads them and may change ``obs``."""

    obs: np.ndarray  #: (N, obs_size): what the policy sees next (a watcher that changes the simulation replaces it)
    returns: np.ndarray = field(init=False)  #: (N,) float64: the rewards summed up to the episode's end
    steps: np.ndarray = field(init=False)  #: (N,) int: control steps taken up to the episode's end
    outcomes: list = field(init=False)  #: (N,) ``OUTCOMES`` (or 'stopped', ``stop``), None while one goes on

    def __post_init__(self) -> None:
        n = len(self.obs)
        self.returns, self.steps, self.outcomes = np.zeros(n), np.zeros(n, dtype=np.int64), [None] * n

    @property
    def reached(self) -> np.ndarray:
        """(N,) bool: the episodes that ended at the goal."""
        return np.array([o == "reached goal" for o in self.outcomes], dtype=bool)

    @property
    def done(self) -> bool:
        return all(o is not None for o in self.outcomes)

    def stop(self) -> None:
        """End every episode still going now, as 'stopped' (a watcher's: the viewer's window was closed)."""
        self.outcomes = [o or "stopped" for o in self.outcomes]


#: ``watcher(sim, episodes, result)``: after the reset (result None) and after every control step (its StepResult).
Watcher = Callable[[object, Episodes, object], None]


def play(sim, act: Callable[[np.ndarray], np.ndarray], *, obs: np.ndarray | None = None, batched: bool = False,
         limit: int | None = None, watch: Iterable[Watcher] = ()) -> Episodes:
    """One episode in each env of ``sim`` (a ``sim.backend.Backend``) under the policy ``act``.

    obs: (N, obs_size) to go on from the envs' current state (a course's next goal); None resets env 0, 1, ... first.
    batched: ``act`` maps (N, obs_size) to (N, nu); otherwise N = 1 and it maps one observation to one action.
    limit: end each episode after at most this many control steps (as a time out).
    watch: watchers, called in order after the reset and after every step (module docstring)."""
    if obs is None:
        obs = np.stack([sim.reset_env(i) for i in range(sim.n)])
    if not batched and len(obs) != 1:
        raise ValueError(f"an unbatched policy plays one env, the backend has {len(obs)}")
    eps = Episodes(obs)
    watch = tuple(watch)
    for w in watch:
        w(sim, eps, None)
    done = np.zeros(len(obs), dtype=bool)
    while not eps.done:
        a = act(eps.obs) if batched else np.asarray(act(eps.obs[0]), dtype=np.float64).reshape(1, -1)
        r = sim.step(a)
        eps.returns += np.where(done, 0.0, r.reward)
        eps.steps += ~done
        ended = r.terminated | r.truncated
        if limit is not None:
            ended = ended | (eps.steps >= limit)
        for i in np.flatnonzero(ended & ~done):
            eps.outcomes[i] = outcome_of(bool(r.reached[i]), bool(r.fell[i]), bool(r.unstable[i]), True)
        done |= ended
        eps.obs = r.obs
        for w in watch:
            w(sim, eps, r)
    return eps
