"""``gaitforge map-results DIR``: the map page (docs/MAP.md), from the small files of MAP-Elites and GA runs.

DIR (``results/map``) holds one folder per run, named ``ARM-sSEED``: its small files (run.json, config.yaml,
metrics.csv, lessons.json, best/ with the final policy), ``eval-near.json`` (``gaitforge collect --eval``: the
best body, 30 goals 15 m away within +-30 deg) and ``map/`` (``gaitforge map RUN --episodes 10``; a GA run's with
``--population``: its bred bodies binned into the same grid): ``map.json`` and ``archive.jsonl``.  A run's arm is
its search (``search.algorithm``).  The default body's own walkers, for the speed to compare with, are read from
``results/walking/default-body-s*/eval-near.json`` beside DIR, if there.

A hand-written ``NOTES.md`` in DIR (how the runs were made, what did not work) is printed on the page as it is.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError
from ..run.store import RunFiles
from ..report.map import WALKS, grid_of, map_figures
from . import add_study_command, fill, md_table, paragraphs, pct, spread
from .configs import config_changes

ARM_NAMES = {"map_elites": "MAP-Elites", "ga": "GA", "cmaes": "CMA-ES"}
PRIMARY = "map"  #: the arm of ``--preset map``: its runs draw the page's words on where walking bodies lie


def _read(path: Path) -> dict[str, Any]:
    """One run folder's figures; its map rows and map.json (None where it has no map/)."""
    run = RunFiles.read(path)
    return {"name": run.name, "arm": run.arm, "seed": run.seed_of_name, "cfg": run.config,
            "search": run.config.get("search", {}).get("algorithm", "ga"), "steps": run.steps,
            "last_lesson": run.last_lesson, "last_lesson_step": run.last_lesson_step,
            "near": run.doc("eval-near.json"), "map": run.doc("map/map.json"), "cells": run.records("map/archive.jsonl"),
            "champion": run.doc("best/genome.json")}


def load_map_study(src: Path) -> list[dict[str, Any]]:
    """Every run folder of ``src`` (one with config.yaml and metrics.csv), by search, arm, then seed."""
    if not src.is_dir():
        raise UserError(f"{src}: no such folder")
    runs = []
    for p in sorted(src.iterdir()):
        if p.is_dir() and (p / "config.yaml").is_file() and (p / "metrics.csv").is_file():
            runs.append(_read(p))  # RunFiles: a folder that is not a readable run is refused in one line
    return sorted(runs, key=lambda r: (list(ARM_NAMES).index(r["search"]) if r["search"] in ARM_NAMES else 9,
                                       r["arm"], r["seed"] if r["seed"] is not None else -1, r["name"]))


def cell_of(grid: dict[str, Any], values: list[float]) -> tuple[int, int]:
    """The grid index of a body's descriptor values, binned by pyribs' ``GridArchive`` as the map's elites are."""
    from ribs.archives import GridArchive

    a = GridArchive(solution_dim=1, dims=[int(v) for v in grid["cells"]], ranges=[tuple(r) for r in grid["ranges"]])
    i, j = a.int_to_grid_index(a.index_of(np.array([values], dtype=np.float64)))[0]
    return int(i), int(j)


def _descriptor_values(grid: dict[str, Any], genome_doc: dict[str, Any]) -> list[float]:
    from ..body.genome import Genome
    from ..run.body_search import DESCRIPTORS

    g = Genome.from_dict(genome_doc)
    return [float(DESCRIPTORS[d][0](g.plan, g.scales)) for d in grid["descriptors"]]


def _fastest_walker(run: dict[str, Any]) -> dict[str, Any] | None:
    walking = [c for c in run["cells"] if c["arrivals"] >= WALKS]
    return max(walking, key=lambda c: c["speed"]) if walking else None


def _arm_table(arms: dict[str, list[dict[str, Any]]]) -> str:
    rows = []
    for arm, rs in arms.items():
        mp = [r for r in rs if r["map"]]
        fast = [_fastest_walker(r) for r in mp]
        search = ARM_NAMES.get(rs[0]["search"], rs[0]["search"])
        rows.append([f"**`{arm}`**" if arm == PRIMARY else f"`{arm}`", search, _changes(rs), str(len(rs)), spread([r["steps"] / 1e6 for r in rs], _m),
                     spread([r["last_lesson"] for r in rs], lambda x: f"{x:g}"),
                     spread([r["map"]["coverage"] for r in mp]),
                     spread([r["map"]["walking_cells"] for r in mp], lambda x: f"{x:g}"),
                     spread([r["map"]["qd_score_arrivals"] for r in mp], lambda x: f"{x:.1f}"),
                     spread([r["map"]["qd_score_speed"] for r in mp], lambda x: f"{x:.1f}"),
                     spread([r["near"]["arrivals"] if r["near"] else None for r in rs]),
                     spread([r["near"]["speed_to_goal_mps"] if r["near"] else None for r in rs], _ms),
                     spread([f["speed"] if f else None for f in fast], _ms)])
    return md_table(["arm", "search", "what it changes", "seeds", "steps (M)", "last lesson", "coverage",
                     "cells that walk",
                     "QD-score (arrivals)", "QD-score (m/s)", "best body: arrivals", "its speed (m/s)",
                     "fastest walking cell (m/s)"], rows)


