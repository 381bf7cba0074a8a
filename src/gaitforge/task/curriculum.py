"""Curricula: lessons and the rule that moves between them.

Lesson i's ``threshold`` is the pass mark of lesson i, on the curriculum's ``metric``:
'return' (the seed's, SPEC 4 Table 1: the mean return of the last ``window`` completed
episodes must be above it) or 'arrivals' (the walking task's: the share of the last
``window`` completed episodes that reached the goal must be at least it).  The population
advances when it has completed at least ``min_lesson_length`` episodes in the current
lesson (ML-Agents' idea) and passes.  It never goes back.  Optionally (``curriculum.exam_episodes``)
an 'arrivals' lesson also passes on a deterministic exam of the policy: training episodes carry the
policy's exploration noise, which can hold a walker that arrives every time without it under the mark.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..config import ConfigError, need


@dataclass(frozen=True)
class Lesson:
    distance: float  #: m from start to goal
    angle: float  #: deg, max goal angle off the forward axis
    radius: float  #: m, acceptance radius
    threshold: float  #: pass mark on the curriculum's metric (ignored on the last lesson)
    time_limit: float = 0.0  #: s, this lesson's episode limit (0: the task's max_episode_steps)
    #: share of a graded world's relief in this lesson (``World.graded``: rough bumps, slope grade, step
    #: height scale by it; 1: the world as configured; evaluation always uses 1)
    relief: float = 1.0
    #: each episode's relief is drawn uniformly in [relief - relief_spread, relief] (0: every episode at relief)
    relief_spread: float = 0.0


#: Seed Table 1; index 0 is its 'default' column, 1-5 its lessons.
SEED_LESSONS: tuple[Lesson, ...] = (
    Lesson(10.0, 0.0, 6.0, 0.0),
    Lesson(15.0, 0.0, 6.0, 0.0),
    Lesson(20.0, 5.0, 6.0, 0.0),
    Lesson(25.0, 10.0, 6.0, 10.0),
    Lesson(35.0, 15.0, 6.0, 10.0),
    Lesson(55.0, 30.0, 6.0, 0.0),
)

#: The walking task's lessons: the bearing widens to any direction; each limit leaves time to
#: walk the distance (less the radius) at ~0.45-0.6 m/s, turning included.  Every lesson has the world's
#: full relief: ramps of it, and a random share per episode, were tried on rough ground and did not help
#: (docs/DECISIONS.md).
WALK_LESSONS: tuple[Lesson, ...] = (
    Lesson(15.0, 0.0, 6.0, 0.8, 20.0),
    Lesson(15.0, 30.0, 6.0, 0.8, 20.0),
    Lesson(20.0, 60.0, 6.0, 0.8, 30.0),
    Lesson(20.0, 120.0, 6.0, 0.8, 36.0),
    Lesson(25.0, 180.0, 6.0, 0.8, 40.0),
)
METRICS = ("return", "arrivals")
_LESSON_KEYS = tuple(f.name for f in dataclasses.fields(Lesson))


@dataclass
class CurriculumConfig:
    """Run config section ``curriculum``: the lessons and when to advance (the default run's values)."""

    #: distance (m), angle (deg), radius (m), threshold (pass mark) and optionally time_limit (s), relief
    #: (share of a graded world's relief, 0-1) and relief_spread (episodes draw relief uniformly in
    #: [relief - relief_spread, relief]) of each lesson
    lessons: list[dict[str, float]] = field(default_factory=lambda: [dataclasses.asdict(x) for x in WALK_LESSONS])
    start_lesson: int = 0  #: index into lessons (the seed starts at 1: its index 0 is Table 1's 'default')
    min_lesson_length: int = 100  #: completed episodes in a lesson before it may advance
    window: int = 100  #: the pass mark is met by this many most recent episodes in the lesson
    #: 'arrivals': the share of the window's episodes that reached the goal is >= the threshold;
    #: 'return' (the seed's): their mean return is above it
    metric: str = "arrivals"
    #: 0: off; ignored under metric 'return' (exams count arrivals).  Deterministic episodes of the policy (the
    #: population's bodies in turn, fresh goals of the lesson) that may pass a lesson its training episodes do
    #: not: if their share of arrivals meets the threshold.  Taken every ``exam_every`` generations while the
    #: window's share is >= ``exam_from``
    exam_episodes: int = 20
    exam_every: int = 5  #: generations between exams
    exam_from: float = 0.5  #: the window's share of arrivals from which exams are taken
    #: the share of the population, best fitness first, whose episodes count towards the pass mark and whose
    #: bodies sit the exams; 1: every body.  Below 1 for a search that asks for diverse bodies on purpose
    #: (MAP-Elites), where most of a generation's bodies cannot walk yet and would hold every lesson back
    judged_share: float = 1.0

    def judged(self, fitness: np.ndarray) -> list[int]:
        """Indices of the population's bodies that the pass mark and the exams judge, in population order: the
        best ``judged_share`` of them by fitness (at least one), ties to the earlier body."""
        n = len(fitness)
        if self.judged_share >= 1:
            return list(range(n))
        k = max(1, int(round(self.judged_share * n)))
        return sorted(np.argsort(-np.asarray(fitness, dtype=float), kind="stable")[:k].tolist())

    def lesson_list(self) -> list[Lesson]:
        return [Lesson(**x) for x in self.lessons]

    def start(self) -> "Curriculum":
        """The curriculum's state at the start of a run."""
        return Curriculum(self.lesson_list(), self.start_lesson, self.min_lesson_length, self.window, self.metric)

    def validate(self, key: str = "curriculum") -> None:
        """ConfigError naming ``key.<field>`` (or a lesson's) for a bad value."""
        need(isinstance(self.lessons, list) and len(self.lessons) >= 1, f"{key}.lessons", self.lessons,
             "must be a non-empty list")
        need(self.metric in METRICS, f"{key}.metric", self.metric, f"must be one of {list(METRICS)}")
        for i, les in enumerate(self.lessons):
            _validate_lesson(les, f"{key}.lessons[{i}]", self.metric)
        need(0 <= self.start_lesson < len(self.lessons), f"{key}.start_lesson", self.start_lesson,
             f"must index the {len(self.lessons)} lessons")
        need(self.min_lesson_length >= 0, f"{key}.min_lesson_length", self.min_lesson_length, "must be >= 0")
        need(self.window >= 1, f"{key}.window", self.window, "must be >= 1")
        need(isinstance(self.exam_episodes, int) and self.exam_episodes >= 0, f"{key}.exam_episodes",
             self.exam_episodes, "must be a whole number >= 0 (0: no exams)")
        need(isinstance(self.exam_every, int) and self.exam_every >= 1, f"{key}.exam_every", self.exam_every,
             "must be a whole number >= 1")
        need(0 <= self.exam_from <= 1, f"{key}.exam_from", self.exam_from,
             "is a share of arrivals, must be in [0, 1]")
        need(isinstance(self.judged_share, (int, float)) and not isinstance(self.judged_share, bool)
             and 0 < self.judged_share <= 1, f"{key}.judged_share", self.judged_share,
             "is a share of the population, must be in (0, 1]")


def _validate_lesson(les: Any, key: str, metric: str) -> None:
    if not isinstance(les, dict) or not {"distance", "angle", "radius", "threshold"} <= set(les) \
            or not set(les) <= set(_LESSON_KEYS):
        raise ConfigError(f"{key}={les!r}: needs distance, angle, radius, threshold "
                          f"and optionally time_limit, relief and relief_spread")
    for k, v in les.items():
        need(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v), f"{key}.{k}", v,
             "must be a finite number")
    need(les["distance"] > 0, f"{key}.distance", les["distance"], "must be > 0")
    need(les["radius"] > 0, f"{key}.radius", les["radius"], "must be > 0")
    need(0 <= les["angle"] <= 180, f"{key}.angle", les["angle"], "must be in [0, 180]")
    need(les.get("time_limit", 0) >= 0, f"{key}.time_limit", les.get("time_limit"),
         "must be >= 0 (s; 0: task.max_episode_steps)")
    need(0 <= les.get("relief", 1) <= 1, f"{key}.relief", les.get("relief"),
         "must be in [0, 1] (a share of the world's relief)")
    need(0 <= les.get("relief_spread", 0) <= les.get("relief", 1), f"{key}.relief_spread", les.get("relief_spread"),
         "must be in [0, relief] (episodes draw relief in [relief - spread, relief])")
    if metric == "arrivals":
        need(0 <= les["threshold"] <= 1, f"{key}.threshold", les["threshold"],
             "is a share of arrivals, must be in [0, 1]")


