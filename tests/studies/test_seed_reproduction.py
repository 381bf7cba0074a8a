"""``gaitforge collect --population --gait`` and ``gaitforge results`` on a results folder made from one real tiny run.

No training here beyond the session's shared tiny run (conftest): its directory is copied
three times and turned into a small but real seed-reproduction folder (presets, seeds,
actuation, lessons and status edited with the run store's own API), collected by the
script, and rendered into a RESULTS.md that the tests read back.
"""

import json
import re
import shutil
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
import yaml
from cli_process import run_gaitforge


from gaitforge import commands
from gaitforge.body.genome import Genome
from gaitforge.body.plans.quadruped import placement
from gaitforge.cli import main
from gaitforge.errors import UserError
from gaitforge.studies import seed_reproduction
from gaitforge.report.runs import SEED_TABLE2
from gaitforge.run.store import RunDir

#: every test reads a seed run trained for the module (seed_tiny_run), made once on one worker (the group)
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("seed_reproduction")]

ROOT = Path(__file__).resolve().parents[2]
SMALL = {"run.json", "config.yaml", "metrics.csv", "lessons.json", "population.jsonl", "best/genome.json",
         "best/body.xml", "best/history.jsonl"}
#: run name -> (preset, config edits, status, lessons entered as (lesson, step), keep generations 0..G or None)
RUNS = {
    "seed-model2-joint_motor-s0": ("seed-model2", {}, "finished", [(1, 0), (2, 800), (3, 1600)], None),
    "seed-model2-joint_motor-s1": ("seed-model2", {"seed": 1}, "finished", [(1, 0), (2, 1200)], None),
    "seed-model4-limb_torque-s0": ("seed-model4", {"body": {"actuation": "limb_torque", "torque_multiplier": 500.0},
                                                   "ga": {"mutate": False}}, "running", [(1, 0)], 2),
}


@pytest.fixture(scope="module", autouse=True)
def results_command():
    """Register ``results`` on the real ``gaitforge`` parser if commands.py does not yet."""
    orig = commands.add_commands

    def add(sub):
        orig(sub)
        if "results" not in sub.choices:
            seed_reproduction.add_results_commands(sub)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(commands, "add_commands", add)
        yield


def _deep_update(d, over):
    for k, v in over.items():
        if isinstance(v, dict):
            _deep_update(d[k], v)
        else:
            d[k] = v


def _collect(src, dest):
    """Every run folder of ``src`` collected into ``dest`` with its population and a finished run's gait."""
    runs = sorted(src.glob("*/")) or [src]
    return run_gaitforge("collect", "--population", "--gait", *runs, "--out", dest, cwd=ROOT)


@pytest.fixture(scope="module")
def seed_tiny_run(run_cli, tmp_path_factory):
    """The tiny preset's sizes under the seed's system (preset 'seed'): what the reproduction's runs are."""
    out = tmp_path_factory.mktemp("seed_tiny") / "tiny"
    run_cli("train", "--preset", "seed", "--steps", "2000", "--set", "population=4", "--set", "round_steps=400",
            "--set", "checkpoint_every=1", "--set", "task.max_episode_steps=100", "--set",
            "curriculum.min_lesson_length=4", "--set", "curriculum.window=4", "--out", out, "--no-progress",
            check=True)
    return out


