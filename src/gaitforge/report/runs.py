"""The report's tables of a run (``run.store.RunData``): steps per lesson beside the seed's Table 2, and the summary.

Everything here reads the run's parsed files only; nothing renders.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..run.store import RunData

#: Seed report, Table 2: steps spent in lessons 1-5 (None: not reached), by the preset that reproduces it.
SEED_TABLE2: dict[str, list[int | None]] = {
    "seed-model1": [35_000, 180_000, 160_000, 725_000, None],
    "seed-model2": [55_000, 150_000, 90_000, 450_000, 705_000],
    "seed-model3": [35_000, 80_000, 40_000, 380_000, 415_000],
    "seed-model4": [55_000, 100_000, 140_000, 760_000, None],
}
SEED_MODEL_TITLE = {
    "seed-model1": "seed model 1 (T = 125, mutation)",
    "seed-model2": "seed model 2 (T = 250, mutation)",
    "seed-model3": "seed model 3 (T = 500, mutation)",
    "seed-model4": "seed model 4 (T = 500, no mutation)",
}


@dataclass
class LessonRow:
    """Steps a run spent in one lesson."""

    lesson: int
    distance: float
    angle: float
    radius: float
    threshold: float
    entered_step: int | None  #: None: never entered
    steps: int | None  #: steps from entering it to entering the next (None if it never moved on)
    so_far: int | None  #: for the lesson the run ended in: steps spent in it by the end
    is_last: bool

    def cell(self) -> str:
        """Text for the lesson table: '35,000', 'not reached', or '≥ 12,000 (run ended in it)'."""
        if self.entered_step is None:
            return "not reached"
        if self.steps is not None:
            return f"{self.steps:,}"
        tail = "final lesson" if self.is_last else "not passed"
        return f"≥ {self.so_far or 0:,} ({tail})"


def lesson_rows(run: RunData) -> list[LessonRow]:
    """Steps spent in each lesson from the start lesson on (seed Table 2's rows)."""
    lessons = run.cfg.lesson_list()
    entered: dict[int, int] = {}
    for x in run.lessons:
        entered.setdefault(int(x["lesson"]), int(x["step"]))
    start = int(run.cfg.curriculum.start_lesson)
    rows = []
    for i in range(start, len(lessons)):
        les = lessons[i]
        e = entered.get(i)
        nxt = entered.get(i + 1)
        steps = nxt - e if (e is not None and nxt is not None) else None
        so_far = run.steps - e if (e is not None and nxt is None) else None
        rows.append(LessonRow(i, les.distance, les.angle, les.radius, les.threshold, e, steps, so_far,
                              i == len(lessons) - 1))
    return rows


def seed_column(run: RunData) -> list[int | None] | None:
    """The seed's Table 2 column for a run whose preset reproduces one of its models; None otherwise."""
    return SEED_TABLE2.get(run.preset)


def summary(run: RunData) -> dict[str, Any]:
    """Headline numbers for the summary block."""
    m = run.metrics
    last = m[-1] if m else {}
    fit = [r["fitness"] for r in run.population]
    wall = float(last.get("wall_time", 0.0)) if last else 0.0
    cfg = run.cfg
    return {
        "run": run.name,
        "path": str(run.path),
        "preset": run.preset,
        "status": run.status,
        "steps": run.steps,
        "total_steps": cfg.total_steps,
        "generations": len(m),
        "population": cfg.population,
        "torque_multiplier": cfg.body.torque_multiplier,
        "actuation": cfg.body.actuation,
        "mutation": cfg.search.ga.mutate,
        "final_lesson": run.final_lesson,
        "lessons": len(cfg.lesson_list()) - 1,
        "best_fitness": max(fit) if fit else None,
        "last_best_fitness": float(last["fitness_max"]) if last else None,
        "last_mean_fitness": float(last["fitness_mean"]) if last else None,
        "goal_rate": float(last["goal_rate"]) if last else None,
        "fall_rate": float(last["fall_rate"]) if last else None,
        "steps_per_s": run.steps / wall if wall > 0 else None,
        "wall_time": wall,
        "created": run.meta.get("created"),
    }
