"""``gaitforge generalisation-results``: the generalisation page from run folders and their eval/ JSON."""

from __future__ import annotations

import json
import shutil

import numpy as np

from gaitforge.analysis.bodies import evaluate_bodies
from gaitforge.analysis.evaluate import evaluate
from gaitforge.studies.generalisation import build_generalisation


def _judged(tiny_run, dest, name):
    """A copy of the tiny run as results/generalisation/NAME with small evaluations in eval/."""
    run = dest / name
    shutil.copytree(tiny_run, run, ignore=shutil.ignore_patterns("checkpoints", "tb", "*.lock"))
    e = run / "eval"
    e.mkdir()
    docs = {"best": evaluate(run, episodes=2, goal_distance=3.0), "default": evaluate(run, body="default", episodes=2),
            "far100": evaluate(run, episodes=1, goal_distance=100, goal_angle=180),
            "course10": evaluate(run, episodes=2, course=2),
            "morph": evaluate(run, body="default", morph="best", morph_seconds=1.0, episodes=1),
            "bodies": evaluate_bodies(run, "random:3", seed=1000, episodes=1, progress=False),
            "bodies-blind": evaluate_bodies(run, "random:3", seed=1000, episodes=1, progress=False,
                                            genome_obs="mean")}
    for k, d in docs.items():
        (e / f"{k}.json").write_text(json.dumps(d))
    return docs


def test_the_page_gives_each_arm_its_medians_and_each_run_its_row(tiny_run, tmp_path, run_cli):
    res = tmp_path / "results"
    res.mkdir()
    a = _judged(tiny_run, res, "armA-s0")
    shutil.copytree(res / "armA-s0", res / "armA-s1")  # a second seed: the same run, judged alike
    # a ceiling: the first of the random bodies trained alone, judged on the goals it has in bodies.json
    body = a["bodies"]["bodies"][0]["genome"]
    ceil = res / "ceiling-s0"
    run_cli("train", "--preset", "tiny", "--set", f"start_body={json.dumps(body)}", "--set", "search.ga.mutate=false",
            "--out", ceil, "--no-progress", check=True)
    (ceil / "eval").mkdir()
    (ceil / "body.json").write_text(json.dumps(body))
    own = evaluate(ceil, body=str(ceil / "body.json"), episodes=1, seed=1000)
    (ceil / "eval" / "own.json").write_text(json.dumps(own))
    (res / "NOTES.md").write_text("## What did not work\n\nA hand-written note.\n")
    out = build_generalisation(res, tmp_path / "docs" / "GENERALISATION.md", log=lambda *_: None)
    text = out.read_text()
    assert "| `armA` | 2 |" in text and "`armA-s0`" in text and "`armA-s1`" in text
    assert "A hand-written note." in text
    assert "## Ceilings" in text and "| `ceiling-s0` |" in text and "| `ceiling` |" not in text  # not an arm
    row = next(line for line in text.splitlines() if line.startswith("| `ceiling-s0` |"))
    assert f"| {100 * own['arrivals']:.0f} % |" in row
    assert f"{100 * a['bodies']['bodies'][0]['arrivals']:.0f} %" in row.split("|")[4]
    png = tmp_path / "docs" / "generalisation" / "zero_shot.png"
    assert png.read_bytes()[:4] == b"\x89PNG" and "generalisation/zero_shot.png" in text
    # the arm's best-body cell is the seeds' median (both seeds are the same run: that figure itself)
    assert f"| {100 * a['best']['arrivals']:.0f} % |" in text or f"{100 * a['best']['arrivals']:.0f} % (" in text
    again = build_generalisation(res, tmp_path / "docs" / "GENERALISATION.md", log=lambda *_: None).read_text()
    assert again == text and np.isfinite(a["bodies"]["walked"])


def test_an_empty_results_folder_gives_a_page_that_says_so(tmp_path):
    out = build_generalisation(tmp_path / "none", tmp_path / "G.md", log=lambda *_: None)
    assert "No run in" in out.read_text()


def test_an_arm_row_names_its_action_noise_and_the_target_speed_reward_weights_and_training_it_changes(tiny_run,
                                                                                                      tmp_path):
    import yaml

    res = tmp_path / "results"
    res.mkdir()
    _judged(tiny_run, res, "armA-s0")
    shutil.copytree(res / "armA-s0", res / "armB-s0")
    cfg = yaml.safe_load((res / "armB-s0" / "config.yaml").read_text())
    cfg["ppo"]["log_std_init"] = -1.6
    cfg["task"]["rewards"]["upright"] = 1.0
    cfg["task"]["target_speed"] = 0.7
    cfg["ppo"]["anneal_lr"] = True
    cfg["ppo"]["genome_film"] = True
    cfg["ppo"]["gamma"] = 0.97
    cfg["task"]["frame_skip"] = 5
    cfg["push"] = {"speed": 0.5, "interval": 5.0}
    cfg["task"]["history"] = 2
    cfg["ppo"]["mirror_coef"] = 10.0
    cfg["ppo"]["learning_rate"] = 1e-4
    cfg["task"]["reset_noise"] = 0.1
    cfg["ppo"]["clip_range"] = 0.1
    cfg["task"]["max_tilt_deg"] = 40.0
    for lesson, clock in zip(cfg["curriculum"]["lessons"], (2, 2, 3, 3, 4)):  # within the tiny run's 4 s episodes
        lesson["time_limit"] = clock
    (res / "armB-s0" / "config.yaml").write_text(yaml.safe_dump(cfg))
    text = build_generalisation(res, tmp_path / "G.md", log=lambda *_: None).read_text()
    row_a = next(line for line in text.splitlines() if line.startswith("| `armA` |"))
    row_b = next(line for line in text.splitlines() if line.startswith("| `armB` |"))
    # the tiny preset's lessons run to its 100-step episode limit: 4 s
    # and its 400-step rounds of 4 bodies give each 100 steps, against the default's 1,000
    assert "action noise std 0.37 at the start; 100 steps a body a round; lesson clocks 4-4-4-4-4 s |" in row_a
    assert ("action noise std 0.20 at the start; target speed 0.7 m/s; a fall past 40 deg of tilt; reward weights: "
            "upright 1; genome FiLM; mirror loss 10; 100 steps a body a round; learning rate 0.0001; learning rate "
            "annealed to 0; clip range 0.1; discount 0.97; control step 0.05 s; reset noise 0.1; pushes up to 0.5 m/s "
            "every 5 s; the last 2 control steps observed; lesson clocks 2-2-3-3-4 s |") in row_b
