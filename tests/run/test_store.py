"""RunDir's table reading: what a kill leaves is tolerated, anything else foreign is a one-line RunDirError."""

from __future__ import annotations

import csv
import io

import pytest

from gaitforge.run.store import METRIC_COLUMNS, RunDir, RunDirError


def _run(tmp_path, rows: list[list], header=METRIC_COLUMNS, tail="\r\n"):
    rd = RunDir.create(tmp_path / "run", {"population": 2}, "tiny")
    rd.unlock()
    buf = io.StringIO(newline="")
    w = csv.writer(buf)  # as the trainer writes it: \r\n after every row
    w.writerow(header)
    for r in rows:
        w.writerow(r)
    text = buf.getvalue()
    with open(rd.path / "metrics.csv", "w", newline="") as f:
        f.write(text[:-2] + tail)
    return rd


def _row(gen: int) -> list:
    return [gen, 400 * (gen + 1), 1, 15.0, 0.0, -1.0, 2.0, -3.0, 4, 0.0, 0.5, 20.0, -1.5, 3000.0, 1.0 + gen]


def test_rows_read_back_as_numbers_and_a_row_cut_by_a_kill_is_dropped(tmp_path):
    rd = _run(tmp_path, [_row(0), _row(1)])
    rows = rd.metrics()
    assert [r["generation"] for r in rows] == [0, 1] and rows[1]["steps"] == 800
    assert isinstance(rows[0]["episodes"], int) and rows[0]["fall_rate"] == 0.5
    cut = _run(tmp_path / "b", [_row(0), _row(1)], tail="")  # the last row lost its newline
    assert [r["generation"] for r in cut.metrics()] == [0]


@pytest.mark.parametrize("header, rows, needle", [
    (("generation", "steps", "foo"), [[0, 400, 1]], "its header is not gaitforge's metric columns"),
    (METRIC_COLUMNS, [_row(0)[:5]], "row 1 is malformed"),
    (METRIC_COLUMNS, [_row(0), ["nan"] + _row(1)[1:]], "row 2 is malformed ('nan,800,"),
    (METRIC_COLUMNS, [_row(0), ["x"] * len(METRIC_COLUMNS)], "row 2 is malformed"),
])
def test_foreign_tables_are_one_line_errors(tmp_path, header, rows, needle):
    rd = _run(tmp_path, rows + [_row(9)], header=header)
    with pytest.raises(RunDirError) as e:
        rd.metrics()
    msg = str(e.value)
    assert needle in msg and "\n" not in msg and len(msg) < 250


def test_a_collected_run_opens_without_its_population_and_cannot_be_resumed(tmp_path):
    """A collected run (no checkpoints/, maybe no population.jsonl) is a run to read; RunDir.open once refused it
    ('missing population.jsonl'), and a resume of it would have started over inside it."""
    rd = _run(tmp_path, [_row(0)])
    assert not rd.collected and rd.has_population and rd.population() == []
    (rd.path / "population.jsonl").unlink()
    (rd.path / "checkpoints").rmdir()
    opened = RunDir.open(rd.path)
    assert opened.collected and not opened.has_population
    assert [r["generation"] for r in opened.metrics()] == [0]
    with pytest.raises(RunDirError, match=r"keeps no population \(population.jsonl\)"):
        opened.population()
    with pytest.raises(RunDirError, match="is a collected run .*cannot be resumed; retrain it with gaitforge train"):
        opened.lock()
    for name in ("config.yaml", "metrics.csv"):  # what every run keeps
        (rd.path / name).rename(rd.path / f"{name}.away")
        with pytest.raises(RunDirError, match=f"is missing {name}"):
            RunDir.open(rd.path)
        (rd.path / f"{name}.away").rename(rd.path / name)


