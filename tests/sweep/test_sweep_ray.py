"""gaitforge sweep on Ray, end to end: a local Ray and a Ray head on this machine give the numbers of a
plain gaitforge train; a SIGKILL of the driver and a worker's death lose nothing and run nothing twice."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
import yaml

from gaitforge.run.config import resolve
from sweep_helpers import ROOT, _alive, numbers, run_sweep, status_rows, sweep_cmd

# real Ray clusters, each running trainings: one at a time, on one pytest-xdist worker
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("ray")]

TINY = ROOT / "sweeps" / "tiny.yaml"
NAMES = ["n_epochs3-s0", "n_epochs1-s0", "n_epochs3-s1", "n_epochs1-s1"]
STEPS = 800
GENERATIONS = -(-STEPS // resolve("tiny").round_steps)  # whole rounds of the tiny preset


def _finished_once(sweep_dir, names, generations):
    """Every run finished, once (one 'done:' in its log), with generations 0..N-1: no gap, no duplicate."""
    rows = status_rows(sweep_dir)
    assert sorted(rows) == sorted(names)
    for name in names:
        run = sweep_dir / name
        assert json.loads((run / "run.json").read_text())["status"] == "finished"
        population = yaml.safe_load((run / "config.yaml").read_text())["population"]
        metrics, pop = numbers(run)
        assert [int(r["generation"]) for r in metrics] == list(range(generations))
        gens = [x["generation"] for x in pop]
        assert gens == sorted(gens) and all(gens.count(g) == population for g in range(generations)), name
        hist = [json.loads(x)["generation"] for x in (run / "best" / "history.jsonl").read_text().splitlines()]
        assert hist == list(range(generations))
        log = (sweep_dir / ".logs" / f"{name}.log").read_text()
        assert log.count("\ndone: ") == 1, log
        assert rows[name]["status"] == "finished" and int(rows[name]["generations"]) == generations


def test_local_and_cluster_sweeps_give_the_numbers_of_a_plain_run(tmp_path, procs, ray_head):
    local, cluster, alone = tmp_path / "local", tmp_path / "cluster", tmp_path / "alone"
    # A local Ray, 2 runs at a time.
    p = run_sweep(procs, str(TINY), "--out", str(local), "--steps", str(STEPS), "--jobs", "2", "--threads-per-run", "1")
    assert p.returncode == 0, p.stdout + p.stderr[-3000:]
    assert "4 runs (0 finished, 4 to train), 2 at a time, 1 thread(s) each, on a local Ray" in p.stdout
    _finished_once(local, NAMES, GENERATIONS)
    summary = json.loads((local / "summary.json").read_text())
    assert set(summary["settings"]) == {"n_epochs3", "n_epochs1"}
    for name, s in summary["settings"].items():
        assert s["seeds_with_data"] == 2 and s["finished"] == 2 and s["steps"]["median"] == GENERATIONS * resolve("tiny").round_steps
        finals = sorted(float(numbers(local / f"{name}-s{k}")[0][-1]["fitness_max"]) for k in (0, 1))
        assert s["final_fitness_max"]["min"] == finals[0] and s["final_fitness_max"]["max"] == finals[1]
        assert (local / f"curves-{name}.png").stat().st_size > 5000
    assert "| n_epochs3 | 2 (2) |" in (local / "summary.md").read_text()

    # Its seed 0 on the Ray head at 127.0.0.1:PORT, one run at a time.
    seed0 = tmp_path / "seed0.yaml"
    seed0.write_text(yaml.safe_dump({**yaml.safe_load(TINY.read_text()), "seeds": [0]}))
    p = run_sweep(procs, str(seed0), "--out", str(cluster), "--steps", str(STEPS), "--jobs", "1",
                  "--address", ray_head)
    assert p.returncode == 0, p.stdout + p.stderr[-3000:]
    assert f"1 at a time, 1 thread(s) each, on the Ray cluster at {ray_head}" in p.stdout
    names0 = [n for n in NAMES if n.endswith("-s0")]
    _finished_once(cluster, names0, GENERATIONS)
    for name in names0:
        assert numbers(cluster / name) == numbers(local / name), name
    assert numbers(local / "n_epochs3-s0") != numbers(local / "n_epochs3-s1")  # seeds differ
    assert numbers(local / "n_epochs3-s0") != numbers(local / "n_epochs1-s0")  # settings differ

    # Alone: a plain gaitforge train of one run's command, which does not import Ray.
    code = ("import sys\nfrom gaitforge.cli import main\nrc = main(sys.argv[1:])\n"
            "print('ray imported:', 'ray' in sys.modules)\nsys.exit(rc)\n")
    p = subprocess.run([sys.executable, "-c", code, "train", "--preset", "tiny", "--set", "ppo.n_epochs=1",
                        "--seed", "1", "--steps", str(STEPS), "--out", str(alone), "--no-progress"],
                       capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert p.returncode == 0 and "ray imported: False" in p.stdout, p.stderr
    assert numbers(alone) == numbers(local / "n_epochs1-s1")

    # The same command again: everything finished, nothing trained, no Ray started.
    before = (local / "n_epochs3-s0" / "population.jsonl").read_bytes()
    p = run_sweep(procs, str(TINY), "--out", str(local), "--steps", str(STEPS))
    assert p.returncode == 0 and "all 4 runs finished" in p.stdout and "Ray" not in p.stdout, p.stdout + p.stderr
    assert (local / "n_epochs3-s0" / "population.jsonl").read_bytes() == before
    _finished_once(local, NAMES, GENERATIONS)


def _wait_for(cond, timeout=1800, what="", step=0.05):
    deadline = time.time() + timeout
    while time.time() < deadline:
        got = cond()
        if got:
            return got
        time.sleep(step)
    raise AssertionError(f"timed out waiting for {what}")


def _live_train_pid(run_dir):
    """The pid in the run's train.lock while that process trains it, else None."""
    try:
        pid = int((run_dir / "train.lock").read_text().strip())
    except (OSError, ValueError):
        return None
    try:
        cmd = open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode()
    except OSError:
        return None
    return pid if _alive(pid) and "train" in cmd and str(run_dir) in cmd else None


