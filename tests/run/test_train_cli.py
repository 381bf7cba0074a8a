"""End-to-end runs through the real CLI: run directory, determinism, kill and resume, bad input.

A test that only reads a finished run reads the session's (``tiny_run``, ``tiny_run_twin``); one that damages or
resumes a run works on a copy of one (``run_800``).  Input errors found before training starts run in-process
(``one_line_error``); those of the trainer's own loading, and the real entry point's exit, in a subprocess."""

import csv
import json
import os
import shutil
from pathlib import Path

import mujoco
import pytest

from cli_process import kill_at_rows, start_gaitforge
from gaitforge.body.genome import Genome, is_valid
from gaitforge.run.store import METRIC_COLUMNS, RunDir


@pytest.fixture(scope="session")
def run_800(train_once):
    """A finished tiny run of 800 steps (2 generations): copy it (``_copy``), do not change it."""
    return train_once("tiny-800", "--preset", "tiny", "--steps", "800")[0]


def _copy(run, tmp_path):
    """A copy of the run directory `run` in tmp_path (a run's files name each other by relative paths)."""
    return Path(shutil.copytree(run, tmp_path / "run"))


def _gens(path):
    return [json.loads(x)["generation"] for x in (path / "population.jsonl").read_text().splitlines() if x.strip()]


def test_tiny_run_writes_a_complete_run_directory(tiny_run, tiny_run_output, tmp_path, run_cli):
    out = _copy(tiny_run, tmp_path)  # a copy: the resume at the end takes the run's lock
    p = tiny_run_output
    assert "done: 2,000 steps, 5 generations" in p["stdout"] and "diverged" not in p["stderr"]
    run = RunDir.open(out)
    assert run.meta()["status"] == "finished" and run.meta()["preset"] == "tiny"
    assert run.config()["population"] == 4
    rows = run.metrics()
    assert [r["generation"] for r in rows] == [0, 1, 2, 3, 4]
    assert [r["steps"] for r in rows] == [400, 800, 1200, 1600, 2000]
    with open(out / "metrics.csv") as f:
        assert tuple(next(csv.reader(f))) == METRIC_COLUMNS
    for r in rows:
        assert r["fitness_min"] <= r["fitness_mean"] <= r["fitness_max"]
        assert 0 <= r["goal_rate"] <= 1 and 0 <= r["fall_rate"] <= 1 and r["steps_per_s"] > 0
        assert r["episodes"] >= 4  # every individual completes an episode in its 100 steps
    pop = run.population()
    assert len(pop) == 5 * 4
    for g in range(5):
        recs = [x for x in pop if x["generation"] == g]
        assert len(recs) == 4 and len({x["id"] for x in recs}) == 4
        assert all(is_valid(Genome.from_dict(x["genome"])) for x in recs)
        assert sum(x["elite"] for x in recs) == (0 if g == 0 else 1)
    # the elite of generation g+1 is the fittest of generation g
    for g in range(4):
        best = max((x for x in pop if x["generation"] == g), key=lambda x: x["fitness"])
        elite = next(x for x in pop if x["generation"] == g + 1 and x["elite"])
        assert elite["id"] == best["id"] and elite["genome"] == best["genome"]
    assert run.lessons()[0] == {"lesson": 0, "step": 0, "generation": 0, "goal_rate": None}
    assert len(run.best_history()) == 5
    m = mujoco.MjModel.from_xml_path(str(out / "best" / "body.xml"))
    assert m.nu == 33
    # best/ is the last generation's champion (the tiny preset has the walking task's champion_episodes: 4)
    champion = json.loads((out / "best" / "champion.json").read_text())["champion"]
    champ = next(x for x in pop if x["generation"] == 4 and x["id"] == champion)
    assert Genome.load(out / "best" / "genome.json") == Genome.from_dict(champ["genome"])
    for f in ("best/policy.zip", "best/vecnormalize.pkl", "checkpoint.json"):
        assert (out / f).stat().st_size > 0
    assert any((out / "tb").rglob("events.out.tfevents.*"))
    # resuming a finished run says so and changes nothing
    before = (out / "population.jsonl").read_text()
    p = run_cli("train", "--resume", str(out))
    assert p.returncode == 0 and "already finished" in p.stdout
    assert (out / "population.jsonl").read_text() == before


