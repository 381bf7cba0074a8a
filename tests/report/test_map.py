"""``gaitforge map`` on a real tiny MAP-Elites run: the archive's rows, real heat maps and stills, the page in headless
Chromium (a click shows a cell's body), ``eval --body map:I,J``, and bad input: one line, exit 2, nothing written."""

import json
import pickle
import re
import shutil
import subprocess
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from gaitforge.body.genome import Genome

#: every test reads a MAP-Elites run trained for the session (map_run), on one worker (the group): the other one
#: meanwhile runs other tests rather than wait for it
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("map")]

CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None)


@pytest.fixture(scope="module")
def map_run(tiny_map_run):
    """The session's tiny MAP-Elites run and its map (conftest.py ``tiny_map_run``)."""
    return tiny_map_run


def _cells(run: Path):
    from gaitforge.run.store import RunDir

    _, path = RunDir.open(run).latest_checkpoint()
    return pickle.loads((path / "state.pkl").read_bytes())["search"]["cells"]


def _assert_real_picture(img, what):
    assert img.ndim == 3 and img.shape[0] >= 100 and img.shape[1] >= 100, (what, img.shape)
    rgb = img[..., :3].reshape(-1, 3).astype(float)
    assert (rgb.std(axis=0) > 8).all() and len(np.unique(rgb[::37], axis=0)) > 30, what


def test_archive_jsonl_has_a_row_per_cell_of_the_archive(map_run):
    run, p = map_run
    assert f"wrote {run / 'map' / 'index.html'}" in p.stdout
    rows = [json.loads(line) for line in (run / "map" / "archive.jsonl").read_text().splitlines()]
    cells = _cells(run)
    assert [r["index"] for r in rows] == [c["index"] for c in cells] and len(rows) >= 3
    assert len({tuple(r["index"]) for r in rows}) == len(rows)
    for r, c in zip(rows, cells):
        assert set(r) >= {"index", "descriptors", "genome", "id", "fitness", "arrivals", "speed", "label", "falls",
                          "fall_kinds"}
        assert all(0 <= i < 10 for i in r["index"]) and r["descriptors"] == c["descriptors"]
        assert np.array_equal(Genome.from_dict(r["genome"]).scales, np.array(c["design"]))
        assert r["fitness"] == c["objective"] and r["arrivals"] in (0.0, 1.0) and np.isfinite(r["speed"])
    meta = json.loads((run / "map" / "map.json").read_text())
    assert meta["grid"]["descriptors"] == ["leg_torso_length", "mass"] and meta["grid"]["cells"] == [10, 10]
    assert meta["episodes"] == 1 and meta["generation"] == 4 and len(meta["videos"]) == 1


def test_the_re_judged_figures_are_evaluate_s(map_run):
    """A cell's arrivals and speed are what ``gaitforge eval --body map:I,J`` finds for it."""
    from gaitforge.analysis.evaluate import evaluate

    run, _ = map_run
    r = json.loads((run / "map" / "archive.jsonl").read_text().splitlines()[-1])
    i, j = r["index"]
    doc = evaluate(run, body=f"map:{i},{j}", episodes=1, seed=0)
    assert (doc["arrivals"], doc["speed_to_goal_mps"], doc["label"], doc["fall_kinds"]) == (r["arrivals"], r["speed"],
                                                                                r["label"], r["fall_kinds"])
    assert doc["genome"] == r["genome"]


def test_heat_maps_stills_and_video_are_real(map_run):
    run, _ = map_run
    d = run / "map"
    for f in [d / "arrivals.png", d / "speed.png", *sorted((d / "cells").iterdir())]:
        _assert_real_picture(iio.imread(f), f.name)
    assert len(list((d / "cells").iterdir())) == len((d / "archive.jsonl").read_text().splitlines())
    (video,) = list((d / "videos").iterdir())
    assert video.suffix == ".mp4" and video.stat().st_size > 5000


_CHECK_JS = """<script>
window.addEventListener('load', () => {
  const tds = document.querySelectorAll('td.cell'); const last = tds[tds.length - 1];
  last.dispatchEvent(new MouseEvent('click', {bubbles: true}));
  const still = document.getElementById('still');
  const done = () => { const out = {cells: tds.length, key: last.dataset.key, sel: last.classList.contains('sel'),
    still: still.getAttribute('src'), ok: still.complete && still.naturalWidth > 0, info: document.getElementById('info').textContent,
    imgs: Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth])};
    const p = document.createElement('pre'); p.id = 'gfcheck'; p.textContent = JSON.stringify(out); document.body.appendChild(p); };
  if (still.complete) done(); else still.addEventListener('load', done);
});
</script>"""


@pytest.mark.skipif(CHROMIUM is None, reason="needs chromium")
def test_the_page_loads_in_headless_chromium_and_a_click_shows_the_cell(map_run, tmp_path):
    run, _ = map_run
    d = run / "map"
    check = d / "_gfcheck.html"
    check.write_text((d / "index.html").read_text().replace("</body>", _CHECK_JS + "</body>"))
    profile = tmp_path / "profile"
    try:
        p = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                            "--disable-background-networking", "--disable-component-update", f"--user-data-dir={profile}",
                            "--virtual-time-budget=8000", "--dump-dom", check.as_uri()],
                           capture_output=True, text=True, timeout=120)
    finally:
        check.unlink()
    m = re.search(r'<pre id="gfcheck">(.*?)</pre>', p.stdout, re.S)
    assert m, p.stderr[-2000:]
    got = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    rows = (d / "archive.jsonl").read_text().splitlines()
    assert got["cells"] == len(rows) and got["sel"]
    i, j = got["key"].split(",")
    assert got["still"] == f"cells/cell_{i}_{j}.png" and got["ok"] and f"cell ({i}, {j})" in got["info"]
    assert all(ok and w > 0 for _, ok, w in got["imgs"]), got["imgs"]
    assert {"arrivals.png", "speed.png"} <= {s for s, _, _ in got["imgs"]}


