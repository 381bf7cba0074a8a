"""The co-evolution loop: one shared PPO policy trains P bodies a round at a time; the search breeds between rounds.

Per generation g:
1. the search's population (P genomes; ``search.algorithm``: the GA or CMA-ES) is built into the
   batched sim and every env resets;
2. PPO collects ``round_steps / P`` steps in each env and updates once;
3. each individual's fitness = return of its last completed episode in the round (of the
   episode in progress if none completed; with the default 500-step time limit and
   500 steps per individual every individual completes at least one);
4. the curriculum sees every completed episode's return and may advance a lesson;
5. the search breeds generation g+1; metrics and population records are appended; then a
   checkpoint is written and committed atomically (see ``run.store``).
"""

from __future__ import annotations

import gc
import json
import os
import pickle
import random
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ..body.genome import Genome
from ..evolve import search
from ..learn.normalise import make_vec_normalize
from ..learn.ppo import Learner
from ..sim.episodes import play
from ..sim.vec_env import EpisodeRecord, PopulationVecEnv, RoundStats
from ..task.curriculum import Curriculum
from ..world.scene import export_mjcf
from .config import RunConfig
from .body_search import (Individual, draw_bodies, individuals, replayed, restore_search, start_genome,
                          start_search)
from .store import RunDir, RunDirError, atomic_write

STATE_VERSION = 1


@dataclass
class RoundResult:
    """One generation's round as the record and checkpoint steps take it."""

    generation: int
    population: list[Individual]
    stats: RoundStats  #: what each body did in the round
    episodes: list[EpisodeRecord]  #: every episode completed in the round
    fitness: np.ndarray  #: (P,) each body's fitness
    lesson: int  #: the lesson the round was played in
    advanced: bool  #: the curriculum moved on after it
    seconds: float = 0.0  #: wall time of the round, its scoring and breeding
    exam: float | None = None  #: the share of arrivals of the exam taken after the round (None: none taken)

    def share(self, what: str) -> float:
        """The share of the round's episodes with flag ``what`` ('reached', 'fell', 'unstable'); 0 if none."""
        n = len(self.episodes)
        return sum(getattr(e, what) for e in self.episodes) / n if n else 0.0

    @property
    def best(self) -> int:
        """Index of the fittest body."""
        return int(np.argmax(self.fitness))


