"""The run folders as the page reads them: each a ``Run`` (model, mode, seed, lessons entered) over its
``RunData``, and the seed paper's models."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ...errors import UserError

if TYPE_CHECKING:  # run.config and report.runs import mujoco: imported where used, so `gaitforge` starts fast
    from ...run.store import Body, RunData


MODELS = ("seed-model1", "seed-model2", "seed-model3", "seed-model4")
MODES = ("joint_motor", "limb_torque")
#: Generations at the end of a run whose population the body and fitness summaries average over.
LAST_GENERATIONS = 50
GAIT_FILE = "gait.json"
GAIT_METRICS = ("speed_mps", "yaw_rate_dps", "turns_per_metre", "torso_height_rel", "duty_factor", "touchdown_hz",
                "fall_rate")


@dataclass
class Run:
    """One run directory's data with the facts the page groups and labels it by."""

    data: RunData
    model: str  #: preset
    mode: str  #: body.actuation
    seed: int
    finished: bool
    entered: dict[int, int] = field(default_factory=dict)  #: lesson -> step first entered

    @property
    def name(self) -> str:
        return self.data.name

    @property
    def steps(self) -> int:
        return self.data.steps

    @property
    def total_steps(self) -> int:
        return int(self.data.cfg.total_steps)

    @property
    def torque(self) -> float:
        return float(self.data.cfg.body.torque_multiplier)

    @property
    def mutate(self) -> bool:
        return bool(self.data.cfg.search.ga.mutate)

    def mark(self) -> str:
        """' (unfinished)' for a run still training or stopped early."""
        return "" if self.finished else " (unfinished)"

    def final_body(self) -> Body | None:
        """The last generation's fittest body, from best/history.jsonl."""
        from ...run.store import Body

        h = self.data.history
        if not h:
            return None
        rec = max(h, key=lambda r: r["generation"])
        return Body(rec["_genome"], f"{self.name}: fittest of generation {rec['generation']}", rec["generation"],
                    rec["fitness"], rec.get("id"))

    def gait(self) -> dict | None:
        """The run's gait.json (``gaitforge gait``), or None when it has none; UserError if it is unreadable."""
        import json

        from ...analysis.gait import LABELS

        p = self.data.path / GAIT_FILE
        if not p.is_file():
            return None
        try:
            g = json.loads(p.read_text())
            ok = (g.get("version") == 1 and g.get("label") in LABELS and isinstance(g.get("labels"), dict)
                  and all(isinstance(g["metrics"].get(k), (int, float)) for k in GAIT_METRICS))
        except (OSError, ValueError, AttributeError, TypeError) as e:
            raise UserError(f"{p} is unreadable ({type(e).__name__}: {e})") from None
        if not ok:
            raise UserError(f"{p} is not a gait.json of version 1 with a label and the metrics "
                            f"{', '.join(GAIT_METRICS)}")
        return g

    def last_generations(self) -> list[int]:
        gens = sorted({r["generation"] for r in self.data.population})
        return gens[-LAST_GENERATIONS:]

    def last_fitness(self, column: str = "fitness_mean") -> float | None:
        """Mean of a metrics column over the last LAST_GENERATIONS generations."""
        m = self.data.metrics[-LAST_GENERATIONS:]
        return float(np.mean([r[column] for r in m])) if m else None


def load_runs(path: str | Path) -> list[Run]:
    """Every run folder in `path`, read and checked; UserError (one line) if `path` is not such a folder."""
    from ...run.store import RunData

    p = Path(path)
    if not p.exists():
        raise UserError(f"{p} does not exist")
    if not p.is_dir():
        raise UserError(f"{p} is not a directory")
    if (p / "run.json").is_file():
        raise UserError(f"{p} is a single run; give the folder that holds the run folders "
                        "(e.g. results/seed-reproduction)")
    subs = sorted(d for d in p.iterdir() if d.is_dir() and not d.name.startswith("."))
    if not subs:
        raise UserError(f"{p} holds no run folders (collect them with: gaitforge collect --population --gait RUN... --out DIR)")
    runs = []
    for d in subs:
        if not (d / "run.json").is_file():
            raise UserError(f"{d} is not a gaitforge run (no run.json); {p} must hold only run folders")
        data = RunData(d)  # raises UserError naming what is wrong
        entered: dict[int, int] = {}
        for x in data.lessons:
            entered.setdefault(int(x["lesson"]), int(x["step"]))
        runs.append(Run(data, data.preset, str(data.cfg.body.actuation), int(data.cfg.seed),
                        data.status == "finished", entered))
    return runs


def model_order(runs: list[Run]) -> list[str]:
    others = sorted({r.model for r in runs} - set(MODELS))
    return list(MODELS) + others


def model_title(model: str) -> str:
    from ...report.runs import SEED_MODEL_TITLE

    t = SEED_MODEL_TITLE.get(model)
    return t[len("seed "):] if t else f"preset {model}"


def model_torque(model: str, runs: list[Run]) -> float | None:
    """T of a model: the preset's (seed models), else the runs' if they agree."""
    from ...run.config import PRESETS

    pre = (PRESETS[model].overrides if model in PRESETS else {}).get("body", {}).get("torque_multiplier")
    if pre is not None and model in MODELS:
        return float(pre)
    ts = {r.torque for r in runs if r.model == model}
    return ts.pop() if len(ts) == 1 else None


def seed_entered(model: str, start: int = 1) -> dict[int, int]:
    """The step at which the seed's model entered each lesson it reached (running total of its Table 2).

    Lesson start + j (j >= 1) was entered after the steps of the j lessons before it, whenever the
    seed gives numbers for all of those (SPEC 6 reads Table 2 as steps spent in each lesson: model 3
    entered lesson 5 after 35k + 80k + 40k + 380k = 535k).  By the same reading models 1 and 4,
    with 725k and 760k steps in lesson 4, entered lesson 5 at 1.1 M and 1.055 M steps; their
    'not reached' in the lesson-5 row says they never finished it.  This matches the learning-curve
    overlay of ``gaitforge report``.
    """
    from ...report.runs import SEED_TABLE2

    col = SEED_TABLE2.get(model)
    if col is None:
        return {}
    out = {start: 0}
    for j in range(1, len(col)):
        if any(v is None for v in col[:j]):
            break
        out[start + j] = sum(col[:j])
    return out