@pytest.mark.slow
def test_bodies_too_strong_for_the_physics_train_and_say_so_once(tmp_path, run_cli):
    """At T = 1e9 (a YAML 1.2 float) every step of joint motors diverges: the run finishes, every episode
    lasts one step and costs what a fall does (the walking task's fall weight, 10), and one warning on stderr
    names the cause."""
    out = tmp_path / "run"
    p = run_cli("train", "--preset", "tiny", "--steps", "800", "--set", "body.torque_multiplier=1e9",
            "--set", "body.actuation=joint_motor", "--out", str(out), "--no-progress", check=True)
    assert p.stderr.count("the physics diverged in 100% of the episodes") == 1
    assert "body.torque_multiplier=1e+09" in p.stderr and "Traceback" not in p.stderr
    rows = RunDir.open(out).metrics()
    assert [r["episodes"] for r in rows] == [400, 400] and all(r["episode_length_mean"] == 1 for r in rows)
    assert all(r["fitness_max"] == r["fitness_min"] == -10.0 for r in rows)


@pytest.mark.slow
def test_steps_between_generations_say_where_the_run_ends(tmp_path, run_cli):
    out = tmp_path / "run"
    p = run_cli("train", "--preset", "tiny", "--steps", "1000", "--out", str(out), "--no-progress", check=True)
    assert "1,000 steps (it runs to 1,200: whole generations of 400 steps)" in p.stdout
    assert RunDir.open(out).metrics()[-1]["steps"] == 1200 and "done: 1,200 steps" in p.stdout
    p = run_cli("train", "--resume", str(out), "--steps", "1500", "--no-progress", check=True)
    assert "towards 1,500 (it runs to 1,600" in p.stdout and RunDir.open(out).metrics()[-1]["steps"] == 1600


@pytest.mark.slow
def test_same_seed_same_history(tiny_run, tiny_run_twin, train_once):
    """Two processes training the tiny preset (its seed) write the same history; another seed another."""
    a, b = tiny_run, tiny_run_twin
    assert RunDir(a).config()["seed"] == 0
    c, _ = train_once("tiny-seed1", "--preset", "tiny", "--seed", "1")
    pa, pb, pc = (RunDir(d).population() for d in (a, b, c))
    assert pa == pb
    assert pa != pc


@pytest.mark.slow
def test_thread_counts_do_not_change_results(tiny_run, tmp_path, run_cli, one_line_error, monkeypatch):
    """--threads 2 (physics threads, torch threads in the update) gives the history of the tests' 1
    (GAITFORGE_THREADS), and the environment's count is checked as the flag's."""
    a, b = tiny_run, tmp_path / "b"
    run_cli("train", "--preset", "tiny", "--threads", "2", "--out", str(b), "--no-progress", check=True)
    assert RunDir(a).population() == RunDir(b).population()
    keep = [k for k in RunDir(a).metrics()[0] if k not in ("steps_per_s", "wall_time")]
    assert [{k: r[k] for k in keep} for r in RunDir(a).metrics()] == [{k: r[k] for k in keep} for r in RunDir(b).metrics()]
    assert RunDir(a).config() == RunDir(b).config()  # runtime only: not saved
    line = one_line_error(["train", "--preset", "tiny", "--threads", "0", "--out", tmp_path / "c", "--no-progress"])
    assert "--threads 0: must be >= 1" in line and not (tmp_path / "c").exists()
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv("GAITFORGE_THREADS", bad)
        line = one_line_error(["train", "--preset", "tiny", "--out", tmp_path / "c", "--no-progress"])
        assert f"GAITFORGE_THREADS={bad!r}: must be a whole number >= 1" in line and not (tmp_path / "c").exists()


@pytest.fixture(scope="session")
def run_4000(train_once):
    """An uninterrupted tiny run of 4,000 steps (10 generations): what a killed and resumed one must end as."""
    return train_once("tiny-4000", "--preset", "tiny", "--steps", "4000")[0]


def _train_process(*args):
    """``gaitforge train *args`` in a process of its own, to be killed (one thread, as the tests' other runs)."""
    return start_gaitforge("train", *args, "--no-progress")


def _kill_at(proc, out, rows):
    """SIGKILL `proc` once metrics.csv has `rows` rows."""
    kill_at_rows(proc, out / "metrics.csv", rows, timeout=120)


@pytest.mark.slow
def test_sigkill_then_resume_has_no_gap_and_no_duplicate(tmp_path, run_cli, run_4000):
    out = tmp_path / "run"
    _kill_at(_train_process("--preset", "tiny", "--steps", "4000", "--out", out), out, 4)
    killed_at = len(RunDir(out).metrics())
    assert 0 < killed_at < 8
    # Kill the resumed run too, at another moment, then let it finish.
    _kill_at(_train_process("--resume", out), out, killed_at + 2)
    assert killed_at < len(RunDir(out).metrics()) < 10
    p = run_cli("train", "--resume", str(out), "--no-progress", check=True)
    assert "resuming" in p.stdout
    run = RunDir.open(out)
    assert [r["generation"] for r in run.metrics()] == list(range(10))
    assert [r["steps"] for r in run.metrics()] == [400 * (g + 1) for g in range(10)]
    gens = _gens(out)
    assert gens == sorted(gens) and all(gens.count(g) == 4 for g in range(10)) and len(gens) == 40
    assert [x["generation"] for x in run.best_history()] == list(range(10))
    # What survives is exactly what an uninterrupted run writes.
    assert RunDir(run_4000).population() == run.population()