@pytest.fixture(scope="module")
def collected(seed_tiny_run, tmp_path_factory):
    """(runs folder with full run dirs, collected results folder)."""
    tiny_run = seed_tiny_run
    base = tmp_path_factory.mktemp("repro")
    runs = base / "runs"
    for name, (preset, edits, status, lessons, keep) in RUNS.items():
        d = runs / name
        shutil.copytree(tiny_run, d, ignore=shutil.ignore_patterns("play.mp4"))
        rd = RunDir(d)
        cfg = rd.config()
        edits = {("search" if k == "ga" else k): ({"ga": v} if k == "ga" else v) for k, v in edits.items()}
        _deep_update(cfg, edits)
        (d / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
        if keep is not None:
            rd.truncate_to(keep)
        meta = rd.meta()
        meta.update(preset=preset, status=status)
        if status != "finished":
            meta.pop("finished_at", None)
        rd.write_meta(meta)
        rd.write_lessons([{"lesson": les, "step": s, "generation": s // 400, "goal_rate": 0.0 if s else None}
                          for les, s in lessons])
    dest = base / "results"
    p = _collect(runs, dest)
    assert p.returncode == 0, p.stderr
    return runs, dest


@pytest.fixture(scope="module")
def page(collected):
    """(RESULTS.md path, its text) from ``gaitforge results`` on the collected folder."""
    _, dest = collected
    out = dest.parent / "docs" / "RESULTS.md"
    assert main(["results", str(dest), "--out", str(out)]) == 0
    return out, out.read_text()


def _files(d: Path) -> set[str]:
    return {str(p.relative_to(d)) for p in d.rglob("*") if p.is_file()}


def test_collect_copies_only_the_small_files_and_is_idempotent(collected):
    runs, dest = collected
    assert sorted(x.name for x in dest.iterdir()) == sorted(RUNS)
    for name, (_, _, status, _, _) in RUNS.items():
        # a finished run also gets its gait (the final policy replayed by `gaitforge gait`); a run with a policy
        # keeps it (without the optimiser's state, so its bytes differ), that anyone may judge it again
        policy = {"best/policy.zip", "best/vecnormalize.pkl"} if (runs / name / "best" / "policy.zip").is_file() else set()
        assert _files(dest / name) == SMALL | policy | ({"gait.json"} if status == "finished" else set()), name
        for f in SMALL:
            assert (dest / name / f).read_bytes() == (runs / name / f).read_bytes(), (name, f)
    assert any((runs / n / "best" / "policy.zip").is_file() for n in RUNS)
    before = {n: _files(dest / n) for n in RUNS}
    gaits = {n: (dest / n / "gait.json").read_bytes() for n in RUNS if (dest / n / "gait.json").exists()}
    p = _collect(runs, dest)
    assert p.returncode == 0, p.stderr
    assert {n: _files(dest / n) for n in RUNS} == before
    assert {n: (dest / n / "gait.json").read_bytes() for n in gaits} == gaits  # not recomputed, same bytes
    p = _collect(runs.parent / "no-such-folder", dest)
    assert p.returncode == 2 and "no-such-folder" in p.stderr and "Traceback" not in p.stderr


def _section(text: str, heading: str) -> str:
    start = text.index(heading + "\n")
    nxt = re.search(r"^#{1,3} ", text[start + len(heading) + 1:], re.MULTILINE)
    return text[start:start + len(heading) + 1 + (nxt.start() if nxt else len(text))]


def _md_table(section: str) -> tuple[list[str], list[list[str]]]:
    lines = [ln for ln in section.splitlines() if ln.startswith("|")]
    cells = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in lines]
    return cells[0], cells[2:]


def _steps_in_lessons(dest: Path, name: str) -> dict[int, int]:
    entered = {x["lesson"]: x["step"] for x in json.loads((dest / name / "lessons.json").read_text())["lessons"]}
    return {i: entered[i + 1] - entered[i] for i in entered if i + 1 in entered}


def test_table2_shows_the_seeds_numbers_beside_ours_from_lessons_json(collected, page):
    _, dest = collected
    _, text = page
    head, rows = _md_table(_section(text, "### joint_motor"))
    by_lesson = {r[0]: r for r in rows}
    assert [r[0] for r in rows][:5] == ["1", "2", "3", "4", "5"]
    for k, model in enumerate(seed_reproduction.MODELS):
        seed_col, ours_col = 1 + 2 * k, 2 + 2 * k
        assert head[seed_col].endswith(": seed") and head[ours_col] == "ours"
        for les, v in enumerate(SEED_TABLE2[model], start=1):
            assert by_lesson[str(les)][seed_col] == ("not reached" if v is None else f"{v:,}")
    # the step lesson 5 was entered (running totals of Table 2, SPEC 6's reading): model 1 at
    # 1,100,000, model 2 at 745,000, model 3 at 535,000, model 4 at 1,055,000
    last = rows[-1]
    assert "lesson 5 entered" in last[0]
    assert [last[1], last[3], last[5], last[7]] == ["1,100,000", "745,000", "535,000", "1,055,000"]

    # ours, model 2 (two seeds), recomputed from the collected lessons.json files
    s0 = _steps_in_lessons(dest, "seed-model2-joint_motor-s0")
    s1 = _steps_in_lessons(dest, "seed-model2-joint_motor-s1")
    a, b = s0[1], s1[1]
    assert by_lesson["1"][4] == f"{(a + b) // 2:,} ({min(a, b):,}–{max(a, b):,})"
    assert 2 in s0 and 2 not in s1
    assert by_lesson["2"][4] == f"{s0[2]:,}, 1/2 passed"
    assert by_lesson["3"][4] == "not passed (0/2)"
    assert by_lesson["5"][4] == "not reached (0/2)" and last[4] == "not reached (0/2)"
    for les in "12345":  # no runs of models 1, 3 or 4 with joint motors
        assert by_lesson[les][2] == by_lesson[les][6] == by_lesson[les][8] == "–"

    # limb_torque: only model 4, unfinished and still in lesson 1: marked as able to change
    _, rows = _md_table(_section(text, "### limb_torque"))
    assert rows[0][8] == "not passed (0/1)*" and rows[0][4] == "–"


def test_header_counts_runs_and_marks_the_unfinished(page):
    _, text = page
    found = _section(text, "## What was found")
    assert "**3 runs**" in found and "2 finished, **1 unfinished**" in found
    assert "Cells (model × actuation mode) with runs: 2 of 8" in found and "with 1–2 seeds each" in found
    head, rows = _md_table(found.split("Unfinished runs")[1])
    assert head[:3] == ["run", "status", "steps done"]
    assert rows == [["`seed-model4-limb_torque-s0`", "running", "1,200", "2,000", "3"]]
    assert "`seed-model4-limb_torque-s0` (unfinished)" in text


def test_body_measurements_come_from_the_genomes(collected, page):
    _, dest = collected
    _, text = page
    c = _section(text, "### (c) Evolved bodies: \"one large pair of legs\", vestigial tail, taller as T grows")
    for name in RUNS:
        hist = [json.loads(x) for x in (dest / name / "best" / "history.jsonl").read_text().splitlines()]
        last = max(hist, key=lambda r: r["generation"])
        g = Genome.from_dict(last["genome"])
        row = next(ln for ln in c.splitlines() if ln.startswith(f"| `{name}`"))
        cells = [x.strip() for x in row.strip("|").split("|")]
        assert cells[4] == str(last["generation"])
        assert cells[13] == f"{placement(g.scales).torso_height:.2f}"
    assert "torso height (m)" in c


def test_every_referenced_image_exists_and_is_a_picture(page):
    out, text = page
    refs = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text) + re.findall(r'<img src="([^"]+)"', text)
    assert len(refs) == 2 + 1 + len(RUNS)  # curves per mode, the default body, one body per run
    assert {"results/curves_joint_motor.png", "results/curves_limb_torque.png"} <= set(refs)
    for ref in refs:
        p = out.parent / ref
        assert p.is_file(), ref
        img = iio.imread(p)
        assert img.ndim == 3 and img.shape[0] >= 200 and img.shape[1] >= 200, (ref, img.shape)
        assert float(np.asarray(img[..., :3], float).std()) > 10.0, ref  # not a blank frame


