"""Runs a sweep's runs on Ray: one Ray task per run, each an ordinary ``gaitforge train`` process.

A task creates its run (``train --out``) or, when the run has a checkpoint, resumes it
(``train --resume``); it decides when it starts, so a retried task (its worker died: Ray's
``max_retries``; or its training process was killed) resumes from the newest checkpoint.
The training process dies with the worker that started it (``PR_SET_PDEATHSIG``), and a task
waits for the run's lock (``train.lock``) before it starts one, so a run never has two writers.
The driver (``run_sweep``) only submits tasks, watches the run directories (which it must see:
the same filesystem on every node), keeps the status table and draws the progress bar.

Results do not depend on any of it: a run's numbers are those of the same ``gaitforge train``
alone (tested), whatever the number of jobs, threads or nodes.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import numerics
from ..errors import UserError
from ..run.store import last_metrics_row, run_slot
from .store import ATTEMPT_MARK, SweepDir

#: Runs ``gaitforge train`` in a process that the kernel kills when its parent (the Ray worker) dies.
_TRAIN_CHILD = (
    "import ctypes, os, signal, sys\n"
    "ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG\n"
    "if os.getppid() != int(sys.argv[1]): os._exit(137)  # the parent died before the prctl\n"
    "from gaitforge.cli import main\n"
    "sys.exit(main(sys.argv[2:]))\n"
)
LOCK_WAIT_S = 60.0
LOCAL_RAY_STARTS = 5  #: tries to start a local Ray whose daemons missed Ray's start-up deadlines


class TrainKilled(RuntimeError):
    """The training process was killed by a signal: the task is retried (it resumes)."""


@dataclass
class Job:
    """What a task needs to train one run (plain values: it travels to the worker)."""

    name: str
    run_dir: str  #: absolute
    create_args: list[str]  #: ``gaitforge train`` arguments that create the run
    extend_steps: int | None  #: with ``--resume``: ``--steps`` to extend a shorter run to
    threads: int
    log: str  #: absolute
    #: the driver's ``GAITFORGE_NUMERICS`` (gaitforge/numerics.py): the run takes it on any machine, whatever its
    #: worker's environment says, so a portable sweep is portable across a cluster
    numerics: str = "native"


def _wait_unlocked(run_dir: Path, timeout: float = LOCK_WAIT_S) -> None:
    """Wait until no process holds the run's train.lock (a killed attempt's training process may take
    a moment to die); the lock is not kept: ``gaitforge train`` takes it."""
    import fcntl

    p = run_dir / "train.lock"
    if not p.is_file():
        return
    deadline = time.monotonic() + timeout
    with open(p, "a+") as f:
        while True:
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
                fcntl.flock(f, fcntl.LOCK_UN)
                return
            except BlockingIOError:
                if time.monotonic() > deadline:
                    return  # train itself refuses with a one-line error naming the holder
                time.sleep(0.2)
            except OSError:
                return


def train_job(job: Job) -> dict[str, Any]:
    """The body of a Ray task: train (or resume) one run to its end; returns its exit code and last line."""
    run_dir, log = Path(job.run_dir), Path(job.log)
    log.parent.mkdir(parents=True, exist_ok=True)
    if run_dir.exists():
        _wait_unlocked(run_dir)
    if (run_dir / "checkpoint.json").is_file():
        args = ["--resume", str(run_dir)] + (["--steps", str(job.extend_steps)] if job.extend_steps else [])
    else:
        if run_dir.exists():
            if run_slot(run_dir) == "other":
                return {"name": job.name, "rc": 2, "tail": f"{run_dir} is not a gaitforge run; move it away"}
            shutil.rmtree(run_dir)  # killed before its first checkpoint: nothing to keep
        args = list(job.create_args)
    args += ["--threads", str(job.threads), "--no-progress"]
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "GAITFORGE_NUMERICS": job.numerics}
    with open(log, "a+") as f:
        if f.tell() > 0:  # a killed attempt may have left half a line
            f.seek(f.tell() - 1)
            if f.read(1) != "\n":
                f.write("\n")
        f.write(f"{ATTEMPT_MARK} {time.strftime('%Y-%m-%dT%H:%M:%S')} on {socket.gethostname()} "
                f"pid {os.getpid()}: gaitforge train {' '.join(args)}\n")
        f.flush()
        p = subprocess.run([sys.executable, "-c", _TRAIN_CHILD, str(os.getpid()), "train", *args],
                           stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env)
    if p.returncode < 0 or p.returncode == 137:
        raise TrainKilled(f"{job.name}: gaitforge train was killed (signal {-p.returncode if p.returncode < 0 else 9})")
    lines = [x for x in log.read_text(errors="replace").splitlines() if x.strip()]
    return {"name": job.name, "rc": p.returncode, "tail": lines[-1] if lines else ""}


# --------------------------------------------------------------------------- Ray

def check_address(address: str, timeout: float = 3.0) -> tuple[str, int]:
    """``HOST:PORT`` of a Ray head that answers a TCP connect within `timeout`, else UserError (one line)."""
    host, sep, port = address.rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise UserError(f"--address {address!r}: must be HOST:PORT of a Ray head (ray start --head --port=PORT)")
    try:
        with socket.create_connection((host, int(port)), timeout=timeout):
            pass
    except OSError as e:
        why = e.strerror or type(e).__name__
        raise UserError(f"--address {address}: no Ray head answers there ({why}); "
                        f"start one with: ray start --head --port={port}") from None
    return host, int(port)


def start_ray(address: str | None, cpus: int | None):
    """Start a local Ray (this machine, `cpus` CPUs) or join the cluster at `address`; quiet and quick."""
    import logging

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    # Ray waits 30 s for its GCS to come up; a machine busy with other training (or a nice'd sweep) needs longer.
    os.environ.setdefault("RAY_gcs_server_port_wait_time_s", "300")
    # Ray runs its workers 15 nice levels below the driver by default; a run trains at the sweep's own priority.
    os.environ.setdefault("RAY_worker_niceness", "0")
    # No idle workers started with the driver (a task starts its own), and a worker slow to register on a
    # starved machine is waited for, not killed after Ray's 60 s.
    os.environ.setdefault("RAY_prestart_worker_first_driver", "0")
    os.environ.setdefault("RAY_worker_register_timeout_seconds", "600")
    import ray

    kw = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    if address is None:
        for attempt in range(1, LOCAL_RAY_STARTS + 1):
            try:
                # (tasks pass a few hundred bytes: a small object store, not Ray's default of 30 % of the memory)
                ray.init(address="local", num_cpus=cpus or os.cpu_count() or 1, object_store_memory=128 * 2**20,
                         **kw)
                break
            except Exception as e:
                if "timed out during startup" not in str(e) or attempt == LOCAL_RAY_STARTS:
                    raise
                # Ray 2.61's fixed start-up deadlines (15 s for its agent, 30 s for its raylet) can pass on a
                # starved machine: end what this attempt started (this driver's children) and start again.
                ray.shutdown()
                _kill_children()
    else:
        kw.pop("include_dashboard")
        host = address.rpartition(":")[0]
        if host == "localhost" or host.startswith("127."):  # a head on this machine's loopback: so is this node
            kw["_node_ip_address"] = host
        ray.init(address=address, **kw)
    return ray


def _kill_children() -> None:
    """SIGKILL this process's child processes (a failed local Ray start's daemons: the driver has no others yet)."""
    import signal

    me = str(os.getpid())
    for d in Path("/proc").iterdir():
        try:
            if d.name.isdigit() and (d / "stat").read_text().rsplit(")", 1)[1].split()[1] == me:
                os.kill(int(d.name), signal.SIGKILL)
        except (OSError, IndexError):
            continue


def node_cpus(ray) -> list[int]:
    """CPUs of every live node Ray sees."""
    return [int(n["Resources"].get("CPU", 0)) for n in ray.nodes() if n.get("Alive")]


# --------------------------------------------------------------------------- driver

@dataclass
class RunState:
    """The driver's view of one run."""

    name: str
    setting: str
    seed: int
    total_steps: int  #: the steps it runs to: whole generations
    round_steps: int
    status: str = "pending"  #: pending, running, finished, failed
    steps: int = 0
    generations: int = 0
    lesson: str = ""
    fitness_max: str = ""
    attempts: int = 0
    message: str = ""

    def refresh(self, run_dir: Path) -> None:
        row = last_metrics_row(run_dir)
        if row:
            self.steps = int(row["steps"])
            self.generations = int(row["generation"]) + 1
            self.lesson = row["lesson"]
            self.fitness_max = f"{float(row['fitness_max']):.2f}"

    def row(self) -> dict[str, Any]:
        return {"name": self.name, "setting": self.setting, "seed": self.seed, "status": self.status,
                "steps": self.steps, "total_steps": self.total_steps, "generations": self.generations,
                "lesson": self.lesson, "fitness_max": self.fitness_max, "attempts": self.attempts}


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        out.update(_flat(v, f"{prefix}{k}.") if isinstance(v, dict) else {f"{prefix}{k}": v})
    return out