@dataclass
class Curriculum:
    """State of the curriculum: current lesson and the returns seen in it (``CurriculumConfig.start``)."""

    lessons: list[Lesson]
    lesson: int
    min_lesson_length: int
    window: int
    metric: str  #: 'return' or 'arrivals'
    returns: list[float] = field(default_factory=list)  #: completed-episode returns (or 0/1 arrivals) in this lesson

    @property
    def current(self) -> Lesson:
        return self.lessons[self.lesson]

    @property
    def is_last(self) -> bool:
        return self.lesson >= len(self.lessons) - 1

    def score(self) -> float | None:
        """Mean return (or arrival share) of the last `window` episodes in this lesson (None before any)."""
        if not self.returns:
            return None
        recent = self.returns[-self.window:]
        return sum(recent) / len(recent)

    def update(self, episode_returns: list[float], reached: list[bool] | None = None) -> bool:
        """Record completed episodes (their returns, and whether each reached the goal); advance one
        lesson if the pass mark is met.  True if advanced."""
        if self.metric == "arrivals":
            if reached is None:
                raise ValueError("an 'arrivals' curriculum needs each episode's arrival")
            self.returns.extend(1.0 if r else 0.0 for r in reached)
        else:
            self.returns.extend(float(r) for r in episode_returns)
        if self.is_last or len(self.returns) < max(self.min_lesson_length, 1):
            return False
        s = self.score()
        passed = s is not None and (s >= self.current.threshold if self.metric == "arrivals"
                                    else s > self.current.threshold)
        if passed:
            self.lesson += 1
            self.returns = []
            return True
        return False

    def exam_due(self, exam_from: float) -> bool:
        """An 'arrivals' lesson not passed on its training episodes, with a full window whose share of
        arrivals is at least ``exam_from``: a deterministic exam may pass it (``pass_exam``)."""
        if self.metric != "arrivals" or self.is_last or len(self.returns) < max(self.min_lesson_length, 1):
            return False
        s = self.score()
        return s is not None and exam_from <= s < self.current.threshold

    def pass_exam(self, share: float) -> bool:
        """Advance one lesson if an exam's share of arrivals meets the pass mark.  True if advanced."""
        if self.is_last or share < self.current.threshold:
            return False
        self.lesson += 1
        self.returns = []
        return True

    def state(self) -> dict:
        return {"lesson": self.lesson, "returns": list(self.returns)}

    def load_state(self, st: dict) -> None:
        self.lesson = int(st["lesson"])
        self.returns = [float(x) for x in st["returns"]]
