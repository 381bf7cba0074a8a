"""``gaitforge map RUN``: every elite of a MAP-Elites run judged again by the final policy, as a map (docs/MAP.md).

``gaitforge train`` draws the map of a MAP-Elites run when its training ends (``map_after_training``), as
``gaitforge map RUN`` does at its defaults.

A MAP-Elites run (``search.algorithm: map_elites``, ``--preset map``) keeps the fittest body of each cell of a
grid of two body descriptors (``evolve/map_elites.py``; the descriptors: ``run/body_search.py``).  Each elite's
fitness is what it scored under the policy of its own generation; here every elite walks ``--episodes``
deterministic episodes of the final policy (``analysis.bodies.judge_archive``: goals 15 m away within +-30 deg,
episode i seeded by (seed, i)), and ``RUN/map/`` gets:

- ``archive.jsonl``: a row per occupied cell, by grid index: ``index`` [I, J] (I along the first descriptor),
  ``descriptors``, ``genome``, ``id`` (its individual in population.jsonl), ``fitness`` (the archive's objective),
  ``arrivals``, ``falls``, ``fall_kinds`` (how its falls fell: ``gait.fall_kind``), ``speed`` (m/s towards the
  goal), ``label`` (the gait label);
- ``map.json``: the grid (descriptor names, labels, ranges, cells), the checkpoint's generation, episodes, seed,
  ``source`` (``archive`` or ``population``) and ``map_figures``: ``coverage``, ``walking_cells`` (arrivals >=
  ``WALKS``), ``qd_score_arrivals`` and ``qd_score_speed``;
- ``arrivals.png``, ``speed.png``: the grid as heat maps;
- ``cells/cell_I_J.png``: each elite's still; ``videos/cell_I_J.mp4``: the best ``--videos`` cells walking;
- ``index.html``: the grid, each cell coloured by its arrivals; hovering or clicking one shows its body and figures.

The archive is read from the run's newest checkpoint (``state.pkl``'s search state, ``cells``); a collected run
without checkpoints is read from ``RUN/map/archive.jsonl`` if a ``gaitforge map`` wrote one.  With
``--population`` any run that keeps its population.jsonl (a GA's, CMA-ES's) is drawn instead: its bred bodies
binned into the grid of its ``search.map_elites`` settings, the fittest of each cell standing as its elite, so the
GA's coverage and QD-score compare with a MAP-Elites run's on the same grid.  Everything is
checked before anything is written; the files are written into a new folder that then replaces ``RUN/map``.
"""

from __future__ import annotations

import html
import json
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis.archive import population_archive, read_archive, row_genome
from ..analysis.bodies import judge_archive
from ..errors import UserError

FORMAT_VERSION = 1
STILL_SIZE = (180, 240)  #: height, width of a cell's still (px)


def grid_of(rows: list[dict[str, Any]], grid: dict[str, Any], key: str) -> np.ndarray:
    """(cells J, cells I) of ``key`` per cell (NaN where empty): row J, column I, as the heat maps draw it."""
    ni, nj = (int(v) for v in grid["cells"])
    m = np.full((nj, ni), np.nan)
    for r in rows:
        i, j = r["index"]
        m[j, i] = float(r[key])
    return m


def heat_map(rows: list[dict[str, Any]], grid: dict[str, Any], key: str, title: str, path: Path) -> Path:
    """A PNG of one figure over the grid: the first descriptor across, the second up; empty cells blank."""
    from .plots import _plt

    plt = _plt()
    m = grid_of(rows, grid, key)
    (x0, x1), (y0, y1) = grid["ranges"]
    labels = grid.get("labels") or grid["descriptors"]
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    im = ax.imshow(np.ma.masked_invalid(m), origin="lower", extent=(x0, x1, y0, y1), aspect="auto",
                   cmap="viridis", vmin=0.0 if key == "arrivals" else None, vmax=1.0 if key == "arrivals" else None)
    ax.set_xlabel(labels[0] or grid["descriptors"][0])
    ax.set_ylabel(labels[1] or grid["descriptors"][1])
    ax.set_title(title)
    fig.colorbar(im, ax=ax)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _stills(run, rows, out: Path) -> None:
    import imageio.v3 as iio

    from ..render import render_still

    (out / "cells").mkdir()
    h, w = STILL_SIZE
    for r in rows:
        i, j = r["index"]
        img = render_still(row_genome(r), run.cfg.body_config(), height=h, width=w, nice=False)
        iio.imwrite(out / "cells" / f"cell_{i}_{j}.png", img)


