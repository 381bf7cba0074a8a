"""``gaitforge eval --bodies``, ``--course`` and ``--morph``: many bodies, goals in a row, a body changing shape."""

import json

import numpy as np
import pytest

from gaitforge.body.genome import Genome, repair, sample_mutated_default
from gaitforge.body.plan import get_plan
from gaitforge.analysis.bodies import evaluate_bodies, train_distance, trained_genomes
from gaitforge.analysis.evaluate import evaluate
from gaitforge.run.store import RunData


def _write_bodies(folder, genomes):
    folder.mkdir()
    for i, g in enumerate(genomes):
        g.save(folder / f"b{i}.json")
    return folder


def test_bodies_agree_number_for_number_with_single_body_evals(tiny_run, tmp_path):
    genomes = [sample_mutated_default(np.random.default_rng(s)) for s in range(3)]
    folder = _write_bodies(tmp_path / "set", genomes)
    doc = evaluate_bodies(tiny_run, str(folder), seed=5, episodes=3, goal_distance=4.0, progress=False)
    assert doc["n_bodies"] == 3 and [r["name"] for r in doc["bodies"]] == ["b0", "b1", "b2"]
    for row, f in zip(doc["bodies"], sorted(folder.glob("*.json"))):
        one = evaluate(tiny_run, body=str(f), seed=5, episodes=3, goal_distance=4.0)
        for k in ("arrivals", "falls", "fall_kinds", "median_time_to_goal_s", "speed_to_goal_mps", "torso_height_rel",
                  "tilt_deg", "label"):
            assert row[k] == one[k], k
        assert sum(one["fall_kinds"].values()) == round(one["falls"] * 3)  # each fall is of one kind
    assert doc["fall_kinds"] == {k: sum(r["fall_kinds"][k] for r in doc["bodies"]) for k in doc["fall_kinds"]}
    assert evaluate_bodies(tiny_run, str(folder), seed=5, episodes=3, goal_distance=4.0, progress=False,
                           jobs=2) == doc  # worker processes give the same figures
    arr = np.array([r["arrivals"] for r in doc["bodies"]])
    assert doc["walked"] == np.mean(arr >= 0.8) and doc["median_arrivals"] == np.median(arr)
    # random:N is the set gaitforge body --random N --seed S writes, in order
    rnd = evaluate_bodies(tiny_run, "random:2", seed=9, episodes=1, progress=False)
    rng = np.random.default_rng(9)
    assert [r["genome"] for r in rnd["bodies"]] == [sample_mutated_default(rng).to_dict() for _ in range(2)]


def test_the_zero_shot_distance_is_zero_for_a_trained_body_and_grows_with_a_perturbation(tiny_run):
    run = RunData(tiny_run)
    trained = trained_genomes(run)
    g = Genome.from_dict(run.population[-1]["genome"])
    assert train_distance(trained, g) == 0.0
    rng = np.random.default_rng(0)
    noise = rng.standard_normal(g.scales.shape)
    d = [train_distance(trained, repair(Genome(np.clip(g.scales * np.exp(s * noise), 1 / 9, 3))))
         for s in (0.05, 0.2, 0.5)]
    assert 0 < d[0] < d[1] < d[2]