def test_the_reader_parses_a_run_names_its_best_body_and_its_policy_files(tmp_path):
    """RunData, the one reader after training: the tables as numbers, the best body and where it came from (the
    champion when best/champion.json says so), the generations' fittest, and a one-line error for what is missing."""
    from gaitforge.body.genome import Genome
    from gaitforge.errors import UserError
    from gaitforge.run.config import resolve
    from gaitforge.run.store import RunData

    cfg = resolve("tiny", None, [])
    rd = RunDir.create(tmp_path / "run", cfg.to_dict(), "tiny")
    rd.unlock()
    plan = cfg.body.body_plan()
    bodies = [Genome.default(plan), Genome(Genome.default(plan).scales * 1.1, plan)]
    for gen in (0, 1):
        recs = [{"generation": gen, "id": 2 * gen + k, "parents": [], "genome": g.to_dict(), "fitness": float(k + gen),
                 "elite": False, "episodes": 1, "reached_goal": 0} for k, g in enumerate(bodies)]
        rd.append_generation(dict(zip(METRIC_COLUMNS, _row(gen))), recs, {**recs[1], "genome": bodies[1].to_dict()})
    run = RunData(rd.path)
    assert run.steps == 800 and run.generations == [0, 1] and run.preset == "tiny" and run.status == "running"
    assert run.best_genome().genome == bodies[1] and run.best_genome().fitness == 2.0  # the last history record
    assert run.generation_best(0).genome == bodies[1] and run.generation_best(0).ident == 1
    bodies[0].save(rd.path / "best" / "genome.json")
    (rd.path / "best" / "champion.json").write_text("{}")
    assert RunData(rd.path).best_genome().title == "champion, end of run"
    with pytest.raises(UserError, match="has no generation 7 .generations: 0..1."):
        run.generation_best(7)
    with pytest.raises(UserError, match=r"has no trained policy yet \(no best/policy.zip\)"):
        run.policy_files()
    (rd.path / "best" / "policy.zip").write_bytes(b"")
    assert run.policy_files() == (rd.path / "best" / "policy.zip", None, "final policy")


# ------------------------------------------------------------------ RunFiles: the study pages' reader

def _committed(name: str):
    from pathlib import Path

    return Path(__file__).resolve().parents[2] / "results" / "worlds" / name


def test_run_files_reads_a_collected_runs_small_files():
    from gaitforge.run.store import RunFiles

    f = RunFiles.read(_committed("biped-s0"))
    assert (f.name, f.arm, f.seed_of_name) == ("biped-s0", "biped", 0)
    assert f.config["body"]["plan"] == "biped" and f.meta["format"] == "gaitforge.run"
    assert f.steps == f.metrics[-1]["steps"] == 5_000_000 and isinstance(f.steps, int)
    assert f.wall_s == f.metrics[-1]["wall_time"] > 0
    assert f.last_lesson == max(x["lesson"] for x in f.lessons) >= 1
    assert f.last_lesson_step == next(x["step"] for x in f.lessons if x["lesson"] == f.last_lesson) > 0
    assert 0.0 <= f.doc("eval-near.json")["arrivals"] <= 1.0
    assert f.doc("best/genome.json")["format"] == "gaitforge.genome"
    assert f.doc("no-such.json") is None and f.records("map/archive.jsonl") == []


@pytest.mark.parametrize("damage, message", [
    (lambda d: (d / "metrics.csv").unlink(), "is missing metrics.csv"),
    (lambda d: (d / "run.json").write_text("[1, 2"), "run.json"),
    (lambda d: (d / "lessons.json").write_text('{"lessons": 5}'), "is not a lessons table"),
])
def test_run_files_refuses_a_damaged_folder_in_one_line(tmp_path, damage, message):
    import shutil

    from gaitforge.errors import UserError
    from gaitforge.run.store import RunFiles

    d = tmp_path / "biped-s0"
    shutil.copytree(_committed("biped-s0"), d)
    damage(d)
    with pytest.raises(UserError, match=message) as e:
        RunFiles.read(d)
    assert "\n" not in str(e.value)


def test_run_files_names_a_corrupt_document(tmp_path):
    import shutil

    from gaitforge.errors import UserError
    from gaitforge.run.store import RunFiles

    d = tmp_path / "biped-s0"
    shutil.copytree(_committed("biped-s0"), d)
    (d / "eval-near.json").write_text("{not json")
    f = RunFiles.read(d)
    with pytest.raises(UserError, match="eval-near.json is unreadable"):
        f.doc("eval-near.json")