def _videos(run, rows, out: Path, k: int, seed: int) -> list[str]:
    """MP4s of the k cells with the most arrivals (then speed): one deterministic episode each."""
    from ..analysis.evaluate import eval_task
    from ..media.video import record_episode

    best = sorted(rows, key=lambda r: (-r["arrivals"], -r["speed"], r["index"]))[:k]
    if not best:
        return []
    (out / "videos").mkdir()
    act, _ = run.load_policy()
    task = eval_task(run.cfg, 15.0, 30.0, None)
    names = []
    for r in best:
        i, j = r["index"]
        name = f"videos/cell_{i}_{j}.mp4"
        record_episode(row_genome(r), run.cfg.body_config(), task, act, out / name,
                       seed=seed, label=f"{run.name}: map cell ({i}, {j})", progress=False, world=run.cfg.world_model())
        r["video"] = name
        names.append(name)
    return names


def _colour(arrivals: float) -> str:
    """Red (none) through yellow to green (all) for a share of arrivals."""
    return f"hsl({120 * max(0.0, min(1.0, arrivals)):.0f}, 70%, 55%)"


def write_html(doc: dict[str, Any], rows: list[dict[str, Any]], path: Path) -> Path:
    grid = doc["grid"]
    ni, nj = (int(v) for v in grid["cells"])
    (x0, x1), (y0, y1) = grid["ranges"]
    labels = [lab or name for lab, name in zip(grid.get("labels") or grid["descriptors"], grid["descriptors"])]
    by = {tuple(r["index"]): r for r in rows}
    esc = html.escape
    out = []
    for j in reversed(range(nj)):
        lo = y0 + (y1 - y0) * j / nj
        cells = [f'<th class="ax">{lo:.2f}</th>']
        for i in range(ni):
            r = by.get((i, j))
            if r is None:
                cells.append('<td class="empty"></td>')
                continue
            tip = (f"cell ({i}, {j}): arrivals {100 * r['arrivals']:.0f} %, speed {r['speed']:.2f} m/s, "
                   f"{r['label']}, fitness {r['fitness']:.1f}")
            cells.append(f'<td class="cell" id="cell_{i}_{j}" data-key="{i},{j}" title="{esc(tip)}" '
                         f'style="background:{_colour(r["arrivals"])}"><img src="cells/cell_{i}_{j}.png" alt=""></td>')
        out.append("<tr>" + "".join(cells) + "</tr>")
    foot = "".join(f'<th class="ax">{x0 + (x1 - x0) * i / ni:.2f}</th>' for i in range(ni))
    out.append(f'<tr><th></th>{foot}</tr>')
    data = {f"{r['index'][0]},{r['index'][1]}": {
        "still": f"cells/cell_{r['index'][0]}_{r['index'][1]}.png", "video": r.get("video"),
        "text": (f"cell ({r['index'][0]}, {r['index'][1]}), individual {r['id']}: {labels[0]} "
                 f"{r['descriptors'][0]:.2f}, {labels[1]} {r['descriptors'][1]:.2f}; arrivals "
                 f"{100 * r['arrivals']:.0f} %, falls {100 * r['falls']:.0f} %, speed towards the goal "
                 f"{r['speed']:.2f} m/s, gait {r['label']}; fitness in the archive {r['fitness']:.1f}")}
        for r in rows}
    best = max(rows, key=lambda r: (r["arrivals"], r["speed"]))
    first = f"{best['index'][0]},{best['index'][1]}"
    videos = [r for r in rows if r.get("video")]
    vids = "".join(f'<li><a href="{esc(r["video"])}">cell ({r["index"][0]}, {r["index"][1]})</a>: arrivals '
                   f'{100 * r["arrivals"]:.0f} %, {r["speed"]:.2f} m/s</li>' for r in videos)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>gaitforge map: {esc(doc['run'])}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; color: #222; }}