def test_eval_bodies_writes_the_json_and_the_zero_shot_figure(tiny_run, tmp_path, run_cli):
    out = tmp_path / "zs.json"
    p = run_cli("eval", tiny_run, "--bodies", "random:3", "--episodes", "1", "--json", out, "--no-progress",
                check=True)
    doc = json.loads(out.read_text())
    assert "walked" in doc and doc["n_bodies"] == 3 and "walked (>= 80 % arrivals)" in p.stdout
    png = out.with_suffix(".png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000


def test_time_limit_scales_with_the_distance_beyond_the_lessons(tiny_run):
    # tiny: every lesson ends at 100 control steps (4 s); the farthest lesson's goal is 25 m away, radius 6 m: 100
    # steps for 19 m of walking, so 100 m (94 m to walk) gets ceil(100 * 94 / 19) = 495 steps
    assert evaluate(tiny_run, episodes=1, goal_distance=15)["time_limit_s"] == pytest.approx(4.0)
    assert evaluate(tiny_run, episodes=1, goal_distance=100)["time_limit_s"] == pytest.approx(495 * 0.04)
    assert evaluate(tiny_run, episodes=1, goal_distance=100, time_limit=3)["time_limit_s"] == pytest.approx(3.0)


@pytest.fixture(scope="module")
def near_run(train_once):
    """A tiny run whose only lesson's goal lies inside its radius: every goal is reached at the first step."""
    return train_once("tiny-near", "--preset", "tiny", "--set",
                      "curriculum.lessons=[{distance: 2, angle: 0, radius: 6, threshold: 0.8, time_limit: 0}]")[0]


@pytest.mark.slow
def test_a_course_moves_the_goal_when_it_is_reached(near_run, tiny_run):
    doc = evaluate(near_run, episodes=3, course=5, goal_distance=2.0)
    assert doc["courses_completed"] == 1.0 and doc["waypoints_reached_mean"] == 5.0
    assert all(c["duration_s"] == pytest.approx(5 * 0.04) for c in doc["per_course"])  # a goal a step
    far = evaluate(tiny_run, episodes=2, course=3)  # an untrained policy: no course completed
    assert far["courses_completed"] == 0.0 and far["waypoints_reached_mean"] < 3
    assert far == evaluate(tiny_run, episodes=2, course=3)


def test_a_morph_is_told_to_the_policy_and_ends_in_the_second_body(tiny_run, tmp_path):
    from gaitforge.analysis.gait import morph_genome

    a, b = Genome.default(), sample_mutated_default(np.random.default_rng(3))
    assert morph_genome(a, b, 0.0) == a and morph_genome(a, b, 1.0) == repair(b)
    fa, fb = tmp_path / "a.json", tmp_path / "b.json"
    a.save(fa)
    b.save(fb)
    doc = evaluate(tiny_run, body=str(fa), morph=str(fb), morph_seconds=1.0, episodes=2, goal_distance=3.0)
    assert doc["morph_to"] == b.to_dict() and doc["morph_seconds"] == 1.0 and doc["arrivals"] == 1.0


def _hexapod_genome(path):
    Genome.default(get_plan("hexapod")).save(path)
    return path


def _invalid_genome(path):
    bad = Genome.default().to_dict()
    bad["sections"]["front_lower_leg"] = [1.0, 2.5, 1.0]
    path.write_text(json.dumps(bad))
    return path


def test_bad_bodies_course_and_morph_input_is_one_line_and_runs_nothing(tiny_run, tmp_path, one_line_error):
    empty = tmp_path / "empty"
    empty.mkdir()
    hexa = _hexapod_genome(tmp_path / "hexa.json")
    bad = _invalid_genome(tmp_path / "bad.json")
    mixed = _write_bodies(tmp_path / "mixed", [Genome.default()])
    _invalid_genome(mixed / "zz.json")
    ok = tmp_path / "ok.json"
    Genome.default().save(ok)
    cases = [
        (["--bodies", empty], "holds no genome files"),
        (["--bodies", tmp_path / "missing"], "no such file or folder"),
        (["--bodies", tmp_path / "nothing.jsonl"], "no such file or folder"),
        (["--bodies", "random:0"], "N must be >= 1"),
        (["--bodies", "random:-3"], "N must be >= 1"),
        (["--bodies", "random:x"], "random:N needs a whole number"),
        (["--bodies", "random:2", "--jobs", "0"], "--jobs must be >= 1"),
        (["--jobs", "2"], "go with --bodies"),
        (["--bodies", mixed], "zz: invalid genome, violates: equal_leg_length"),
        (["--course", "0"], "--course must be a whole number of goals >= 1"),
        (["--course", "3", "--bodies", "random:2"], "go one at a time"),
        (["--morph", f"{ok}:{tmp_path / 'missing.json'}"], "--morph"),
        (["--morph", f"{tmp_path / 'missing.json'}:{ok}"], "--morph"),  # either end is named by its flag
        (["--morph", f"{ok}:{tmp_path / 'missing.json'}"], "cannot read"),
        (["--morph", f"{ok}:{hexa}"], "a genome of body plan 'hexapod'"),
        (["--morph", f"{hexa}:{ok}"], "--morph"),
        (["--morph", f"{ok}:{bad}"], "violates: equal_leg_length"),
        (["--morph", f"{ok}"], "expected A.json:B.json"),
        (["--morph", f"{ok}:{ok}", "--morph-seconds", "0"], "--morph-seconds must be"),
        (["--goal-distance", "-3", "--bodies", "random:2"], "--goal-distance must be a finite number > 0"),
    ]
    hexa_dir = _write_bodies(tmp_path / "hexdir", [Genome.default(get_plan("hexapod"))])
    cases.append((["--bodies", hexa_dir], "a genome of body plan 'hexapod'"))
    before = sorted(p.name for p in tiny_run.iterdir())
    for args, needle in cases:
        line = one_line_error(["eval", tiny_run, *args, "--json", tmp_path / "out.json"])
        assert needle in line, (args, line)
    assert not (tmp_path / "out.json").exists() and sorted(p.name for p in tiny_run.iterdir()) == before


def test_the_genome_ablation_feeds_the_trained_mean_and_changes_only_those_columns(tiny_run):
    from gaitforge.analysis.bodies import genome_blind
    from gaitforge.task.walk import genome_features, observation_structure

    run = RunData(tiny_run)
    seen = []
    blind, which = genome_blind(run, (lambda o: seen.append(o) or np.zeros(33), "final policy"))
    obs = np.arange(140, dtype=np.float32)
    blind(obs)
    cols = observation_structure(run.cfg.body.body_plan())["genome"]
    mean = np.mean([genome_features(Genome.from_dict(r["genome"])) for r in run.population], axis=0)
    np.testing.assert_allclose(seen[0][cols], mean, rtol=1e-6)
    keep = np.ones(140, bool)
    keep[cols] = False
    np.testing.assert_array_equal(seen[0][keep], obs[keep])
    assert "mean" in which and obs[cols][0] == cols.start  # the caller's array is left alone
    doc = evaluate_bodies(tiny_run, "random:2", episodes=1, genome_obs="mean", progress=False)
    assert doc["genome_obs"] == "mean" and doc["n_bodies"] == 2
