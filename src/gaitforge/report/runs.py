"""A run directory read once for reporting: tables, derived figures, and the bodies worth showing.

Everything here reads files only (``run.store`` format); nothing renders.  A directory
that is missing, foreign or corrupt raises ``cli.UserError`` with one line saying why.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..body.genome import Genome, GenomeError
from ..errors import UserError
from ..run.config import ConfigError, RunConfig
from ..run.store import RunDir, RunDirError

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


@dataclass
class Body:
    """A body to show: its genome and where it came from."""

    genome: Genome
    title: str
    generation: int | None = None
    fitness: float | None = None
    ident: int | None = None


class RunData:
    """One run directory's tables, parsed and checked."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            self.dir = RunDir.open(self.path)
            self.meta = self.dir.meta()
            self.cfg = RunConfig.from_dict(self.dir.config())
            self.metrics = self.dir.metrics()
            # a collected run may keep no population (gaitforge collect): what needs it says so (generation_best)
            self.has_population = self.dir.has_population
            self.population = self.dir.population() if self.has_population else []
            self.history = self.dir.best_history()
            self.drawn = self.dir.drawn()  # the bodies drawn beside the population (drawn_bodies)
            self.lessons = sorted(self.dir.lessons(), key=lambda x: (int(x["step"]), int(x["lesson"])))
            for rec in self.population + self.history:
                rec["_genome"] = Genome.from_dict(rec["genome"])
                rec["generation"] = int(rec["generation"])
                rec["fitness"] = float(rec["fitness"])
        except RunDirError as e:
            raise UserError(str(e)) from None
        except (ConfigError, GenomeError) as e:
            raise UserError(f"{self.path}: {e}") from None
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, UnicodeDecodeError, OSError) as e:
            raise UserError(f"{self.path} is not a readable gaitforge run ({type(e).__name__}: {e})") from None
        self.name = self.path.resolve().name
        self.slug = re.sub(r"[^A-Za-z0-9_.-]+", "_", self.name).strip("._") or "run"
        self._best = self._read_best()  # fail now, before anything is written, if it is corrupt

    # ------------------------------------------------------------------ facts
    @property
    def preset(self) -> str:
        return str(self.meta.get("preset") or "custom")

    @property
    def status(self) -> str:
        return str(self.meta.get("status", "unknown"))

    @property
    def steps(self) -> int:
        return int(self.metrics[-1]["steps"]) if self.metrics else 0

    @property
    def generations(self) -> list[int]:
        """Generations with a metrics row, in order."""
        return [int(r["generation"]) for r in self.metrics]

    @property
    def final_lesson(self) -> int:
        """The lesson the run ended in (it may have advanced after its last generation)."""
        if self.lessons:
            return int(self.lessons[-1]["lesson"])
        if self.metrics:
            return int(self.metrics[-1]["lesson"])
        return int(self.cfg.curriculum.start_lesson)

    def best_genome(self) -> Body | None:
        """best/genome.json: the last generation's champion (best/champion.json) or fittest body; else the last
        history record."""
        b = self._best
        return None if b is None else Body(b.genome, b.title, b.generation, b.fitness, b.ident)

    def _read_best(self) -> Body | None:
        last = self.history[-1] if self.history else None
        p = self.path / "best" / "genome.json"
        if p.is_file():
            try:
                g = Genome.load(p)
            except GenomeError as e:
                raise UserError(f"{p}: {e}") from None
            if last is not None and last["_genome"] == g:
                return Body(g, "best, end of run", last["generation"], last["fitness"], last.get("id"))
            if (self.path / "best" / "champion.json").is_file():  # picked by deterministic episodes (run/trainer.py)
                return Body(g, "champion, end of run", last["generation"] if last else None)
            return Body(g, "best, end of run", last["generation"] if last else None)
        if last is not None:
            return Body(last["_genome"], "best, end of run", last["generation"], last["fitness"], last.get("id"))
        return None

    def generation_best(self, generation: int) -> Body:
        """The fittest body of one generation (best/history.jsonl, else population.jsonl)."""
        for rec in self.history:
            if rec["generation"] == generation:
                return Body(rec["_genome"], f"best of generation {generation}", generation, rec["fitness"], rec.get("id"))
        pop = [r for r in self.population if r["generation"] == generation]
        if pop:
            rec = max(pop, key=lambda r: r["fitness"])
            return Body(rec["_genome"], f"best of generation {generation}", generation, rec["fitness"], rec.get("id"))
        gens = sorted({r["generation"] for r in self.history} | {r["generation"] for r in self.population})
        span = f"{gens[0]}..{gens[-1]}" if gens else "none yet"
        if not self.has_population:
            raise UserError(f"{self.path} has no generation {generation} in best/history.jsonl (generations: {span}) "
                            "and keeps no population (population.jsonl) to find it in")
        raise UserError(f"{self.path} has no generation {generation} (generations: {span})")

    def first_generation(self) -> list[Body]:
        """The first generation's individuals (the sample mutations of the default body)."""
        if not self.population:
            return []
        g0 = min(r["generation"] for r in self.population)
        return [Body(r["_genome"], f"individual {r.get('id')}", g0, r["fitness"], r.get("id"))
                for r in self.population if r["generation"] == g0]

    def milestones(self, n: int = 4) -> list[Body]:
        """The best body of `n` evenly spaced generations before the last (the last is ``best_genome``)."""
        gens = sorted({r["generation"] for r in self.history})
        if len(gens) <= 1:
            return []
        earlier = gens[:-1]
        idx = np.unique(np.linspace(0, len(earlier) - 1, min(n, len(earlier))).round().astype(int))
        return [self.generation_best(earlier[i]) for i in idx]

    def policy_files(self, generation: int | None = None) -> tuple[Path, Path | None, str]:
        """(policy.zip, vecnormalize.pkl or None, which): a checkpoint's policy for `generation` if kept, else the final one."""
        if generation is not None:
            d = self.dir.checkpoint_dir(generation)
            if (d / "policy.zip").is_file():
                vn = d / "vecnormalize.pkl"
                return d / "policy.zip", vn if vn.is_file() else None, f"policy of generation {generation}'s checkpoint"
        z = self.path / "best" / "policy.zip"
        if not z.is_file():
            if self.dir.collected or self.status == "finished":
                raise UserError(f"{self.path} keeps no policy (best/policy.zip), so no trained policy to replay; "
                                f"retrain it with gaitforge train --config {self.path}/config.yaml --out DIR")
            raise UserError(f"{self.path} has no trained policy yet (no best/policy.zip)")
        vn = self.path / "best" / "vecnormalize.pkl"
        return z, vn if vn.is_file() else None, "final policy"

    def load_policy(self, generation: int | None = None):
        """A deterministic ``act(obs) -> action`` and a phrase naming which policy it is."""
        from ..learn.ppo import load_policy

        z, vn, which = self.policy_files(generation)
        try:
            return load_policy(z, vn), which
        except Exception as e:  # a truncated zip, a foreign pickle: one line, not a traceback
            raise UserError(f"cannot load the policy {z}: {type(e).__name__}: {e}") from None

    # ------------------------------------------------------------------ tables
    def lesson_rows(self) -> list[LessonRow]:
        """Steps spent in each lesson from the start lesson on (seed Table 2's rows)."""
        lessons = self.cfg.lesson_list()
        entered: dict[int, int] = {}
        for x in self.lessons:
            entered.setdefault(int(x["lesson"]), int(x["step"]))
        start = int(self.cfg.curriculum.start_lesson)
        rows = []
        for i in range(start, len(lessons)):
            les = lessons[i]
            e = entered.get(i)
            nxt = entered.get(i + 1)
            steps = nxt - e if (e is not None and nxt is not None) else None
            so_far = self.steps - e if (e is not None and nxt is None) else None
            rows.append(LessonRow(i, les.distance, les.angle, les.radius, les.threshold, e, steps, so_far,
                                  i == len(lessons) - 1))
        return rows

    def seed_column(self) -> list[int | None] | None:
        return SEED_TABLE2.get(self.preset)

    def summary(self) -> dict[str, Any]:
        """Headline numbers for the summary block."""
        m = self.metrics
        last = m[-1] if m else {}
        fit = [r["fitness"] for r in self.population]
        wall = float(last.get("wall_time", 0.0)) if last else 0.0
        cfg = self.cfg
        return {
            "run": self.name,
            "path": str(self.path),
            "preset": self.preset,
            "status": self.status,
            "steps": self.steps,
            "total_steps": cfg.total_steps,
            "generations": len(m),
            "population": cfg.population,
            "torque_multiplier": cfg.body.torque_multiplier,
            "actuation": cfg.body.actuation,
            "mutation": cfg.search.ga.mutate,
            "final_lesson": self.final_lesson,
            "lessons": len(cfg.lesson_list()) - 1,
            "best_fitness": max(fit) if fit else None,
            "last_best_fitness": float(last["fitness_max"]) if last else None,
            "last_mean_fitness": float(last["fitness_mean"]) if last else None,
            "goal_rate": float(last["goal_rate"]) if last else None,
            "fall_rate": float(last["fall_rate"]) if last else None,
            "steps_per_s": self.steps / wall if wall > 0 else None,
            "wall_time": wall,
            "created": self.meta.get("created"),
        }
