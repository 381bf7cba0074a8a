"""``gaitforge map-results``: the map page from MAP-Elites and GA run folders with their map/ and eval-near.json."""

from __future__ import annotations

import json
import shutil

import imageio.v3 as iio
import yaml

from gaitforge.body.genome import Genome
from gaitforge.run.body_search import DESCRIPTORS
from gaitforge.studies.map import build_map, cell_of

GRID = {"descriptors": ["leg_torso_length", "mass"], "ranges": [[-3.0, 2.0], [1.0, 3.0]], "cells": [10, 10],
        "objective": "fitness", "labels": ["log2 leg length / torso length", "log10 mass (kg)"]}


def _run(tiny_run, dest, name, algorithm, cells, near):
    """A copy of the tiny run as DIR/NAME, its search set to ``algorithm``, with map/ rows ``cells``
    ([(i, j, arrivals, speed)]) and an eval-near.json of (arrivals, speed)."""
    run = dest / name
    shutil.copytree(tiny_run, run, ignore=shutil.ignore_patterns("checkpoints", "tb", "*.lock"))
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    cfg["search"]["algorithm"] = algorithm
    (run / "config.yaml").write_text(yaml.safe_dump(cfg))
    (run / "map").mkdir()
    g = Genome.default().to_dict()
    rows = [{"index": [i, j], "descriptors": [0.0, 0.0], "genome": g, "id": k, "fitness": 1.0, "arrivals": a,
             "falls": 0.0, "speed": v, "label": "steps"} for k, (i, j, a, v) in enumerate(cells)]
    (run / "map" / "archive.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    (run / "map" / "map.json").write_text(json.dumps({"format": "gaitforge.map", "version": 1, "run": name,
                                                      "grid": GRID, "episodes": 10, "cells": len(rows)}))
    (run / "eval-near.json").write_text(json.dumps({"arrivals": near[0], "speed_to_goal_mps": near[1]}))
    return run


def test_the_page_compares_the_searches_on_coverage_walking_cells_and_qd_score(tiny_run, tmp_path):
    res = tmp_path / "results" / "map"
    res.mkdir(parents=True)
    _run(tiny_run, res, "map-s0", "map_elites", [(0, 0, 1.0, 0.5), (1, 0, 0.9, 0.7), (5, 6, 0.2, -0.1)], (1.0, 0.6))
    _run(tiny_run, res, "map-s1", "map_elites", [(0, 0, 0.8, 0.4), (2, 3, 0.5, 0.3)], (0.9, 0.5))
    ga = _run(tiny_run, res, "ga-s0", "ga", [(3, 6, 1.0, 0.9)], (0.93, 0.68))
    (res / "NOTES.md").write_text("## How these were made\n\nA hand-written note.\n")
    out = build_map(res, tmp_path / "docs" / "MAP.md")
    text = out.read_text()
    # MAP-Elites: coverage 3 % and 2 % (median 2.5 %, printed whole), walking cells 2 and 1, QD 2.1 and 1.3
    arms = {line.split(" | ")[0]: line for line in text.splitlines() if line.startswith("| **`map`**") or
            line.startswith("| `ga` |")}
    assert set(arms) == {"| **`map`**", "| `ga`"}
    assert "| MAP-Elites | " in arms["| **`map`**"] and "`total_steps` 3,000,000 → 2,000" in arms["| **`map`**"]
    assert "| 2 | 0.0 (0.0–0.0) | 0 (0–0) | 2 % (2 %–3 %) | 1.5 (1–2) | 1.7 (1.3–2.1) | 0.9 (0.7–1.2) |" in arms["| **`map`**"]
    assert "| GA | " in arms["| `ga`"] and "`total_steps` 1,500,000 → 2,000" in arms["| `ga`"]
    assert arms["| `ga`"].endswith("| 1 | 0.0 | 0 | 1 % | 1 | 1.0 | 0.9 | 93 % | 0.68 | 0.90 |")
    # the speed QD-score counts a negative speed as 0: 0.5 + 0.7 + 0 and 0.4 + 0.3
    assert "| `map-s0` | MAP-Elites |" in text and "| 2.1 | 1.2 |" in text and "| 1.3 | 0.7 |" in text
    # the fastest walking cell of map-s0 is (1, 0) at 0.70 m/s; (5, 6) does not walk
    assert "(1, 0): 0.70" in text and "(0, 0): 0.40" in text
    # the GA's winner and the default body sit in the cells their descriptors bin to
    g = Genome.from_dict(json.loads((ga / "best" / "genome.json").read_text()))
    i, j = cell_of(GRID, [DESCRIPTORS[d][0](g.plan, g.scales) for d in GRID["descriptors"]])
    assert f"`ga-s0`'s best body | " in text and f"| ({i}, {j}) | 93 %, 0.68 m/s |" in text
    d = Genome.default()
    assert cell_of(GRID, [DESCRIPTORS[k][0](d.plan, d.scales) for k in GRID["descriptors"]]) == (5, 6)
    assert "| the default body | -0.23, 2.24 | (5, 6) | – | map-s0: 20 %, -0.10 m/s; map-s1: empty |" in text
    assert "A hand-written note." in text and "## Reference" in text
    img = iio.imread(out.parent / "map" / "arrivals.png")
    assert img.shape[0] > 200 and img.shape[1] > 400 and img[..., :3].std() > 10


def test_cell_of_bins_as_the_archive_does_and_puts_outsiders_at_the_edge():
    grid = {"ranges": [[0.0, 1.0], [0.0, 2.0]], "cells": [10, 4]}
    assert cell_of(grid, [0.0, 0.0]) == (0, 0)
    assert cell_of(grid, [0.15, 1.99]) == (1, 3)
    assert cell_of(grid, [-5.0, 9.0]) == (0, 3) and cell_of(grid, [1.0, 2.0]) == (9, 3)
    assert cell_of(grid, [0.05, 0.5]) == (0, 1)