class Trainer:
    """Owns the loop; body, task, sim, search and curriculum know nothing of each other or of it."""

    def __init__(self, cfg: RunConfig, run: RunDir):
        self.cfg = cfg
        self.run = run
        c = cfg.curriculum
        self.curriculum = Curriculum(cfg.lesson_list(), c.start_lesson, c.min_lesson_length, c.window, c.metric)
        self.plan = cfg.body.body_plan()
        self.center = start_genome(cfg.start_body, self.plan)  # None: the plan's default body
        self.search = start_search(cfg.search, cfg.population, cfg.seed, self.plan, self.center)
        self.steps = 0
        self.wall_time = 0.0
        self._best_exported = None  # the genome whose MJCF best/body.xml holds
        self._warned_unstable = False
        self._replay: list = []  # last round's worst fresh drawn bodies, drawn again this round (drawn_bodies.replay)
        genomes = self._bodies(individuals(self.search, self.plan))
        self.venv = PopulationVecEnv(genomes, cfg.body_config(), cfg.task_config(self.curriculum.lesson),
                                     nthread=cfg.nthread, seed=cfg.seed, world=cfg.world_model(), arena=cfg.arena(),
                                     push=cfg.push)
        self.env = make_vec_normalize(self.venv, cfg.ppo, cfg.ppo.gamma)
        self.learner = Learner(self.env, cfg.ppo, cfg.steps_per_individual, cfg.seed, tb_dir=run.path / "tb",
                               total_steps=cfg.total_steps, genome=cfg.genome_columns(),
                               mirror=cfg.mirror() if cfg.ppo.mirror_coef else None)
        self.lessons = run.lessons()
        if not self.lessons:
            self.lessons = [{"lesson": self.curriculum.lesson, "step": 0, "generation": 0, "goal_rate": None}]
            run.write_lessons(self.lessons)

    # ------------------------------------------------------------------ resume
    def restore(self) -> int:
        """Load the newest checkpoint (if any); cut the tables back to it.  Returns its generation or -1."""
        found = self.run.latest_checkpoint()
        if found is None:
            self.run.truncate_to(-1)
            return -1
        gen, path = found
        st = self.run.checkpoint_state(path)
        if not isinstance(st, dict) or st.get("version") != STATE_VERSION:
            v = st.get("version") if isinstance(st, dict) else type(st).__name__
            raise RunDirError(f"checkpoint {path} has state version {v!r}")
        try:
            self.learner.load(path / "policy.zip", path / "vecnormalize.pkl")
        except Exception as e:
            raise RunDirError(f"checkpoint {path} is unreadable: policy.zip / vecnormalize.pkl: "
                              f"{type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}") from None
        try:  # runs of before the search had a name saved the GA's state as "ga"
            self.search = restore_search(self.cfg.search, self.cfg.population, st.get("search", st.get("ga")),
                                         self.plan, self.center)
        except (ValueError, KeyError, TypeError) as e:
            raise RunDirError(f"checkpoint {path}: the search state does not fit the config: {e}") from None
        self.curriculum.load_state(st["curriculum"])
        self.steps, self.wall_time = int(st["steps"]), float(st["wall_time"])
        random.setstate(st["random"]["python"])
        np.random.set_state(st["random"]["numpy"])
        torch.set_rng_state(st["random"]["torch"])
        self.venv.set_rng_states(st["random"]["envs"])
        self._replay = [Genome.from_dict(d) for d in st.get("replay", [])]  # none saved before replays
        self.run.truncate_to(gen)
        self.lessons = self.run.lessons()
        return gen

    def _save_checkpoint(self, gen: int) -> Path:
        """Write and commit generation gen's checkpoint; returns its directory."""
        d = self.run.checkpoint_dir(gen)
        d.mkdir(parents=True, exist_ok=True)
        self.learner.save(d / "policy.zip", d / "vecnormalize.pkl")
        st = {
            "version": STATE_VERSION, "search": search.save(self.search), "curriculum": self.curriculum.state(),
            "steps": self.steps, "wall_time": self.wall_time,
            "random": {"python": random.getstate(), "numpy": np.random.get_state(),
                       "torch": torch.get_rng_state(),
                       "envs": self.venv.rng_states()},
            "replay": [g.to_dict() for g in self._replay],
        }
        tmp = d / "state.pkl.tmp"
        with open(tmp, "wb") as f:
            pickle.dump(st, f)
        tmp.replace(d / "state.pkl")
        self.run.commit_checkpoint(gen)
        return d

    def _save_best(self, best_genome, cfg_body, checkpoint: Path) -> None:
        """best/: the genome, its MJCF (re-exported only when the genome changed: ~25 ms) and the
        policy files of the checkpoint just written (hard links, else copies: no second serialisation)."""
        b = self.run.path / "best"
        best_genome.save(b / "genome.json")
        if best_genome != self._best_exported or not (b / "body.xml").exists():
            export_mjcf(best_genome, b / "body.xml", cfg_body)
            self._best_exported = best_genome
        for name in ("policy.zip", "vecnormalize.pkl"):
            tmp = b / f"{name}.tmp"
            tmp.unlink(missing_ok=True)
            try:
                os.link(checkpoint / name, tmp)
            except OSError:
                shutil.copyfile(checkpoint / name, tmp)
            tmp.replace(b / name)

    # ------------------------------------------------------------------ loop
    def train(self, progress: bool = True) -> dict[str, Any]:
        """Rounds until total_steps: play, score and breed, record, checkpoint when due; then mark the run finished."""
        cfg = self.cfg
        bar = self._progress_bar() if progress else None
        last_best = None
        # What exists now (torch, SB3, the models) stays out of the garbage collector's passes; no collection
        # first (docs/DECISIONS.md).
        gc.freeze()
        try:
            while self.steps < cfg.total_steps:
                t0 = time.perf_counter()
                pop = individuals(self.search, self.plan)
                result = self._score(pop, self._play_round(pop))
                result.seconds = time.perf_counter() - t0
                self.wall_time += result.seconds
                row = self._record(result, bar)
                last_best = result.population[result.best].genome
                self._checkpoint_if_due(result)
                if bar:
                    bar.update(cfg.round_steps)
                    bar.set_postfix_str(f"gen {result.generation} lesson {result.lesson} best {row['fitness_max']:.1f} "
                                        f"goal {row['goal_rate']:.2f} {row['steps_per_s']:.0f} steps/s")
        finally:
            gc.unfreeze()
            if bar:
                bar.close()
        meta = self.run.meta()
        meta.update(status="finished", finished_at=time.strftime("%Y-%m-%dT%H:%M:%S"), steps=self.steps)
        self.run.write_meta(meta)
        return {"steps": self.steps, "generations": self.search.generation, "lesson": self.curriculum.lesson,
                "wall_time": self.wall_time, "best": last_best}

    def _progress_bar(self):
        from tqdm import tqdm
        return tqdm(total=self.cfg.total_steps, initial=self.steps, unit="step", unit_scale=True,
                    dynamic_ncols=True, desc="train", smoothing=0.3)

    def _bodies(self, pop: list[Individual]) -> list:
        """The genomes of a generation's round: the population's, then the generation's drawn bodies."""
        genomes = [i.genome for i in pop]
        fresh = draw_bodies(self.cfg.drawn_bodies, self.plan, genomes, self.cfg.seed, self.search.generation,
                            self.cfg.generations)
        return genomes + self._replay + fresh[:len(fresh) - len(self._replay)]

    def _play_round(self, pop: list[Individual]) -> RoundStats:
        """The round's bodies in the sim at the current lesson; PPO collects a round and updates once."""
        self.venv.set_task(self.cfg.task_config(self.curriculum.lesson))
        self.venv.set_bodies(self._bodies(pop))
        self.learner.restart_episodes(self.env.reset())
        self.learner.learn_round()  # SB3 records its train/ scalars in the shared logger
        return self.venv.stats

    def _score(self, pop: list[Individual], stats: RoundStats) -> RoundResult:
        """Fitness of each body; the curriculum sees the episodes; the search breeds the next generation."""
        gen = self.search.generation
        fitness = stats.fitness(self.cfg.fitness)[:len(pop)]  # the drawn bodies' are not the search's
        episodes = stats.episodes()
        lesson = self.curriculum.lesson
        # the lessons' pass mark: every body's episodes (drawn_bodies.curriculum), or the judged population's
        c, exam = self.cfg.curriculum, None
        judged_k = c.judged(fitness)
        judged = episodes if self.cfg.drawn_bodies.curriculum else [e for k in judged_k for e in stats.completed[k]]
        advanced = self.curriculum.update([e.ret for e in judged], [e.reached for e in judged])
        if not advanced and c.exam_episodes > 0 and gen % c.exam_every == 0 and self.curriculum.exam_due(c.exam_from):
            exam = self._exam([pop[k] for k in judged_k], gen)
            advanced = self.curriculum.pass_exam(exam)
        be = self.venv.backend
        speed = stats.speed(be.control_dt, be.task.max_episode_steps,
                            np.array([be.goal_progress(i) for i in range(len(stats.completed))]))[:len(pop)]
        if self.cfg.drawn_bodies.replay:  # the next round's replays: this round's worst fresh draws
            first = len(pop) + len(self._replay)
            self._replay = replayed(self.cfg.drawn_bodies, self.venv.backend.genomes[first:], stats.completed[first:])
        self.search.tell(fitness, speed=speed)
        self.steps += self.cfg.round_steps
        return RoundResult(gen, pop, stats, episodes, fitness, lesson, advanced, exam=exam)

    def _exam(self, pop: list[Individual], gen: int) -> float:
        """The share of ``curriculum.exam_episodes`` deterministic episodes of the current policy that arrive: the
        judged bodies (``curriculum.judged_share``) in turn, on fresh goals of the current lesson (seeded by the
        run's seed and the generation, so a resumed run takes the same exam), in a simulation of their own; nothing
        of training's state is touched."""
        from ..learn.policy import deterministic_actions

        n = self.cfg.curriculum.exam_episodes
        genomes = [pop[k % len(pop)].genome for k in range(n)]
        seed = int(np.random.SeedSequence([self.cfg.seed, gen, 0x6578616D]).generate_state(1)[0])  # 'exam'
        act = deterministic_actions(self.learner.model.policy, self.env)
        arrived, _ = deterministic_episodes(self.cfg, self.cfg.task_config(self.curriculum.lesson), genomes, act, seed)
        return float(arrived.mean())

    def _champion(self, r: RoundResult) -> tuple[Individual, dict[str, Any]]:
        """The final generation's champion under the final policy (``pick_champion``) and its record."""
        from ..learn.policy import deterministic_actions

        act = deterministic_actions(self.learner.model.policy, self.env)
        k, doc = pick_champion(self.cfg, act, [i.genome for i in r.population], [i.id for i in r.population],
                               [float(f) for f in r.fitness], r.lesson, r.generation)
        return r.population[k], doc

    def _record(self, r: RoundResult, bar) -> dict[str, Any]:
        """Append the generation's metrics row and population records, lessons and TensorBoard scalars; the row."""
        cfg = self.cfg
        unstable = r.share("unstable")
        if unstable >= 0.5 and not self._warned_unstable:
            self._warned_unstable = True
            self._say(f"warning: in generation {r.generation} the physics diverged in {unstable:.0%} of the episodes "
                      f"(such an episode ends there); the bodies may be too strong for the physics "
                      f"(body.torque_multiplier={cfg.body.torque_multiplier:g})", bar, sys.stderr)
        fitness, n_ep, goal_rate = r.fitness, len(r.episodes), r.share("reached")
        records = [{
            "generation": r.generation, "id": ind.id, "parents": list(ind.parents), "genome": ind.genome.to_dict(),
            "fitness": float(fitness[k]), "elite": ind.elite, "episodes": len(r.stats.completed[k]),
            "reached_goal": sum(e.reached for e in r.stats.completed[k]),
        } for k, ind in enumerate(r.population)]
        n_pop = len(r.population)
        drawn = [{"generation": r.generation, "genome": g.to_dict(), "episodes": len(eps),
                  "reached_goal": sum(e.reached for e in eps),
                  "mean_return": float(np.mean([e.ret for e in eps])) if eps else None}
                 for g, eps in zip(self.venv.backend.genomes[n_pop:], r.stats.completed[n_pop:])]
        les = self.curriculum.lessons[r.lesson]
        row = {
            "generation": r.generation, "steps": self.steps, "lesson": r.lesson,
            "goal_distance": les.distance, "max_goal_angle": les.angle,
            "fitness_mean": float(fitness.mean()), "fitness_max": float(fitness.max()),
            "fitness_min": float(fitness.min()), "episodes": n_ep, "goal_rate": goal_rate,
            "fall_rate": r.share("fell"),
            "episode_length_mean": float(np.mean([e.length for e in r.episodes])) if n_ep else 0.0,
            "episode_return_mean": float(np.mean([e.ret for e in r.episodes])) if n_ep else 0.0,
            "steps_per_s": cfg.round_steps / r.seconds, "wall_time": self.wall_time,
        }
        best = r.population[r.best]
        self.run.append_generation(row, records, {"generation": r.generation, "id": best.id,
                                                  "genome": best.genome.to_dict(), "fitness": float(fitness[r.best])},
                                  drawn)
        if r.exam is not None and not r.advanced:
            self._say(f"generation {r.generation}: exam of lesson {r.lesson}, {r.exam:.0%} arrived (not passed)",
                      bar, sys.stdout)
        if r.advanced:
            entry = {"lesson": self.curriculum.lesson, "step": self.steps, "generation": r.generation + 1,
                     "goal_rate": goal_rate}
            if r.exam is not None:
                entry["exam"] = r.exam  # passed on the exam's arrivals, not the training episodes'
            self.lessons.append(entry)
            self.run.write_lessons(self.lessons)
            how = f", exam {r.exam:.0%} arrived" if r.exam is not None else ""
            self._say(f"lesson {r.lesson} -> {self.curriculum.lesson} at step {self.steps:,} "
                      f"(generation {r.generation}, goal-reach rate {goal_rate:.2f}{how})", bar, sys.stdout)
        lg = self.learner.logger
        for k in ("fitness_mean", "fitness_max", "goal_rate", "fall_rate", "episode_length_mean",
                  "steps_per_s", "lesson"):
            lg.record(f"gaitforge/{k}", row[k])
        lg.dump(self.steps)
        return row

    def _checkpoint_if_due(self, r: RoundResult) -> None:
        """Every checkpoint_every generations and at the end: the checkpoint, then best/ from it: the fittest body,
        and at the end the champion (``champion_episodes`` > 0), with best/champion.json."""
        last = self.steps >= self.cfg.total_steps
        if last or (r.generation + 1) % self.cfg.checkpoint_every == 0:
            best, doc = r.population[r.best], None
            if last and self.cfg.champion_episodes > 0:
                best, doc = self._champion(r)
            self._save_best(best.genome, self.cfg.body_config(), self._save_checkpoint(r.generation))
            champion = self.run.path / "best" / "champion.json"
            if doc is not None:
                atomic_write(champion, json.dumps(doc, indent=1) + "\n")
            else:
                champion.unlink(missing_ok=True)  # best/ holds a fittest body now (a run extended past its end)

    @staticmethod
    def _say(msg: str, bar, stream) -> None:
        """A line above the progress bar, or on ``stream`` without one."""
        if bar:
            bar.write(msg)
        else:
            print(msg, file=stream)

    def close(self) -> None:
        self.env.close()


