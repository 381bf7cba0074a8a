"""The sweep directory: ordinary run directories side by side, and the sweep's own files.

Layout::

    sweep.json        {"format": "gaitforge.sweep", "version": 1, "source": the sweep file,
                       "spec": the checked sweep spec (``SweepSpec.to_dict``),
                       "runs": [{"name", "setting", "seed"}, ...] in run order}
    runs.csv          one row per run: name, setting, seed, status, steps, total_steps, generations,
                      lesson, fitness_max, attempts (rewritten as runs progress)
    runs.md           the same table for a person
    train.lock        the driver's pid; its flock (``RunDir.lock``) keeps a second driver out of the sweep
    <run name>/       an ordinary run directory (``gaitforge train``; ``run.store``)
    .logs/<run>.log   every attempt's ``gaitforge train`` output, each after a ``=== attempt`` line
    summary.md, summary.json, curves-<setting>.png   ``gaitforge sweep-report``

Only files and hidden folders sit beside the runs, so ``gaitforge results`` and ``gaitforge collect
DIR/*/`` read a sweep directory as a folder of runs.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

from ..errors import UserError
from ..run.store import atomic_write, read_meta, run_slot

FORMAT = "gaitforge.sweep"
FORMAT_VERSION = 1
STATUS_COLUMNS = ("name", "setting", "seed", "status", "steps", "total_steps", "generations", "lesson",
                  "fitness_max", "attempts")
ATTEMPT_MARK = "=== attempt"


class SweepDir:
    """One sweep directory; see the module docstring."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self._lock = None

    @classmethod
    def check_new_or_ours(cls, path: str | Path, run_names: list[str]) -> None:
        """UserError unless `path` is absent, empty, a sweep, or a folder of nothing but runs of this
        sweep (as runs trained one by one leave them, before a sweep adopts them): a file, or a folder of
        anything else, is never written into."""
        p = Path(path)
        if p.exists() and not p.is_dir():
            raise UserError(f"{p} exists and is not a directory")
        if not p.exists():
            return
        if is_sweep(p):
            cls.open(p)
            return
        entries = [e for e in p.iterdir() if not e.name.startswith(".")]
        if not all(e.is_dir() and e.name in run_names for e in entries):
            raise UserError(f"{p} is not a sweep directory (no sweep.json) and holds other things: "
                            "give a new or empty --out")
        for e in entries:  # only this sweep's run names: adopted if they are runs (configs are checked later)
            if run_slot(e) == "other":
                raise UserError(f"{e} is not a gaitforge run; a sweep puts its runs there: move it away")

    @classmethod
    def open(cls, path: str | Path) -> "SweepDir":
        """An existing sweep directory, or UserError (one line) saying why `path` is not one."""
        p = Path(path)
        read_meta(p, "sweep.json", FORMAT, FORMAT_VERSION, UserError, "a sweep directory", {"spec": dict})
        return cls(p)

    def meta(self) -> dict[str, Any]:
        return json.loads((self.path / "sweep.json").read_text())

    def write_meta(self, source: str | None, spec: dict[str, Any], runs: list[dict[str, Any]]) -> None:
        self.path.mkdir(parents=True, exist_ok=True)
        atomic_write(self.path / "sweep.json", json.dumps(
            {"format": FORMAT, "version": FORMAT_VERSION, "source": source, "spec": spec, "runs": runs},
            indent=2) + "\n")

    def lock(self) -> None:
        """Hold the sweep for this driver: ``RunDir.lock``'s flock on DIR/train.lock (released when the
        process ends, a kill included); a second driver on the same sweep is a one-line error."""
        from ..run.store import RunDir, RunDirError

        self._lock = RunDir(self.path)
        try:
            self._lock.lock()
        except RunDirError as e:
            raise UserError(str(e)) from None

    def run_path(self, name: str) -> Path:
        return self.path / name

    def log_path(self, name: str) -> Path:
        return self.path / ".logs" / f"{name}.log"

    def attempts(self, name: str) -> int:
        """How many times the run's training was started (all sweeps on this directory)."""
        p = self.log_path(name)
        if not p.is_file():
            return 0
        return sum(line.startswith(ATTEMPT_MARK) for line in p.read_text(errors="replace").splitlines())

    def write_status(self, rows: list[dict[str, Any]]) -> None:
        """runs.csv and runs.md, each replaced at once."""
        buf = io.StringIO()
        w = csv.DictWriter(buf, STATUS_COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
        atomic_write(self.path / "runs.csv", buf.getvalue())
        done = sum(r["status"] == "finished" for r in rows)
        lines = [f"# Sweep {self.path.name}: {done} of {len(rows)} runs finished", "",
                 "| " + " | ".join(STATUS_COLUMNS) + " |", "|" + "---|" * len(STATUS_COLUMNS)]
        lines += ["| " + " | ".join(str(r[c]) for c in STATUS_COLUMNS) + " |" for r in rows]
        atomic_write(self.path / "runs.md", "\n".join(lines) + "\n")

    def status(self) -> list[dict[str, str]]:
        p = self.path / "runs.csv"
        if not p.is_file():
            return []
        return list(csv.DictReader(io.StringIO(p.read_text())))


def is_sweep(path: str | Path) -> bool:
    """Whether `path` is meant as a sweep directory: a sweep.json is there (a file or anything else in its
    place; ``SweepDir.open`` says what is wrong with it)."""
    return (Path(path) / "sweep.json").exists()