def existing_state(run_dir: Path, want: dict[str, Any]) -> tuple[str, int | None]:
    """('new' | 'resume' | 'finished', --steps to extend to) of a run directory that should hold a run
    of config `want`; UserError if it holds something else (another config, not a run)."""
    from ..run.config import ConfigError, RunConfig
    from ..run.store import RunDir, RunDirError

    if run_slot(run_dir) == "empty":
        return "new", None
    try:
        run = RunDir.open(run_dir)
        # read as train --resume reads it: older keys (ga:) mapped, later defaults filled in
        have = RunConfig.from_dict(run.config()).to_dict()
        meta = run.meta()
        ckpt = run.latest_checkpoint()
        rows = run.metrics() if ckpt else []
    except RunDirError as e:
        raise UserError(f"{e}; a sweep puts its runs there: move it away") from None
    except ConfigError as e:
        raise UserError(f"{run_dir}/config.yaml: {e}; a sweep puts its runs there: move it away") from None
    fw, fh = _flat(want), _flat(have)
    for k in sorted(set(fw) | set(fh)):
        if k != "total_steps" and fw.get(k) != fh.get(k):
            raise UserError(f"{run_dir} was trained with {k}={fh.get(k)!r}, not {fw.get(k)!r} "
                            "(the sweep changed): give it another --out")
    if ckpt is None:
        return "new", None  # killed before its first checkpoint: started again
    steps = int(rows[-1]["steps"]) if rows else 0
    total = max(int(want["total_steps"]), int(have["total_steps"]))
    if meta.get("status") == "finished" and steps >= int(want["total_steps"]):
        return "finished", None
    return "resume", (total if total > int(have["total_steps"]) else None)