def test_sigkill_of_the_driver_and_a_dead_worker_lose_nothing_and_run_nothing_twice(tmp_path, procs, train_once):
    sweep_file = tmp_path / "kill.yaml"
    sweep_file.write_text("preset: tiny\nseeds: [0, 1]\nsettings:\n  - name: a\n")
    out = tmp_path / "sw"
    names = ["a-s0", "a-s1"]
    args = [str(sweep_file), "--out", str(out), "--jobs", "2", "--threads-per-run", "1", "--no-progress"]

    # 1. Kill the driver (and its process group: the local Ray, its workers, their training) once a run
    #    has a checkpoint.
    p = procs.start(sweep_cmd(*args), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _wait_for(lambda: any((out / n / "checkpoint.json").is_file() for n in names) or p.poll() is not None,
              what="a first checkpoint")
    procs.watch()
    procs.kill(p)
    for n in names:
        assert _live_train_pid(out / n) is None  # no training process outlived the driver
    unfinished = [n for n in names if not (out / n / "run.json").is_file()
                  or json.loads((out / n / "run.json").read_text())["status"] != "finished"]
    assert unfinished, "both runs finished before the kill: nothing was tested"

    # 2. The same command again; meanwhile kill the Ray worker that trains a run (its training process
    #    dies with it): Ray retries the task, which resumes the run from its checkpoint.
    p = procs.start(sweep_cmd(*args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)

    def victim():
        for n in names:
            pid = _live_train_pid(out / n)
            if pid and (out / n / "checkpoint.json").is_file():
                return n, pid
        return None if p.poll() is None else ("", 0)

    name, pid = _wait_for(victim, what="a training run with a checkpoint")
    assert name, "the sweep ended before a worker could be killed"
    worker = int(open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[1])
    cmd = open(f"/proc/{worker}/cmdline", "rb").read().decode(errors="replace")
    assert "ray::" in cmd or "default_worker" in cmd, cmd  # a Ray worker (its title: ray::train_job)
    os.kill(worker, signal.SIGKILL)
    try:
        text, _ = p.communicate(timeout=1800)
    finally:
        procs.kill(p)
    assert p.returncode == 0, text[-3000:]
    assert f"2 runs ({2 - len(unfinished)} finished, {len(unfinished)} to train)" in text
    cfg = yaml.safe_load((out / names[0] / "config.yaml").read_text())
    _finished_once(out, names, -(-cfg["total_steps"] // cfg["round_steps"]))
    rows = status_rows(out)
    assert int(rows[name]["attempts"]) >= 2  # (the first sweep's,) the second sweep's, the retry's
    attempts = [x for x in (out / ".logs" / f"{name}.log").read_text().splitlines() if x.startswith("=== attempt")]
    assert len(attempts) == int(rows[name]["attempts"]) and "--resume" in attempts[-1]  # the retry resumed
    # What survived is what one uninterrupted run writes (the session's tiny run of that seed).
    ref, _ = train_once("tiny", "--preset", "tiny") if name == "a-s0" else \
        train_once("tiny-seed1", "--preset", "tiny", "--seed", "1")
    assert numbers(ref) == numbers(out / name)