def deterministic_episodes(cfg: RunConfig, task, genomes: list, act, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """One deterministic episode per genome (``act``: observations -> mean actions) on fresh goals of ``task`` (a
    TaskConfig), all in one simulation of their own seeded by ``seed`` (``sim.episodes.play``); (arrived (n,) bool,
    return (n,)) of each."""
    from ..sim.backend import make_backend

    sim = make_backend(genomes, cfg.body_config(), task, nthread=cfg.nthread, seed=seed, textures=False,
                       world=cfg.world_model())
    try:
        eps = play(sim, act, batched=True)
    finally:
        sim.close()
    return eps.reached, eps.returns


def pick_champion(cfg: RunConfig, act, genomes: list, ids: list[int], fitness: list[float], lesson: int,
                  generation: int) -> tuple[int, dict[str, Any]]:
    """The body of a generation that the policy ``act`` walks best: ``cfg.champion_episodes`` deterministic episodes
    of each on fresh goals of ``lesson``, in the world as configured (full relief, as ``gaitforge eval``), seeded by
    the run's seed and the generation; the most arrivals, then the highest mean return.  A fitness is one or two
    stochastic episodes, so the fittest may be a lucky one.  Returns its index and best/champion.json's record."""
    k_eps = cfg.champion_episodes
    seed = int(np.random.SeedSequence([cfg.seed, generation, 0x6368616D]).generate_state(1)[0])  # 'cham'
    order = [g for g in genomes for _ in range(k_eps)]
    arrived, returns = deterministic_episodes(cfg, cfg.task_config(lesson).at_full_relief(), order, act, seed)
    arrivals = arrived.reshape(len(genomes), k_eps).sum(axis=1)
    mean_ret = returns.reshape(len(genomes), k_eps).mean(axis=1)
    k = max(range(len(genomes)), key=lambda j: (int(arrivals[j]), float(mean_ret[j]), -j))
    bodies = [{"id": int(i), "fitness": round(f, 6), "arrivals": int(a), "mean_return": round(float(m), 6)}
              for i, f, a, m in zip(ids, fitness, arrivals, mean_ret)]
    return k, {"format": "gaitforge.champion", "version": 1, "generation": int(generation), "lesson": int(lesson),
               "episodes_per_body": k_eps, "champion": int(ids[k]), "bodies": bodies}