def test_eval_of_a_cell_and_its_bad_input(map_run, one_line_error, capsys):
    from gaitforge.cli import main

    run, _ = map_run
    cells = {tuple(c["index"]) for c in _cells(run)}
    i, j = sorted(cells)[0]
    assert main(["eval", str(run), "--body", f"map:{i},{j}", "--episodes", "1"]) == 0
    assert "arrivals" in capsys.readouterr().out
    empty = next((a, b) for a in range(10) for b in range(10) if (a, b) not in cells)
    assert f"cell {empty} is empty" in one_line_error(["eval", run, "--body", f"map:{empty[0]},{empty[1]}"])
    assert "outside the 10 x 10 grid" in one_line_error(["eval", run, "--body", "map:10,0"])
    assert "outside the 10 x 10 grid" in one_line_error(["eval", run, "--body", "map:-1,3"])
    assert "expected map:I,J" in one_line_error(["eval", run, "--body", "map:3"])


def test_map_of_a_run_that_is_not_map_elites_is_one_line_and_writes_nothing(tiny_run, one_line_error):
    line = one_line_error(["map", tiny_run])
    assert "is not a MAP-Elites run (search.algorithm is 'ga')" in line
    assert not (Path(tiny_run) / "map").exists() and not list(Path(tiny_run).glob(".map.tmp-*"))
    assert "is not a MAP-Elites run" in one_line_error(["eval", tiny_run, "--body", "map:0,0"])
    assert "--population" in line  # says how to draw a GA run on the map instead


def test_bad_map_input_is_one_line_and_leaves_the_map_as_it_was(map_run, one_line_error, tmp_path):
    run, _ = map_run
    before = (run / "map" / "archive.jsonl").read_bytes()
    assert "--episodes must be >= 1" in one_line_error(["map", run, "--episodes", "0"])
    assert "--videos must be >= 0" in one_line_error(["map", run, "--videos", "-1"])
    one_line_error(["map", tmp_path])  # not a run directory
    bare = tmp_path / "collected"
    shutil.copytree(run, bare)
    (bare / "population.jsonl").unlink()
    assert "keeps no population" in one_line_error(["map", bare, "--population"])
    assert not (tmp_path / "map").exists()
    assert (run / "map" / "archive.jsonl").read_bytes() == before and not list(run.glob(".map.tmp-*"))


def test_a_ga_run_drawn_with_population_keeps_the_fittest_bred_body_of_each_cell(tiny_run, tmp_path, capsys):
    from gaitforge.cli import main
    from gaitforge.report.map import map_figures
    from gaitforge.run.body_search import DESCRIPTORS
    from gaitforge.studies.map import cell_of

    run = tmp_path / "ga"
    shutil.copytree(tiny_run, run)
    assert main(["map", str(run), "--population", "--episodes", "1", "--videos", "0", "--no-progress"]) == 0
    assert "are filled by its bred bodies" in capsys.readouterr().out
    rows = [json.loads(line) for line in (run / "map" / "archive.jsonl").read_text().splitlines()]
    meta = json.loads((run / "map" / "map.json").read_text())
    recs = [json.loads(line) for line in (run / "population.jsonl").read_text().splitlines()]
    by_cell: dict = {}
    for rec in recs:  # each bred body binned by its own descriptors, as the GA never did
        g = Genome.from_dict(rec["genome"])
        k = cell_of(meta["grid"], [DESCRIPTORS[d][0](g.plan, g.scales) for d in meta["grid"]["descriptors"]])
        by_cell.setdefault(k, []).append(rec)
    assert sorted(tuple(r["index"]) for r in rows) == sorted(by_cell) and len(rows) >= 1
    for r in rows:
        best = max(by_cell[tuple(r["index"])], key=lambda x: x["fitness"])
        assert r["fitness"] == best["fitness"] and r["genome"]["sections"] == best["genome"]["sections"]
    assert meta["source"] == "population" and meta["generation"] == max(x["generation"] for x in recs)
    figs = map_figures(rows, meta["grid"])
    assert figs["coverage"] == len(rows) / 100 == meta["coverage"]
    assert meta["qd_score_arrivals"] == sum(r["arrivals"] for r in rows) == figs["qd_score_arrivals"]
    assert meta["walking_cells"] == sum(r["arrivals"] >= 0.8 for r in rows)


def test_map_figures_count_walking_cells_and_offset_negative_speed_to_zero():
    from gaitforge.report.map import map_figures

    rows = [{"arrivals": 1.0, "speed": 0.9}, {"arrivals": 0.8, "speed": 0.5}, {"arrivals": 0.7, "speed": -0.2}]
    f = map_figures(rows, {"cells": [4, 5]})
    assert f == {"cells_total": 20, "coverage": 0.15, "walking_cells": 2, "qd_score_arrivals": 2.5,
                 "qd_score_speed": pytest.approx(1.4)}