def test_gaits_come_from_gait_json_and_human_notes_survive_a_rebuild(collected, page):
    _, dest = collected
    out, text = page
    d = _section(text, "### (d) Gaits: \"spin (yaw or roll) rather than step; the unmutated body slithers\"")
    _, rows = _md_table(d)
    by_run = {r[0].split("`")[1]: r for r in rows}
    assert set(by_run) == set(RUNS)
    for name, (_, _, status, _, _) in RUNS.items():
        row = by_run[name]
        if status != "finished":
            assert row[1] == "no gait.json"
            continue
        g = json.loads((dest / name / "gait.json").read_text())
        assert row[1].startswith(f"**{g['label']}**")
        assert row[2] == f"{g['metrics']['speed_mps']:.2f}" and row[3] == f"{g['metrics']['yaw_rate_dps']:.0f}"
        assert row[6] == f"{g['metrics']['duty_factor']:.2f}"
    # no finished limb_torque or model-4 run has a gait here: those verdicts say so, they do not guess
    assert "Limb-torque gaits spin rather than step\": **not measured yet**" in d
    assert "The unmutated body slithers\": **not measured yet**" in d
    assert seed_reproduction.VERDICT_PLACEHOLDER in d
    mine = "Watched 2 videos: model 2 steps, it does not spin."
    edited = text.replace(seed_reproduction.VERDICT_PLACEHOLDER, mine)
    other = out.parent / "EDITED.md"
    other.write_text(edited)
    assert main(["results", str(dest), "--out", str(other)]) == 0
    again = other.read_text()
    assert mine in again and seed_reproduction.VERDICT_PLACEHOLDER not in again
    assert (out.parent / "edited" / "curves_joint_motor.png").is_file()


