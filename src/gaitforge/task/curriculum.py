"""The seed's curriculum (SPEC 4, Table 1): lessons and the rule that moves between them.

Lesson i's ``threshold`` is the mean score needed to move on from lesson i.  The
population advances when it has completed at least ``min_lesson_length`` episodes in
the current lesson (ML-Agents' idea) and the mean return of its last ``window``
completed episodes in that lesson is above the threshold.  It never goes back.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Lesson:
    distance: float  #: m from start to goal
    angle: float  #: deg, max goal angle off the forward axis
    radius: float  #: m, acceptance radius
    threshold: float  #: mean return needed to move on (ignored on the last lesson)


#: Seed Table 1; index 0 is its 'default' column, 1-5 its lessons.
SEED_LESSONS: tuple[Lesson, ...] = (
    Lesson(10.0, 0.0, 6.0, 0.0),
    Lesson(15.0, 0.0, 6.0, 0.0),
    Lesson(20.0, 5.0, 6.0, 0.0),
    Lesson(25.0, 10.0, 6.0, 10.0),
    Lesson(35.0, 15.0, 6.0, 10.0),
    Lesson(55.0, 30.0, 6.0, 0.0),
)


@dataclass
class Curriculum:
    """State of the curriculum: current lesson and the returns seen in it."""

    lessons: list[Lesson]
    lesson: int = 1
    min_lesson_length: int = 50
    window: int = 50
    returns: list[float] = field(default_factory=list)  #: completed-episode returns in this lesson

    @property
    def current(self) -> Lesson:
        return self.lessons[self.lesson]

    @property
    def is_last(self) -> bool:
        return self.lesson >= len(self.lessons) - 1

    def score(self) -> float | None:
        """Mean return of the last `window` episodes in this lesson (None before any)."""
        if not self.returns:
            return None
        recent = self.returns[-self.window:]
        return sum(recent) / len(recent)

    def update(self, episode_returns: list[float]) -> bool:
        """Record completed episodes' returns; advance one lesson if the pass mark is met. True if advanced."""
        self.returns.extend(float(r) for r in episode_returns)
        if self.is_last or len(self.returns) < max(self.min_lesson_length, 1):
            return False
        s = self.score()
        if s is not None and s > self.current.threshold:
            self.lesson += 1
            self.returns = []
            return True
        return False

    def state(self) -> dict:
        return {"lesson": self.lesson, "returns": list(self.returns)}

    def load_state(self, st: dict) -> None:
        self.lesson = int(st["lesson"])
        self.returns = [float(x) for x in st["returns"]]