def _runs_table(runs: list[dict[str, Any]]) -> str:
    rows = []
    for r in runs:
        m, f = r["map"], (_fastest_walker(r) if r["map"] else None)
        rows.append([f"`{r['name']}`", ARM_NAMES.get(r["search"], r["search"]), f"{r['steps']:,}",
                     f"{r['last_lesson']} (at {r['last_lesson_step']:,})",
                     "–" if not m else f"{m['cells']} of {m['cells_total']}",
                     "–" if not m else str(m["walking_cells"]),
                     "–" if not m else f"{m['qd_score_arrivals']:.1f}", "–" if not m else f"{m['qd_score_speed']:.1f}",
                     pct(r["near"]["arrivals"]) if r["near"] else "–",
                     _ms(r["near"]["speed_to_goal_mps"]) if r["near"] else "–",
                     "–" if not f else f"({f['index'][0]}, {f['index'][1]}): {_ms(f['speed'])}"])
    return md_table(["run", "search", "steps", "last lesson", "cells filled", "cells that walk", "QD (arrivals)",
                     "QD (m/s)", "best body: arrivals", "its speed (m/s)", "fastest walking cell (m/s)"], rows)


def _changes(runs: list[dict[str, Any]]) -> str:
    """What an arm's configs set otherwise than its search's preset (``map`` for MAP-Elites, else ``walk-v2``, the
    default when the GA's runs were trained)."""
    from ..run.config import resolve

    base = resolve("map" if runs[0]["search"] == "map_elites" else "walk-v2").to_dict()
    found = config_changes([r["cfg"] for r in runs], [base])
    return found if found != "–" else "the preset" if runs[0]["search"] == "map_elites" else "`walk-v2`"


def _m(x: float) -> str:
    return f"{x:.1f}"


def _ms(x: float) -> str:
    return f"{x:.2f}"


def _figure(maps: list[dict[str, Any]], marks: dict[str, list[tuple[float, float]]], path: Path) -> Path:
    """Each run's arrivals over the grid, one panel a run, with the default body and the GA's winners marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(maps)
    cols = min(n, 3)
    nrows = -(-n // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.6 * nrows), dpi=100, squeeze=False,
                             layout="constrained")
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    for ax, r in zip(axes.ravel(), maps):
        g = r["map"]["grid"]
        (x0, x1), (y0, y1) = g["ranges"]
        im = ax.imshow(np.ma.masked_invalid(100 * grid_of(r["cells"], g, "arrivals")), origin="lower",
                       extent=(x0, x1, y0, y1), aspect="auto", cmap="viridis", vmin=0, vmax=100)
        for (label, pts), style in zip(marks.items(), ("w*", "r^")):
            if pts:
                ax.plot(*np.array(pts).T, style, ms=9, mec="k", label=label)
        ax.set_title(f"{r['name']} ({ARM_NAMES.get(r['search'], r['search'])})", fontsize=9)
        labels = g.get("labels") or g["descriptors"]
        ax.set_xlabel(labels[0], fontsize=8)
        ax.set_ylabel(labels[1], fontsize=8)
    axes.ravel()[0].legend(fontsize=7, loc="upper right")
    fig.colorbar(im, ax=axes.ravel().tolist(), label="arrivals (%)", shrink=0.8)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def _where(maps: list[dict[str, Any]]) -> str:
    """Where the walking cells lie, per column of the first descriptor: cells filled and walking over the seeds."""
    g = maps[0]["map"]["grid"]
    ni, nj = (int(v) for v in g["cells"])
    (x0, x1), (y0, y1) = g["ranges"]
    rows = []
    for axis, n, (lo, hi) in ((0, ni, (x0, x1)), (1, nj, (y0, y1))):
        for k in range(n):
            filled = [c for r in maps for c in r["cells"] if c["index"][axis] == k]
            walk = [c for c in filled if c["arrivals"] >= WALKS]
            if filled:
                a, b = lo + k * (hi - lo) / n, lo + (k + 1) * (hi - lo) / n
                rows.append([(g.get("labels") or g["descriptors"])[axis], str(k), f"{a:.2f} to {b:.2f}",
                             str(len(filled)), str(len(walk)),
                             _ms(max(c["speed"] for c in walk)) if walk else "–"])
    return md_table(["descriptor", "index", "range", "cells filled (all seeds)", "cells that walk",
                     "fastest walker (m/s)"], rows)


def _winners(runs: list[dict[str, Any]], maps: list[dict[str, Any]], default_genome: dict[str, Any]) -> str:
    """Each GA/CMA-ES winner and the default body: its cell, and the MAP-Elites runs' elites in that cell."""
    g = maps[0]["map"]["grid"]
    me = [r for r in maps if r["search"] == "map_elites"]
    rows = []
    bodies = [("the default body", default_genome, None)] + [
        (f"`{r['name']}`'s best body", r["champion"], r["near"]) for r in runs
        if r["search"] != "map_elites" and r["champion"]]
    for title, genome, near in bodies:
        v = _descriptor_values(g, genome)
        i, j = cell_of(g, v)
        there = []
        for r in me:
            c = next((c for c in r["cells"] if c["index"] == [i, j]), None)
            there.append(f"{r['name']}: " + ("empty" if c is None else f"{pct(c['arrivals'])}, {_ms(c['speed'])} m/s"))
        own = "–" if near is None else f"{pct(near['arrivals'])}, {_ms(near['speed_to_goal_mps'])} m/s"
        rows.append([title, f"{v[0]:.2f}, {v[1]:.2f}", f"({i}, {j})", own, "; ".join(there) or "–"])
    return md_table(["body", "descriptors", "cell", "its own run's eval", "the MAP-Elites runs' elite there"], rows)