def test_gait_verdicts_count_the_labels(collected, tmp_path):
    """Edited gait.json files (a limb_torque run that spins, a model-4 run that slithers) turn into verdicts."""
    _, dest = collected
    src = tmp_path / "src"
    shutil.copytree(dest, src)
    g = json.loads((src / "seed-model2-joint_motor-s0" / "gait.json").read_text())
    lt = src / "seed-model4-limb_torque-s0"  # model 4, limb_torque
    g2 = dict(g, label="spins", labels={"spins": 2, "steps": 1}, metrics=dict(g["metrics"], yaw_rate_dps=120.0))
    (lt / "gait.json").write_text(json.dumps(g2))
    out = tmp_path / "R.md"
    assert main(["results", str(src), "--out", str(out)]) == 0
    d = _section(out.read_text(), "### (d) Gaits: \"spin (yaw or roll) rather than step; the unmutated body slithers\"")
    assert "Limb-torque gaits spin rather than step\": holds** in our runs: of 1 limb_torque run, 1 spins" in d
    assert "mean yaw rate 120 °/s" in d
    assert "The unmutated body slithers\": does not hold** in our runs: of 1 model-4 run" in d
    (lt / "gait.json").write_text("{broken")
    with pytest.raises(UserError, match="gait.json is unreadable"):
        seed_reproduction.build_results(src, out)


@pytest.mark.parametrize("how", ["missing", "empty", "a single run", "a stray folder", "corrupt run.json",
                                 "bad metrics", "not .md"])
def test_bad_input_exits_2_with_one_line(collected, tmp_path, capsys, how, one_line_error):
    _, dest = collected
    src = tmp_path / "src"
    out = tmp_path / "docs" / "RESULTS.md"
    if how == "missing":
        line = one_line_error(["results", src, "--out", out])
        assert "does not exist" in line
    elif how == "empty":
        src.mkdir()
        assert "holds no run folders" in one_line_error(["results", src, "--out", out])
    elif how == "a single run":
        assert "is a single run" in one_line_error(["results", dest / next(iter(RUNS)), "--out", out])
    else:
        shutil.copytree(dest, src)
        run = src / next(iter(RUNS))
        if how == "a stray folder":
            (src / "notes").mkdir()
            assert "is not a gaitforge run" in one_line_error(["results", src, "--out", out])
        elif how == "corrupt run.json":
            (run / "run.json").write_text("{not json")
            assert "run.json is unreadable" in one_line_error(["results", src, "--out", out])
        elif how == "bad metrics":
            with open(run / "metrics.csv", "a") as f:
                f.write(",".join(["9", "banana"] + ["1"] * 13) + "\n")  # a whole row, not a number
            assert "metrics.csv" in one_line_error(["results", src, "--out", out])
        else:
            assert ".md" in one_line_error(["results", src, "--out", tmp_path / "RESULTS.html"])
    assert not out.exists()


