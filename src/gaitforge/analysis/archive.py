"""A MAP-Elites run's archive: its elites read from the newest checkpoint (or a collected run's ``map/archive.jsonl``);
or any run's bred bodies (population.jsonl) binned into the same grid (``population_archive``), so that a GA or
CMA-ES run can be drawn on the map it would have filled.

``bodies.judge_archive`` judges them again by the final policy; ``gaitforge map`` (``report/map.py``) draws them;
``gaitforge eval --body map:I,J`` walks one (``cell_genome``).
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from ..errors import UserError
from ..run.store import RunDirError


def _check_map_run(run) -> None:
    alg = run.cfg.search.algorithm
    if alg != "map_elites":
        raise UserError(f"{run.path} is not a MAP-Elites run (search.algorithm is {alg!r}); train one with "
                        f"--preset map, or draw its bred bodies on the map with --population")


def read_archive(run) -> dict[str, Any]:
    """{"grid", "cells", "generation", "source"} of a MAP-Elites run (``run.store.RunData``); UserError if none."""
    _check_map_run(run)
    try:
        found = run.dir.latest_checkpoint()
    except Exception as e:  # RunDirError: a corrupt checkpoint.json
        raise UserError(str(e)) from None
    if found is not None:
        gen, path = found
        try:
            st = run.dir.checkpoint_state(path)["search"]
            if st.get("algorithm") != "map_elites":
                raise ValueError(f"its search is {st.get('algorithm')!r}")
            return {"grid": st["grid"], "cells": st["cells"], "generation": int(gen), "source": str(path)}
        except RunDirError as e:
            raise UserError(str(e)) from None
        except Exception as e:
            raise UserError(f"checkpoint {path} is unreadable as a MAP-Elites archive: {type(e).__name__}: {e}") from None
    saved = run.path / "map" / "archive.jsonl"
    if (run.path / "map" / "map.json").is_file() and saved.is_file():
        try:
            meta = json.loads((run.path / "map" / "map.json").read_text())
            cells = [json.loads(line) for line in saved.read_text().splitlines() if line.strip()]
            cells = [{"index": c["index"], "descriptors": c["descriptors"], "objective": c["fitness"],
                      "design": row_genome(c).scales.tolist(), "id": c["id"]} for c in cells]
            return {"grid": meta["grid"], "cells": cells, "generation": meta.get("generation"), "source": str(saved)}
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, OSError) as e:
            raise UserError(f"{saved} is unreadable: {type(e).__name__}: {e}") from None
    raise UserError(f"{run.path} has no checkpoint yet (no MAP-Elites archive to read)")


def population_archive(run) -> dict[str, Any]:
    """{"grid", "cells", "generation", "source"} of any run: every body of its population.jsonl, binned into the
    grid of its config's ``search.map_elites`` (the map preset's, by default), the fittest record of each cell
    kept as MAP-Elites keeps an elite (objective: the training fitness).  UserError without a population."""
    from ..run.body_search import bin_into_map

    if not run.has_population:
        raise UserError(f"{run.path} keeps no population (population.jsonl) to draw on the map")
    recs = run.population
    grid, cells = bin_into_map(run.cfg.search.map_elites, run.cfg.body.body_plan(), [r["_genome"] for r in recs],
                               [r["fitness"] for r in recs], [int(r.get("id", -1)) for r in recs])
    last = max((r["generation"] for r in recs), default=None)
    return {"grid": grid, "cells": cells, "generation": last, "source": str(run.path / "population.jsonl")}


def design_genome(run, design):
    """The genome of an archive cell's design (its scales) in the run's body plan."""
    from ..body.genome import Genome

    return Genome(np.asarray(design, dtype=np.float64), run.cfg.body.body_plan())


def row_genome(row):
    """The genome of an archive.jsonl row."""
    from ..body.genome import Genome

    return Genome.from_dict(row["genome"])


def cell_genome(run, spec: str):
    """The elite of cell ``map:I,J`` (``gaitforge eval --body map:I,J``); UserError outside the grid or if empty."""
    arch = read_archive(run)
    dims = [int(v) for v in arch["grid"]["cells"]]
    try:
        i, j = (int(v) for v in spec.removeprefix("map:").split(","))
    except ValueError:
        raise UserError(f"--body {spec}: expected map:I,J, two whole numbers (a cell of the {dims[0]} x {dims[1]} "
                        f"grid)") from None
    if not (0 <= i < dims[0] and 0 <= j < dims[1]):
        raise UserError(f"--body {spec}: outside the {dims[0]} x {dims[1]} grid (I in 0..{dims[0] - 1}, "
                        f"J in 0..{dims[1] - 1})")
    for c in arch["cells"]:
        if list(c["index"]) == [i, j]:
            return design_genome(run, c["design"])
    raise UserError(f"--body {spec}: cell ({i}, {j}) is empty (the archive holds {len(arch['cells'])} of "
                    f"{dims[0] * dims[1]} cells)")