@pytest.mark.slow
def test_kill_between_checkpoints_resumes_from_the_last_one(tmp_path, run_cli, run_4000):
    """With checkpoint_every = 4, a kill after generation 4 leaves rows past the checkpoint of
    generation 3: resume drops them, redoes them, and ends exactly as an uninterrupted run (one that
    checkpoints every generation: how often a run checkpoints changes nothing it trains)."""
    out = tmp_path / "run"
    _kill_at(_train_process("--preset", "tiny", "--steps", "4000", "--set", "checkpoint_every=4", "--out", out),
             out, 5)
    run = RunDir.open(out)
    assert run.latest_checkpoint()[0] == 3
    assert len(run.metrics()) >= 5  # generation 4 (and maybe more) was written after the checkpoint
    run_cli("train", "--resume", str(out), "--no-progress", check=True)
    run = RunDir.open(out)
    assert [r["generation"] for r in run.metrics()] == list(range(10))
    assert run.latest_checkpoint()[0] == 9
    assert RunDir(run_4000).population() == run.population()


@pytest.mark.parametrize("args, needle", [
    (["--set", "population=1"], "population=1"),
    (["--set", "ga.mutation_rate=2"], "ga.mutation_rate=2"),
    (["--set", "bogus.key=3"], "bogus"),
    (["--preset", "nope"], "invalid choice"),
    (["--config", "/nonexistent/c.yaml"], "cannot read config file"),
    (["--steps", "abc"], "invalid int value"),
    (["--seed", "-1"], "argument --seed: must be in [0, 4294967295], got -1"),
    (["--set", "seed=4294967296"], "seed=4294967296: must be in [0, 4294967295]"),
])
def test_bad_train_input_exits_2_with_one_line(tmp_path, one_line_error, args, needle):
    assert needle in one_line_error(["train", *args, "--out", tmp_path / "r", "--no-progress"])
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("args, needle", [
    (["--set", "bogus.key=3"], "bogus"),  # found by the config's checks
    (["--steps", "abc"], "invalid int value"),  # found by the parser
])
def test_the_real_entry_point_exits_2_with_one_line_and_no_traceback(tmp_path, run_cli, args, needle):
    p = run_cli("train", *args, "--out", str(tmp_path / "r"), "--no-progress")
    assert p.returncode == 2, p.stderr
    assert needle in p.stderr and "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1
    assert p.stdout == "" and not (tmp_path / "r").exists()


def test_out_that_is_a_file_or_under_one_is_a_one_line_error(tmp_path, one_line_error):
    f = tmp_path / "afile"
    f.write_text("keep")
    for out, needle in ((f, "exists and is not a directory"), (f / "run", "cannot create the run directory")):
        assert needle in one_line_error(["train", "--preset", "tiny", "--out", out, "--no-progress"])
    assert f.read_text() == "keep"


def test_a_run_being_trained_is_not_trained_again_at_once(run_800, tmp_path, run_cli):
    """While a process holds the run (here: this test, through RunDir.lock), a resume is a one-line
    error naming that process and touches nothing; once it lets go (or dies), the resume runs."""
    out = _copy(run_800, tmp_path)
    holder = RunDir.open(out)
    holder.lock()
    assert (out / "train.lock").read_text().strip() == str(os.getpid())
    before = {f: (out / f).read_bytes() for f in ("metrics.csv", "population.jsonl", "config.yaml", "checkpoint.json")}
    p = run_cli("train", "--resume", str(out), "--steps", "1600", "--no-progress")
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert f"is being trained by another process (pid {os.getpid()})" in p.stderr
    assert {f: (out / f).read_bytes() for f in before} == before
    holder.unlock()
    p = run_cli("train", "--resume", str(out), "--steps", "1600", "--no-progress", check=True)
    assert "resuming" in p.stdout and RunDir.open(out).metrics()[-1]["steps"] == 1600


@pytest.mark.parametrize("lessons", ["[1, 2", '{"lessons": 5}', '{"lessons": [{"step": 0}]}'])
def test_resume_with_a_corrupt_lessons_table_changes_nothing(run_800, tmp_path, one_line_error, lessons):
    out = _copy(run_800, tmp_path)
    (out / "lessons.json").write_text(lessons)
    before = {f.name: f.read_bytes() for f in out.iterdir() if f.is_file() and f.name != "train.lock"}
    line = one_line_error(["train", "--resume", out, "--steps", "1600", "--no-progress"])
    assert "lessons.json" in line
    assert {f.name: f.read_bytes() for f in out.iterdir() if f.is_file() and f.name != "train.lock"} == before