def _default_speeds(src: Path) -> list[float]:
    out = []
    for p in sorted((src.parent / "walking").glob("default-body-s*/eval-near.json")):
        out.append(float(json.loads(p.read_text())["speed_to_goal_mps"]))
    return out


def build_map(src: str | Path, out: str | Path = "docs/MAP.md") -> Path:
    """Write the map page and its figure (docs/map/) from DIR's run folders."""
    from ..body.genome import Genome
    from ..body.plan import get_plan

    src, out = Path(src), Path(out)
    runs = load_map_study(src)
    figs = out.parent / out.stem.lower()
    parts = [fill("map", "intro", src=src.as_posix(), out=out.as_posix(), walks=pct(WALKS))]
    maps = [r for r in runs if r["map"]]
    for r in maps:  # the figures from the rows, so a map.json written before they were kept reads the same
        r["map"].update(map_figures(r["cells"], r["map"]["grid"]))
    if not runs:
        parts.append(fill("map", "no_runs", src=src.as_posix()))
    else:
        arms: dict[str, list[dict[str, Any]]] = {}
        for r in runs:
            arms.setdefault(r["arm"], []).append(r)
        parts.append(fill("map", "arms", table=_arm_table(arms)))
        if maps:
            default_genome = Genome.default(get_plan(maps[0]["cfg"]["body"].get("plan", "quadruped"))).to_dict()
            g = maps[0]["map"]["grid"]
            marks = {"default body": [_descriptor_values(g, default_genome)],
                     "GA best bodies": [_descriptor_values(g, r["champion"]) for r in runs
                                        if r["search"] != "map_elites" and r["champion"]]}
            png = _figure(maps, marks, figs / "arrivals.png")
            speeds = _default_speeds(src)
            primary = [r for r in maps if r["arm"] == PRIMARY] or [r for r in maps if r["search"] == "map_elites"]
            fast = [f["speed"] for f in (_fastest_walker(r) for r in primary) if f]
            parts.append(fill("map", "maps", figs=figs.name, png=png.name, arm=PRIMARY, where=_where(primary or maps),
                winners=_winners(runs, primary or maps, default_genome),
                fastest=spread(fast, _ms), default_speed=spread(speeds, _ms) if speeds else "–",
                default_runs=len(speeds)))
        parts.append(fill("map", "runs", table=_runs_table(runs)))
    notes = src / "NOTES.md"
    if notes.is_file():
        parts.append(notes.read_text().rstrip("\n") + "\n")
    parts.append(fill("map", "reference"))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(paragraphs(parts) + "\n")
    return out


def add_map_results_command(sub) -> None:
    """Add ``map-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "map-results", build_map, default_dir="results/map", default_out="docs/MAP.md",
        help="rebuild docs/MAP.md: the MAP-Elites runs' maps against the GA's at equal steps",
        description="Read the run folders in DIR (each with eval-near.json and map/ from gaitforge map) into the "
                    "map page: per search, median and range over seeds of coverage, cells that walk, QD-scores, the "
                    "best body's arrivals and speed and the fastest walking cell; the maps; where walking bodies "
                    "lie; where the GA's winners and the default body sit; a row per run.")