def plan(sweep: SweepDir, runs: list[tuple[Any, dict[str, Any]]], threads: int) -> tuple[list[RunState], list[Job]]:
    """Every run's state and a Job for each unfinished one; UserError before anything starts if a run's
    directory holds something else."""
    states, jobs = [], []
    for r, cfg in runs:
        run_dir = sweep.run_path(r.name).resolve()
        existing, extend = existing_state(run_dir, cfg)
        rs_ = int(cfg["round_steps"])
        total = -(-max(int(cfg["total_steps"]), 1) // rs_) * rs_
        st = RunState(r.name, r.setting, r.seed, total, rs_, attempts=sweep.attempts(r.name))
        st.refresh(run_dir)
        if existing == "finished":
            st.status = "finished"
        else:
            jobs.append(Job(r.name, str(run_dir), r.train_args(run_dir), extend, threads,
                            str(sweep.log_path(r.name).resolve()), numerics.requested()))
        states.append(st)
    return states, jobs


class Progress:
    """A bar over every run's steps (done, running, steps/s), or one line per finished run."""

    def __init__(self, states: list[RunState], enabled: bool):
        self.states = states
        self.t0 = time.monotonic()
        self.steps0 = sum(s.steps for s in states)
        self.bar = None
        if enabled:
            from tqdm import tqdm

            self.bar = tqdm(total=sum(s.total_steps for s in states), initial=self.steps0, unit="step",
                            unit_scale=True, dynamic_ncols=True, desc="sweep", smoothing=0.1)

    def update(self) -> None:
        if self.bar is None:
            return
        n = sum(min(s.steps, s.total_steps) for s in self.states)
        self.bar.update(n - self.bar.n)
        done = sum(s.status == "finished" for s in self.states)
        running = sum(s.status == "running" for s in self.states)
        rate = (n - self.steps0) / max(time.monotonic() - self.t0, 1e-9)
        self.bar.set_postfix_str(f"done {done}/{len(self.states)} running {running} {rate:,.0f} steps/s")

    def say(self, msg: str) -> None:
        (self.bar.write(msg) if self.bar is not None else print(msg, flush=True))

    def close(self) -> None:
        if self.bar is not None:
            self.update()
            self.bar.close()


def run_sweep(sweep: SweepDir, states: list[RunState], jobs: list[Job], ray, max_jobs: int, threads: int,
              retries: int, progress: bool) -> list[RunState]:
    """Train every job on Ray, `max_jobs` at a time, keeping runs.csv / runs.md current; returns the
    failed runs (a run whose training exits non-zero, or whose task is out of retries)."""
    by_name = {s.name: s for s in states}
    task = ray.remote(train_job).options(num_cpus=threads, max_retries=retries,
                                         retry_exceptions=[TrainKilled])
    todo = list(jobs)
    inflight: dict[Any, Job] = {}
    bar = Progress(states, progress)
    last_write = 0.0
    try:
        while todo or inflight:
            while todo and len(inflight) < max_jobs:
                job = todo.pop(0)
                inflight[task.remote(job)] = job
                by_name[job.name].status = "running"
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=1.0)
            for ref in ready:
                job = inflight.pop(ref)
                st = by_name[job.name]
                try:
                    res = ray.get(ref)
                    rc, tail = res["rc"], res["tail"]
                except ray.exceptions.RayError as e:  # out of retries: the worker kept dying
                    rc, tail = -1, str(e).strip().splitlines()[-1] if str(e).strip() else type(e).__name__
                st.refresh(Path(job.run_dir))
                st.attempts = sweep.attempts(job.name)
                if rc == 0:
                    st.status = "finished"
                    if not progress:
                        bar.say(f"{job.name}: finished ({st.steps:,} steps, "
                                f"{sum(s.status == 'finished' for s in states)}/{len(states)} done)")
                else:
                    st.status, st.message = "failed", f"exit {rc}: {tail}"
                    bar.say(f"{job.name}: failed ({st.message}); log: {job.log}")
            for ref, job in inflight.items():
                by_name[job.name].refresh(Path(job.run_dir))
            bar.update()
            if ready or time.monotonic() - last_write > 5.0:
                for s in states:
                    if s.status == "running":
                        s.attempts = sweep.attempts(s.name)
                sweep.write_status([s.row() for s in states])
                last_write = time.monotonic()
    finally:
        bar.close()
        for s in states:
            if s.status == "running":
                s.status = "pending"  # interrupted: it resumes next time
        sweep.write_status([s.row() for s in states])
    return [s for s in states if s.status == "failed"]
