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

from dataclasses import dataclass, field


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


@dataclass
class Curriculum:
    """State of the curriculum: current lesson and the returns seen in it."""

    lessons: list[Lesson]
    lesson: int = 1
    min_lesson_length: int = 50
    window: int = 50
    metric: str = "return"  #: 'return' or 'arrivals'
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
