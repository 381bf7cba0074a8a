"""The run directory: the contract between training and everything after it.

Layout (all paths relative to the run directory)::

    run.json              {"format": "gaitforge.run", "version": 1, "status": "running"|"finished",
                           "preset", "created", "finished_at", "numerics": {"mode", "cpu", ...}}
                          (numerics: the kernels' mode and the CPU it was created on, numerics.describe)
    config.yaml           the resolved config (every key, after preset, file and --set)
    metrics.csv           one row per generation, columns METRIC_COLUMNS
    population.jsonl      (a collected run may keep none: ``RunDir.has_population``)
                          one JSON record per individual per generation:
                          {"generation", "id", "parents": [id, id] or [], "genome": {genome JSON},
                           "fitness", "elite": bool, "episodes", "reached_goal": int}
    lessons.json          {"lessons": [{"lesson", "step", "generation", "goal_rate"}, ...]}
                          the step at which each lesson was entered (the start lesson at step 0)
    best/genome.json      the body of the last checkpoint's generation: its fittest, and at the end of training
                          its champion, the body the final policy walks best in ``champion_episodes``
                          deterministic episodes each; and its MJCF (best/body.xml)
    best/champion.json    {"format": "gaitforge.champion", "version", "generation", "lesson", "episodes_per_body",
                           "champion": id, "bodies": [{"id", "fitness", "arrivals", "mean_return"}, ...]}
                          (only when best/genome.json is the champion)
    best/policy.zip       the SB3 PPO policy at the end of the last generation (best/vecnormalize.pkl:
                          its observation-normalisation statistics)
    best/history.jsonl    one record per generation: the generation's fittest {"generation", "id", "genome", "fitness"}
    checkpoint.json       {"generation", "path"}: the newest complete checkpoint (replaced atomically)
    checkpoints/gen_NNNNNN/  policy.zip (policy + optimizer), vecnormalize.pkl, state.pkl (GA, curriculum,
                          counters, random states); only the newest two are kept
    tb/                   TensorBoard scalars
    train.lock            the pid of the process training the run; its exclusive flock (released when
                          that process ends, a kill included) keeps a second ``train`` out

A *collected* run (``gaitforge collect``, ``run/collect.py``: a run's small files copied for committing) has no
checkpoints/ and no tb/, population.jsonl only when asked for, and best/policy.zip without the optimiser's
state; it opens and reads as a run (eval, gait, play, export), and it cannot be resumed (``lock`` refuses).

``RunDir`` writes and reads the files one by one; ``RunData`` is the one reader of a whole run for everything after
training (``gaitforge eval``, ``gait``, ``play``, ``export``, ``report``, ``map`` and ``gym.make``); ``RunFiles`` reads
a run's small files for the study pages, through ``RunDir``.

Appends to metrics.csv / population.jsonl happen before the checkpoint of the same
generation; resuming first cuts both back to the checkpoint's generation, so a kill at
any moment leaves no gap and no duplicate.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

from .. import numerics
from ..body.genome import Genome, GenomeError
from ..errors import UserError

FORMAT = "gaitforge.run"
FORMAT_VERSION = 1
METRIC_COLUMNS = (
    "generation", "steps", "lesson", "goal_distance", "max_goal_angle",
    "fitness_mean", "fitness_max", "fitness_min", "episodes", "goal_rate", "fall_rate",
    "episode_length_mean", "episode_return_mean", "steps_per_s", "wall_time",
)


def champion_body(run_path: str | Path) -> tuple[dict[str, Any], dict[str, Any]] | None:
    """(best/champion.json, its champion's entry of ``bodies``) of a run or collected run folder; None without one."""
    p = Path(run_path) / "best" / "champion.json"
    if not p.is_file():
        return None
    doc = json.loads(p.read_text())
    return doc, next(b for b in doc["bodies"] if b["id"] == doc["champion"])


class RunDirError(Exception):
    """A directory that is not a (readable) gaitforge run."""


def atomic_write(path: Path, text: str) -> None:
    """Replace `path` with `text` all at once: a reader sees the old file or the new one, never half.
    The temporary file beside it is removed if writing fails."""
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with open(tmp, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def read_meta(directory: str | Path, filename: str, fmt: str, version: int, error: type[Exception],
              what: str, required: Mapping[str, type] | None = None) -> dict[str, Any]:
    """The JSON object in ``directory/filename`` (a run's run.json, a sweep's sweep.json), checked: the
    directory is one, the file is a file, it reads as UTF-8 JSON, it is an object whose "format" is `fmt`
    (and whose `required` keys hold values of their types), and its "version" is `version`.  Anything else
    (absent, a folder, binary, invalid UTF-8, not JSON, a list, another format or version) raises `error`
    with one line; `what` names the directory's kind in it ("a gaitforge run")."""
    p = Path(directory)
    if not p.is_dir():
        raise error(f"{p} is not a directory")
    path = p / filename
    if not path.is_file():
        raise error(f"{p} is not {what} ({filename} is not a file)" if path.exists()
                    else f"{p} is not {what} (no {filename})")
    try:
        meta = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
        raise error(f"{path} is unreadable: {e}") from None
    if (not isinstance(meta, dict) or meta.get("format") != fmt
            or not all(isinstance(meta.get(k), t) for k, t in (required or {}).items())):
        raise error(f"{p} is not {what} ({filename} has another format)")
    if meta.get("version") != version:
        raise error(f"{p}: {Path(filename).stem} format version {meta.get('version')!r} is not supported")
    return meta


class RunDir:
    """Reads and writes one run directory; see the module docstring for the layout."""

    def __init__(self, path: str | Path):
        self.path = Path(path)

    # ------------------------------------------------------------------ create / open
    @classmethod
    def create(cls, path: str | Path, config: dict[str, Any], preset: str | None) -> "RunDir":
        p = Path(path)
        if p.exists() and not p.is_dir():
            raise RunDirError(f"{p} exists and is not a directory")
        if p.exists() and any(p.iterdir()):
            raise RunDirError(f"{p} already exists and is not empty (use --resume {p} to continue it)")
        try:
            p.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise RunDirError(f"cannot create the run directory {p}: {e.strerror}") from None
        rd = cls(p)
        rd.lock()
        (p / "best").mkdir()
        (p / "checkpoints").mkdir()
        rd.write_config(config)
        with open(p / "metrics.csv", "w", newline="") as f:
            csv.writer(f).writerow(METRIC_COLUMNS)
        (p / "population.jsonl").touch()
        (p / "best" / "history.jsonl").touch()
        rd.write_meta({"format": FORMAT, "version": FORMAT_VERSION, "status": "running", "preset": preset,
                       "created": time.strftime("%Y-%m-%dT%H:%M:%S"), "numerics": numerics.describe()})
        rd.write_lessons([])
        return rd

    def lock(self) -> None:
        """Hold the run for this process: an exclusive, non-blocking flock on ``train.lock`` (which
        then holds our pid), kept until the process ends, a kill included.  A second process that
        tries to train the run gets RunDirError naming the holder; nothing of the run is touched.  So does a
        collected run (``collected``): resuming it, with no checkpoint, would start over inside it."""
        import fcntl

        if getattr(self, "_lock", None) is not None:
            return
        if self.collected and (self.path / "run.json").is_file():  # (create locks before it makes checkpoints/)
            raise RunDirError(f"{self.path} is a collected run (no checkpoints/): it cannot be resumed; retrain it "
                              f"with gaitforge train --config {self.path}/config.yaml --out DIR")
        try:
            f = open(self.path / "train.lock", "a+")
        except OSError as e:
            raise RunDirError(f"cannot lock {self.path} for training: {e.strerror}") from None
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            holder = f.read().strip()
            f.close()
            who = f" (pid {holder})" if holder.isdigit() else ""
            raise RunDirError(f"{self.path} is being trained by another process{who}; "
                              "let it finish or stop it first") from None
        except OSError:  # a filesystem without locks (some network mounts): train unguarded, as before
            f.close()
            return
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        self._lock = f

    def unlock(self) -> None:
        """Release ``lock`` (the process's end does it too)."""
        f = getattr(self, "_lock", None)
        if f is not None:
            f.close()
            self._lock = None

    @classmethod
    def open(cls, path: str | Path) -> "RunDir":
        """Open an existing run, or raise RunDirError saying why it is not one."""
        p = Path(path)
        read_meta(p, "run.json", FORMAT, FORMAT_VERSION, RunDirError, "a gaitforge run")
        for name in ("config.yaml", "metrics.csv"):  # population.jsonl: a collected run may keep none
            if not (p / name).is_file():
                raise RunDirError(f"{p} is missing {name}")
        return cls(p)

    @property
    def collected(self) -> bool:
        """A collected run (``gaitforge collect``: small files and the final policy, no checkpoints/), not a
        training's own directory."""
        return not (self.path / "checkpoints").is_dir()

    @property
    def has_population(self) -> bool:
        """Whether the run keeps its population table (a collected run may not: ``gaitforge collect --population``)."""
        return (self.path / "population.jsonl").is_file()

    # ------------------------------------------------------------------ meta, config
    def meta(self) -> dict[str, Any]:
        return json.loads((self.path / "run.json").read_text())

    def write_meta(self, meta: dict[str, Any]) -> None:
        atomic_write(self.path / "run.json", json.dumps(meta, indent=2) + "\n")

    def write_config(self, config: dict[str, Any]) -> None:
        atomic_write(self.path / "config.yaml", yaml.safe_dump(config, sort_keys=False))

    def config(self) -> dict[str, Any]:
        try:
            from .config import yaml_load

            cfg = yaml_load((self.path / "config.yaml").read_text())
        except (OSError, UnicodeDecodeError) as e:
            raise RunDirError(f"{self.path}/config.yaml is unreadable: {getattr(e, 'strerror', None) or e}") from None
        except yaml.YAMLError as e:
            raise RunDirError(f"{self.path}/config.yaml is not valid YAML: {e}") from None
        if not isinstance(cfg, dict):
            raise RunDirError(f"{self.path}/config.yaml is not a mapping")
        return cfg

    # ------------------------------------------------------------------ tables
    def append_generation(self, metrics: dict[str, Any], individuals: list[dict[str, Any]],
                          best: dict[str, Any], drawn: list[dict[str, Any]] = ()) -> None:
        """Append one generation's metrics row, population records, drawn bodies' records (drawn.jsonl, only
        when there are any) and best record (fsynced)."""
        for name, recs in (("population.jsonl", individuals), ("drawn.jsonl", drawn)):
            if name == "drawn.jsonl" and not recs:
                continue
            with open(self.path / name, "a") as f:
                for rec in recs:
                    f.write(json.dumps(rec) + "\n")
                f.flush()
                os.fsync(f.fileno())
        with open(self.path / "best" / "history.jsonl", "a") as f:
            f.write(json.dumps(best) + "\n")
            f.flush()
            os.fsync(f.fileno())
        with open(self.path / "metrics.csv", "a", newline="") as f:
            csv.writer(f).writerow([metrics[c] for c in METRIC_COLUMNS])
            f.flush()
            os.fsync(f.fileno())

    def metrics(self) -> list[dict[str, float]]:
        """Rows of metrics.csv as dicts of floats (generation, steps, lesson as ints)."""
        path = self.path / "metrics.csv"
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as e:
            raise RunDirError(f"{path} is unreadable: {getattr(e, 'strerror', None) or e}") from None
        reader = csv.DictReader(io.StringIO(text, newline=""))
        if tuple(reader.fieldnames or ()) != METRIC_COLUMNS:
            got = ",".join(reader.fieldnames or ())
            raise RunDirError(f"{path}: its header is not gaitforge's metric columns (got {got[:80]!r})")
        rows = list(reader)
        if rows and not text.endswith("\n"):
            rows = rows[:-1]  # a last row without its newline: cut short by a kill mid-write
        out = []
        for i, r in enumerate(rows):
            try:
                d = {k: float(v) for k, v in r.items()}
                for k in ("generation", "steps", "lesson", "episodes"):
                    d[k] = int(d[k])
            except (TypeError, ValueError, OverflowError):
                row = ",".join("" if v is None else str(v) for v in r.values())
                raise RunDirError(f"{path}: row {i + 1} is malformed ({row[:80]!r})") from None
            out.append(d)
        return out

    def population(self) -> list[dict[str, Any]]:
        """Every individual's record; RunDirError (one line) when the run keeps no population.jsonl."""
        if not self.has_population:
            raise RunDirError(f"{self.path} keeps no population (population.jsonl): a collected run without it")
        return _read_jsonl(self.path / "population.jsonl")

    def drawn(self) -> list[dict[str, Any]]:
        """The drawn bodies' records (``drawn_bodies``; none in a run without them)."""
        p = self.path / "drawn.jsonl"
        return _read_jsonl(p) if p.exists() else []

    def best_history(self) -> list[dict[str, Any]]:
        p = self.path / "best" / "history.jsonl"
        return _read_jsonl(p) if p.exists() else []

    def lessons(self) -> list[dict[str, Any]]:
        p = self.path / "lessons.json"
        if not p.exists():
            return []
        try:
            d = json.loads(p.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise RunDirError(f"{p} is unreadable: {e}") from None
        lessons = d.get("lessons") if isinstance(d, dict) else None
        if not (isinstance(lessons, list) and all(isinstance(x, dict) and {"lesson", "step"} <= set(x)
                                                  for x in lessons)):
            raise RunDirError(f"{p} is not a lessons table ({{'lessons': [{{'lesson', 'step', ...}}, ...]}})")
        return lessons

    def write_lessons(self, lessons: list[dict[str, Any]]) -> None:
        atomic_write(self.path / "lessons.json", json.dumps({"lessons": lessons}, indent=2) + "\n")

    def truncate_to(self, generation: int) -> None:
        """Drop every record of generations after `generation` (-1 drops all), atomically per file."""
        for name in ("population.jsonl", "drawn.jsonl", "best/history.jsonl"):
            p = self.path / name
            if p.exists():
                keep = [json.dumps(rec) for rec in _read_jsonl(p) if rec["generation"] <= generation]
                atomic_write(p, "".join(line + "\n" for line in keep))
        with open(self.path / "metrics.csv", newline="") as f:
            rows = list(csv.reader(f))
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(rows[0])
        for r in rows[1:]:
            # a row cut short by a kill belongs to the generation in flight: drop it
            if len(r) == len(rows[0]) and int(float(r[0])) <= generation:
                w.writerow(r)
        atomic_write(self.path / "metrics.csv", buf.getvalue())
        self.write_lessons([x for x in self.lessons() if x["generation"] <= generation + 1])

    # ------------------------------------------------------------------ checkpoints
    def checkpoint_dir(self, generation: int) -> Path:
        return self.path / "checkpoints" / f"gen_{generation:06d}"

    def commit_checkpoint(self, generation: int, keep: int = 2) -> None:
        """Point checkpoint.json at a fully written checkpoint dir; prune older ones."""
        d = self.checkpoint_dir(generation)
        atomic_write(self.path / "checkpoint.json",
                      json.dumps({"generation": generation, "path": str(d.relative_to(self.path))}) + "\n")
        dirs = sorted(x for x in (self.path / "checkpoints").iterdir() if x.is_dir())
        for old in dirs[:-keep]:
            if old != d:
                shutil.rmtree(old, ignore_errors=True)

    @staticmethod
    def checkpoint_state(checkpoint: Path) -> Any:
        """The pickled training state (search, curriculum, counters, random states) of a checkpoint directory;
        RunDirError (one line) if it cannot be read."""
        import pickle

        try:
            with open(checkpoint / "state.pkl", "rb") as f:
                return pickle.load(f)
        except Exception as e:  # a damaged pickle raises almost anything (ValueError, KeyError, ...)
            raise RunDirError(f"checkpoint {checkpoint} is unreadable: state.pkl: {type(e).__name__}: {e}") from None

    def latest_checkpoint(self) -> tuple[int, Path] | None:
        p = self.path / "checkpoint.json"
        if not p.exists():
            return None
        try:
            d = json.loads(p.read_text())
            path = self.path / d["path"]
            gen = int(d["generation"])
        except (json.JSONDecodeError, KeyError, TypeError, ValueError):
            raise RunDirError(f"{p} is corrupt") from None
        if not path.is_dir():
            raise RunDirError(f"{p} points at a missing checkpoint {path}")
        return gen, path


#: What ``RunDir.create`` writes before run.json: a folder of only these was cut short while being created.
_CREATE_FILES = {"train.lock", "best", "checkpoints", "config.yaml", ".config.yaml.tmp", "metrics.csv",
                 "population.jsonl", ".run.json.tmp"}


def run_slot(run_dir: Path) -> str:
    """What is where a sweep's run goes: 'empty' (nothing, an empty folder, or a run cut short while
    ``gaitforge train`` created it), 'run' (a gaitforge run) or 'other' (never touched)."""
    if not run_dir.exists():
        return "empty"
    if not run_dir.is_dir():
        return "other"
    if (run_dir / "run.json").is_file():
        try:
            return "run" if json.loads((run_dir / "run.json").read_text()).get("format") == FORMAT else "other"
        except (OSError, ValueError, AttributeError):
            return "other"
    return "empty" if {e.name for e in run_dir.iterdir()} <= _CREATE_FILES else "other"


def last_metrics_row(run_dir: Path) -> dict[str, str] | None:
    """The last complete row of a run's metrics.csv (read from its end: cheap for long runs), or None."""
    p = run_dir / "metrics.csv"
    try:
        with open(p, "rb") as f:
            header = f.readline().decode().strip().split(",")
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - 4096))
            tail = f.read().decode(errors="replace")
    except OSError:
        return None
    lines = tail.split("\n")
    complete = [x.strip() for x in lines[:-1] if x.strip()]  # the piece after the last newline is unfinished
    if not complete:
        return None
    values = complete[-1].split(",")
    if len(values) != len(header) or not values[0].isdigit():  # the header, or a row cut by the 4 kB window
        return None
    return dict(zip(header, values))


_ARM_SEED = re.compile(r"(.+)-s(\d+)")  #: a study's run folder name: its arm, then its seed


def study_arm(name: str) -> str:
    """The study arm of a run folder named ``ARM-sSEED`` (else the whole name)."""
    m = _ARM_SEED.fullmatch(name)
    return m.group(1) if m else name


@dataclass
class RunFiles:
    """A run folder's small files as the study pages read them, through ``RunDir``, without parsing the config
    or the bodies (``RunData`` does that): what a results folder of many runs needs, quickly.  A folder that is
    not a run, or a file of it that is corrupt, raises ``UserError`` with one line saying why."""

    path: Path
    config: dict[str, Any]  #: config.yaml as saved (not migrated)
    meta: dict[str, Any]  #: run.json
    metrics: list[dict[str, float]]  #: ``RunDir.metrics``
    lessons: list[dict[str, Any]]  #: lessons.json's lessons, each with the step it was entered at

    @classmethod
    def read(cls, path: str | Path) -> "RunFiles":
        p = Path(path)
        try:
            d = RunDir.open(p)
            return cls(p, d.config(), d.meta(), d.metrics(), d.lessons())
        except RunDirError as e:
            raise UserError(str(e)) from None
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise UserError(f"{p} is not a readable gaitforge run ({type(e).__name__}: {e})") from None

    @property
    def name(self) -> str:
        return self.path.name

    @property
    def arm(self) -> str:
        """The study arm of a folder named ``ARM-sSEED`` (else the whole name)."""
        return study_arm(self.name)

    @property
    def seed_of_name(self) -> int | None:
        """The seed of a folder named ``ARM-sSEED`` (else None)."""
        m = _ARM_SEED.fullmatch(self.name)
        return int(m.group(2)) if m else None

    @property
    def steps(self) -> int:
        return int(self.metrics[-1]["steps"]) if self.metrics else 0

    @property
    def wall_s(self) -> float:
        return float(self.metrics[-1]["wall_time"]) if self.metrics else 0.0

    @property
    def last_lesson(self) -> int:
        """The last lesson entered (the start lesson where lessons.json lists none)."""
        if self.lessons:
            return max(int(x["lesson"]) for x in self.lessons)
        return int(self.config.get("curriculum", {}).get("start_lesson", 0))

    @property
    def last_lesson_step(self) -> int:
        return next((int(x["step"]) for x in self.lessons if int(x["lesson"]) == self.last_lesson), 0)

    def doc(self, rel: str) -> Any:
        """The JSON file ``rel`` of the folder (an evaluation, map/map.json, best/genome.json); None if absent."""
        f = self.path / rel
        if not f.is_file():
            return None
        try:
            return json.loads(f.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise UserError(f"{f} is unreadable: {e}") from None

    def records(self, rel: str) -> list[dict[str, Any]]:
        """The JSONL file ``rel`` of the folder (map/archive.jsonl), [] if absent."""
        f = self.path / rel
        if not f.is_file():
            return []
        try:
            return _read_jsonl(f)
        except RunDirError as e:
            raise UserError(str(e)) from None


@dataclass
class Body:
    """A body of the run: its genome and where it came from."""

    genome: Genome
    title: str
    generation: int | None = None
    fitness: float | None = None
    ident: int | None = None


class RunData:
    """One run directory (or collected run) read for everything after training: its config, tables, bodies and
    final policy, parsed and checked.  A directory that is missing, foreign or corrupt raises ``UserError`` with one
    line saying why."""

    def __init__(self, path: str | Path):
        from .config import ConfigError, RunConfig  # (torch and MuJoCo: only for a reader)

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
        from ..learn.policy import load_policy

        z, vn, which = self.policy_files(generation)
        try:
            return load_policy(z, vn), which
        except Exception as e:  # a truncated zip, a foreign pickle: one line, not a traceback
            raise UserError(f"cannot load the policy {z}: {type(e).__name__}: {e}") from None


def _read_jsonl(path: Path) -> list[dict[str, Any]]:
    """Records of a JSONL file.  A last line without its newline that does not parse is a write
    cut short by a kill (the generation in flight) and is skipped; any other bad line is an error."""
    text = path.read_text()
    lines = text.splitlines()
    out = []
    for i, line in enumerate(lines):
        if line.strip():
            try:
                out.append(json.loads(line))
            except json.JSONDecodeError:
                if i == len(lines) - 1 and not text.endswith("\n"):
                    break
                raise RunDirError(f"{path} line {i + 1} is not JSON") from None
    return out