#wrap {{ display: flex; gap: 2em; align-items: flex-start; }}
table.map {{ border-collapse: collapse; }}
table.map td {{ width: 64px; height: 48px; border: 1px solid #ccc; padding: 0; text-align: center; }}
table.map td.cell {{ cursor: pointer; }}
table.map td.cell img {{ width: 60px; height: 45px; display: block; margin: auto; opacity: 0.9; }}
table.map td.sel {{ outline: 3px solid #000; }}
table.map td.empty {{ background: #f4f4f4; }}
th.ax {{ font-weight: normal; font-size: 0.75em; color: #555; padding: 0 4px; }}
#panel {{ width: 480px; }} #panel img {{ width: 480px; height: 360px; background: #eee; }}
</style></head><body>
<h1>The map of {esc(doc['run'])}</h1>
<p>{len(rows)} of {ni * nj} cells hold a body (the archive of generation {doc['generation']}). Across:
{esc(labels[0])}; up: {esc(labels[1])} (each axis tick is a cell's lower edge). Each elite walked {doc['episodes']}
deterministic episode{'s' if doc['episodes'] != 1 else ''} of the final policy to goals 15 m away within &plusmn;30&deg; (seed {doc['seed']}); a cell's
colour is its share of arrivals (red none, green all). Hover over or click a cell to see its body.</p>
<div id="wrap"><table class="map">{''.join(out)}</table>
<div id="panel"><img id="still" src="{esc(data[first]['still'])}" alt="the body of the cell">
<p id="info">{esc(data[first]['text'])}</p><p id="video"></p></div></div>
<h2>Heat maps</h2>
<p><img src="arrivals.png" alt="arrivals per cell"> <img src="speed.png" alt="speed per cell"></p>
{f'<h2>Videos</h2><ul>{vids}</ul>' if vids else ''}
<p>Every cell's figures: <a href="archive.jsonl">archive.jsonl</a>.</p>
<script>
const CELLS = {json.dumps(data)};
function show(td) {{
  const c = CELLS[td.dataset.key];
  document.querySelectorAll('td.sel').forEach(x => x.classList.remove('sel'));
  td.classList.add('sel');
  document.getElementById('still').src = c.still;
  document.getElementById('info').textContent = c.text;
  document.getElementById('video').innerHTML = c.video ? '<a href="' + c.video + '">its video</a>' : '';
}}
document.querySelectorAll('td.cell').forEach(td => {{
  td.addEventListener('mouseenter', () => show(td));
  td.addEventListener('click', () => show(td));
}});
</script>
</body></html>
"""
    path.write_text(page)
    return path


WALKS = 0.8  #: a cell walks when its elite arrives in at least this share of its episodes (issue 30's mark)


def map_figures(rows: list[dict[str, Any]], grid: dict[str, Any]) -> dict[str, Any]:
    """The map's summary: coverage (occupied cells / cells), walking cells, and the QD-scores, the sums over the
    cells of arrivals and of speed towards the goal (below 0 counts as 0: the offset that makes them positive)."""
    total = int(np.prod([int(v) for v in grid["cells"]]))
    return {"cells_total": total, "coverage": len(rows) / total,
            "walking_cells": int(sum(r["arrivals"] >= WALKS for r in rows)),
            "qd_score_arrivals": float(sum(r["arrivals"] for r in rows)),
            "qd_score_speed": float(sum(max(0.0, r["speed"]) for r in rows))}


def map_run(run, *, episodes: int = 5, seed: int = 0, videos: int = 3, progress: bool = False,
            population: bool = False) -> dict[str, Any]:
    """Judge every elite of a MAP-Elites run (or, with ``population``, of any run's bred bodies binned into the
    map's grid) and write ``RUN/map/`` (module docstring); returns map.json's doc."""
    from ..run.store import RunData

    if episodes < 1:
        raise UserError(f"--episodes must be >= 1, got {episodes}")
    if videos < 0:
        raise UserError(f"--videos must be >= 0, got {videos}")
    if not isinstance(run, RunData):
        run = RunData(run)
    arch = population_archive(run) if population else read_archive(run)
    if not arch["cells"]:
        raise UserError(f"{run.path}: the {'population' if population else 'MAP-Elites archive'} is empty")
    run.policy_files()  # a missing policy is an error before any episode
    rows = judge_archive(run, arch, episodes=episodes, seed=seed, progress=progress)
    doc = {"format": "gaitforge.map", "version": FORMAT_VERSION, "run": run.name, "grid": arch["grid"],
           "generation": arch["generation"], "episodes": int(episodes), "seed": int(seed), "cells": len(rows),
           "source": "population" if population else "archive", **map_figures(rows, arch["grid"])}
    final = run.path / "map"
    tmp = run.path / f".map.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        _stills(run, rows, tmp)
        doc["videos"] = _videos(run, rows, tmp, videos, seed)
        heat_map(rows, arch["grid"], "arrivals", f"arrivals ({episodes} episode{'s' if episodes != 1 else ''} a cell)", tmp / "arrivals.png")
        heat_map(rows, arch["grid"], "speed", "speed towards the goal (m/s)", tmp / "speed.png")
        (tmp / "archive.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
        (tmp / "map.json").write_text(json.dumps(doc, indent=1) + "\n")
        write_html(doc, rows, tmp / "index.html")
        if final.exists():
            shutil.rmtree(final)
        tmp.rename(final)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    doc["rows"] = rows
    return doc


def describe(doc: dict[str, Any]) -> str:
    rows = doc["rows"]
    g = doc["grid"]
    f = map_figures(rows, g)
    best = max(rows, key=lambda r: (r["arrivals"], r["speed"]))
    whose = "are filled by its bred bodies" if doc.get("source") == "population" else "hold a body"
    return (f"{doc['run']}: {len(rows)} of {f['cells_total']} cells of {g['descriptors'][0]} x "
            f"{g['descriptors'][1]} {whose} (coverage {100 * f['coverage']:.0f} %); {f['walking_cells']} reach >= "
            f"{100 * WALKS:.0f} % of {doc['episodes']} goals; QD-score {f['qd_score_arrivals']:.1f} (arrivals), "
            f"{f['qd_score_speed']:.1f} (m/s); best cell ({best['index'][0]}, {best['index'][1]}): arrivals "
            f"{100 * best['arrivals']:.0f} %, {best['speed']:.2f} m/s, {best['label']}")


def map_after_training(path: Path, cfg, progress: bool) -> None:
    """The end of a MAP-Elites training (``run.cli.AFTER_TRAINING``): its map at ``gaitforge map``'s defaults.  A map
    that cannot be drawn is a warning: the run is trained and saved, and ``gaitforge map RUN`` tries again."""
    import sys

    if cfg.search.algorithm != "map_elites":
        return
    try:
        doc = map_run(path, progress=progress)
    except UserError as e:
        print(f"gaitforge: warning: the map was not drawn ({e}); gaitforge map {path} draws it", file=sys.stderr)
        return
    print(describe(doc))
    print(f"wrote {path / 'map' / 'index.html'}")


def add_map_command(sub) -> None:
    from ..errors import seed_arg
    from ..run.cli import AFTER_TRAINING

    if map_after_training not in AFTER_TRAINING:
        AFTER_TRAINING.append(map_after_training)

    m = sub.add_parser("map", help="a MAP-Elites run's archive judged again by the final policy: heat maps, page",
                       description="Every elite of a MAP-Elites run (search.algorithm: map_elites) walks N "
                                   "deterministic episodes of the final policy; writes RUN/map/: archive.jsonl, "
                                   "arrivals.png, speed.png, the cells' stills, videos of the best cells and "
                                   "index.html (docs/MAP.md).")
    m.add_argument("run", metavar="RUN", help="run directory of a MAP-Elites run")
    m.add_argument("--episodes", type=int, default=5, metavar="N", help="episodes per cell (default 5)")
    m.add_argument("--seed", type=seed_arg, default=0, help="episode i's goal and reset noise come from (seed, i)")
    m.add_argument("--videos", type=int, default=3, metavar="K", help="videos of the K best cells (default 3)")
    m.add_argument("--population", action="store_true",
                   help="any run (a GA's, CMA-ES's): its bred bodies (population.jsonl) binned into the map's grid, "
                        "the fittest of each cell judged, as a MAP-Elites run's elites are")
    m.add_argument("--no-progress", action="store_true", help="no progress bar")
    m.set_defaults(func=_map)


def _map(args) -> int:
    doc = map_run(args.run, episodes=args.episodes, seed=args.seed, videos=args.videos,
                  progress=not args.no_progress, population=args.population)
    print(describe(doc))
    print(f"wrote {Path(args.run) / 'map' / 'index.html'}")
    return 0
