"""Helpers of the sweep tests (the fixtures are in conftest.py): processes in their own groups, always cleaned up.

Every process a test starts (a sweep driver, the local Ray it starts, a ``ray start --head``, their
workers and training processes) is killed by its id at the end, even when the test fails: the
process group, and every descendant seen while it ran (``_descendants``).  Nothing else is touched.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TIMING = ("steps_per_s", "wall_time")


def _children() -> dict[int, list[int]]:
    kids: dict[int, list[int]] = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                ppid = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            kids.setdefault(ppid, []).append(int(d.name))
    return kids


def _descendants(pid: int) -> set[int]:
    kids, out, todo = _children(), set(), [pid]
    while todo:
        for c in kids.get(todo.pop(), []):
            if c not in out:
                out.add(c)
                todo.append(c)
    return out


class Procs:
    """Processes started by one test; ``kill_all`` SIGKILLs their groups and every descendant seen."""

    def __init__(self):
        self.roots: list[subprocess.Popen] = []
        self.seen: set[int] = set()

    def start(self, args: list[str], **kw) -> subprocess.Popen:
        # (RAY_worker_niceness=0: a head's runs train at this process's priority, as a local sweep's do)
        env = {**os.environ, "PYTHONUNBUFFERED": "1", "RAY_USAGE_STATS_ENABLED": "0", "RAY_worker_niceness": "0",
               "RAY_prestart_worker_first_driver": "0", "RAY_worker_register_timeout_seconds": "600"}
        p = subprocess.Popen(args, start_new_session=True, env=env, text=True, cwd=kw.pop("cwd", ROOT), **kw)
        self.roots.append(p)
        return p

    def watch(self) -> None:
        for p in self.roots:
            self.seen |= _descendants(p.pid)

    def kill(self, p: subprocess.Popen) -> None:
        """SIGKILL `p`, its process group and its descendants; wait until they are gone."""
        group = _descendants(p.pid) | {p.pid}
        self.seen |= group
        for sig_target in (lambda: os.killpg(p.pid, signal.SIGKILL),):
            try:
                sig_target()
            except (ProcessLookupError, PermissionError):
                pass
        for pid in group:
            try:
                os.kill(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        p.wait()
        _wait_gone(group)

    def kill_all(self) -> None:
        self.watch()
        for p in self.roots:
            self.kill(p)
        for pid in self.seen:
            try:
                os.kill(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        _wait_gone(self.seen)


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def _wait_gone(pids, timeout: float = 30.0) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline and any(_alive(p) for p in pids):
        time.sleep(0.1)


def sweep_cmd(*args: str) -> list[str]:
    return [sys.executable, "-m", "gaitforge.cli", "sweep", *args]


def run_sweep(procs: Procs, *args: str, timeout: float = 1800) -> subprocess.CompletedProcess:
    """``gaitforge sweep ARGS`` to its end (in its own process group, killed after)."""
    p = procs.start(sweep_cmd(*args), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        out, err = p.communicate(timeout=timeout)
    finally:
        procs.kill(p)
    return subprocess.CompletedProcess(p.args, p.returncode, out, err)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# ------------------------------------------------------------------ reading runs

def numbers(run_dir: Path) -> tuple[list[dict], list[dict]]:
    """A run's results without its timings: metrics.csv rows (minus steps/s, wall time), population.jsonl."""
    with open(run_dir / "metrics.csv", newline="") as f:
        rows = [{k: v for k, v in r.items() if k not in TIMING} for r in csv.DictReader(f)]
    pop = [json.loads(x) for x in (run_dir / "population.jsonl").read_text().splitlines() if x.strip()]
    return rows, pop


def status_rows(sweep_dir: Path) -> dict[str, dict]:
    with open(sweep_dir / "runs.csv", newline="") as f:
        return {r["name"]: r for r in csv.DictReader(f)}