@pytest.mark.parametrize("damaged", ["state.pkl", "policy.zip", "vecnormalize.pkl"])
def test_resume_from_a_damaged_checkpoint_file_is_a_one_line_error(run_800, tmp_path, one_line_error, damaged):
    out = _copy(run_800, tmp_path)
    gen, path = RunDir.open(out).latest_checkpoint()
    (path / damaged).write_text("garbage\n")
    before = {f.name: f.read_bytes() for f in out.iterdir() if f.is_file() and f.name != "train.lock"}
    line = one_line_error(["train", "--resume", out, "--steps", "1600", "--no-progress"])
    assert f"checkpoint {path} is unreadable" in line and damaged in line
    assert {f.name: f.read_bytes() for f in out.iterdir() if f.is_file() and f.name != "train.lock"} == before


def test_resume_of_a_directory_that_is_not_a_run(tmp_path, one_line_error):
    assert "not a gaitforge run" in one_line_error(["train", "--resume", tmp_path])
    (tmp_path / "run.json").write_text("{broken")
    assert "unreadable" in one_line_error(["train", "--resume", tmp_path])
    (tmp_path / "run.json").write_text(json.dumps({"format": "something.else"}))
    assert "not a gaitforge run" in one_line_error(["train", "--resume", tmp_path])
    assert "not a directory" in one_line_error(["train", "--resume", tmp_path / "missing"])


def test_resume_of_a_run_whose_config_is_binary_is_a_one_line_error(tmp_path, one_line_error):
    (tmp_path / "run.json").write_text(json.dumps({"format": "gaitforge.run", "version": 1, "status": "running"}))
    (tmp_path / "config.yaml").write_bytes(bytes(range(256)))
    for name in ("metrics.csv", "population.jsonl"):
        (tmp_path / name).touch()
    assert "config.yaml is unreadable" in one_line_error(["train", "--resume", tmp_path])


def test_existing_run_is_never_overwritten(run_800, tmp_path, one_line_error):
    out = _copy(run_800, tmp_path)
    before = (out / "population.jsonl").read_text()
    assert "already exists" in one_line_error(["train", "--preset", "tiny", "--out", out, "--no-progress"])
    assert (out / "population.jsonl").read_text() == before


def test_corrupt_checkpoint_pointer_is_a_clear_error(run_800, tmp_path, one_line_error):
    out = _copy(run_800, tmp_path)
    (out / "run.json").write_text((out / "run.json").read_text().replace('"finished"', '"running"'))
    (out / "checkpoint.json").write_text("garbage")
    before = (out / "metrics.csv").read_text()
    assert "corrupt" in one_line_error(["train", "--resume", out, "--steps", "1200"])
    assert (out / "metrics.csv").read_text() == before


@pytest.mark.slow
def test_resume_after_a_write_cut_short_mid_line(tmp_path, run_cli):
    """A kill inside an append leaves half a line; resume drops it and carries on."""
    out = tmp_path / "run"
    run_cli("train", "--preset", "tiny", "--steps", "1200", "--out", str(out), "--no-progress", check=True)
    meta = json.loads((out / "run.json").read_text())
    meta["status"] = "running"
    (out / "run.json").write_text(json.dumps(meta))
    with open(out / "population.jsonl", "a") as f:
        f.write('{"generation": 3, "id": 12, "par')
    with open(out / "metrics.csv", "a") as f:
        f.write("3,1600,1,15.0")
    run = RunDir.open(out)
    assert len(run.metrics()) == 3 and len(run.population()) == 12  # readers skip the cut tails
    p = run_cli("train", "--resume", str(out), "--steps", "2000", "--no-progress", check=True)
    assert "resuming" in p.stdout
    run = RunDir.open(out)
    assert [r["generation"] for r in run.metrics()] == [0, 1, 2, 3, 4]
    assert sorted(set(_gens(out))) == [0, 1, 2, 3, 4] and len(run.population()) == 20


def test_resume_with_more_steps_extends_a_finished_run(run_800, tmp_path, run_cli, one_line_error):
    out = _copy(run_800, tmp_path)
    p = run_cli("train", "--resume", str(out), "--steps", "1600", "--no-progress", check=True)
    assert "resuming" in p.stdout
    run = RunDir.open(out)
    assert [r["steps"] for r in run.metrics()] == [400, 800, 1200, 1600]
    assert run.config()["total_steps"] == 1600 and run.meta()["status"] == "finished"
    assert "below" in one_line_error(["train", "--resume", out, "--steps", "400"])