def _recast(run: Path, preset: str, torque: float, last_entered: int | None, n_lessons: int):
    """Make a collected run folder a run of `preset` at T = `torque` that entered the last lesson at a step."""
    rd = RunDir(run)
    meta = rd.meta()
    meta["preset"] = preset
    rd.write_meta(meta)
    cfg = rd.config()
    cfg["body"]["torque_multiplier"] = torque
    (run / "config.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    les = [{"lesson": 1, "step": 0, "generation": 0, "goal_rate": None}]
    if last_entered is not None:
        les.append({"lesson": n_lessons - 1, "step": last_entered, "generation": 1, "goal_rate": 0.0})
    rd.write_lessons(les)


def test_verdicts_on_learning_speed_follow_the_lesson_steps(collected, tmp_path):
    """(a) and (b) say 'holds' / 'does not hold' from lessons.json, with the numbers they compared."""
    _, dest = collected
    src = tmp_path / "src"
    shutil.copytree(dest, src)
    n = len(seed_reproduction.load_runs(src)[0].data.cfg.lesson_list())
    s0, s1 = src / "seed-model2-joint_motor-s0", src / "seed-model2-joint_motor-s1"
    _recast(s0, "seed-model2", 250.0, 3000, n)
    _recast(s1, "seed-model3", 500.0, 1000, n)
    a = seed_reproduction.verdict_a(seed_reproduction.load_runs(src), ["joint_motor"])
    assert f"**joint_motor: holds**: lesson {n - 1} entered at T = 250: 3,000 (1/1), T = 500: 1,000 (1/1)" in a
    assert "(only 2 of 3 models have runs)" in a
    _recast(s0, "seed-model2", 250.0, 500, n)  # the lower T now gets there first
    a = seed_reproduction.verdict_a(seed_reproduction.load_runs(src), ["joint_motor"])
    assert "**joint_motor: does not hold**" in a
    _recast(s0, "seed-model4", 500.0, None, n)  # no mutation, never entered
    b = seed_reproduction.verdict_b(seed_reproduction.load_runs(src), ["joint_motor", "limb_torque"])
    assert f"**joint_motor: holds**: model 3 entered lesson {n - 1} at 1,000 (1/1); model 4 never did (0/1)." in b
    assert ("**limb_torque**: not measured yet (needs finished runs of both model 3 and model 4) "
            "(1 unfinished run of this mode not counted)." in b)
    _recast(s0, "seed-model4", 500.0, 4000, n)
    b = seed_reproduction.verdict_b(seed_reproduction.load_runs(src), ["joint_motor"])
    assert "against 4,000 without (1/1), 4.0× the steps (the seed: 535,000 against 1,055,000, 2.0×)" in b


def test_body_verdicts_count_the_runs_from_their_populations(collected):
    _, dest = collected
    runs = seed_reproduction.load_runs(dest)
    c = seed_reproduction.verdict_c(runs, ["joint_motor", "limb_torque"])
    jm = [r for r in runs if r.mode == "joint_motor"]  # both model 2, mutated
    facts = [seed_reproduction.population_facts(r) for r in jm]
    big = sum(max(f.radius_ratio, 1 / f.radius_ratio) >= seed_reproduction.LARGE_PAIR_RATIO for f in facts)
    short = sum(f.tail_len < seed_reproduction.SHRUNK_TAIL for f in facts)
    assert f"in {big} of 2 mutated runs one pair's radius is ≥ 1.5× the other's" in c
    assert f"in {short} of 2 the tail is shorter than 0.8 of the default" in c
    assert ", ".join(f"{f.tail_len:.2f}" for f in facts) in c
    assert "**joint_motor, taller as T grows**: not measured yet (one T only)." in c
    assert ("**limb_torque**: not measured yet (no finished mutated run) (1 unfinished run of this mode not "
            "counted)." in c)  # model 4, unfinished, only there


def test_the_seed_presets_best_body_is_the_fittest_with_no_champion(seed_tiny_run):
    """The seed's system keeps best/ as it was: the fittest body of the last generation, picked by no extra episodes."""
    import json

    assert not (seed_tiny_run / "best" / "champion.json").exists()
    last = json.loads((seed_tiny_run / "best" / "history.jsonl").read_text().splitlines()[-1])
    assert json.loads((seed_tiny_run / "best" / "genome.json").read_text())["sections"] == last["genome"]["sections"]
