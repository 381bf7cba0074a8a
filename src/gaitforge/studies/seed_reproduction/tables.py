"""The page's tables of runs and steps per lesson: the runs found, and Table 2 beside the seed's."""

from __future__ import annotations

from collections.abc import Callable

from .. import fill, md_table, paragraphs
from .cells import DASH, stat_cell
from .runs import MODELS, Run, model_title, seed_entered


def cell_runs(runs: list[Run], model: str, mode: str) -> list[Run]:
    return sorted((r for r in runs if r.model == model and r.mode == mode), key=lambda r: (r.seed, r.name))


def count_range(ns: list[int]) -> str:
    if not ns:
        return "0"
    return str(ns[0]) if min(ns) == max(ns) else f"{min(ns)}–{max(ns)}"


def fmt_lesson(x: float) -> str:
    return f"{x:.1f}".rstrip("0").rstrip(".")


def _seed_step(v: int | None) -> str:
    return "not reached" if v is None else f"{v:,}"


def runs_section(runs: list[Run], models: list[str], modes: list[str]) -> str:
    head = ["model"] + modes
    rows = []
    for m in models:
        cells = []
        for mode in modes:
            rs = cell_runs(runs, m, mode)
            if not rs:
                cells.append(DASH)
                continue
            unf = [r for r in rs if not r.finished]
            s = f"{len(rs)} run{'s' if len(rs) != 1 else ''} (seed{'s' if len(rs) != 1 else ''} " \
                f"{', '.join(str(r.seed) for r in rs)})"
            s += f", {len(unf)} unfinished" if unf else ", all finished"
            cells.append(s)
        rows.append([model_title(m)] + cells)
    unf = [r for r in runs if not r.finished]
    if unf:
        note = fill("results", "unfinished", table=md_table(
            ["run", "status", "steps done", "of", "generations"],
            [[f"`{r.name}`", r.data.status, f"{r.steps:,}", f"{r.total_steps:,}", f"{len(r.data.metrics):,}"]
             for r in unf]))
    else:
        note = fill("results", "all_finished")
    return paragraphs([md_table(head, rows) + "\n", note])


def table2_section(runs: list[Run], models: list[str], mode: str) -> str:
    """Our Table 2 for one actuation mode, the seed's column beside each model's."""
    from ...report.runs import SEED_TABLE2

    shown = [m for m in models if m in MODELS or cell_runs(runs, m, mode)]
    head = ["lesson"]
    for m in shown:
        if m in SEED_TABLE2:
            head += [f"{model_title(m)}: seed", "ours"]
        else:
            head += [f"{model_title(m)}: ours"]
    any_run = next((r for r in runs), None)
    start = int(any_run.data.cfg.curriculum.start_lesson) if any_run else 1
    nles = len(any_run.data.cfg.lesson_list()) if any_run else 6
    last = nles - 1
    rows = []
    for i in range(start, nles):
        row = [f"{i}"]
        for m in shown:
            rs = cell_runs(runs, m, mode)
            if i < last:
                ours = stat_cell(rs, lambda r, i=i: (r.entered[i + 1] - r.entered[i])
                                 if (i in r.entered and i + 1 in r.entered) else None, what="passed")
            else:
                ours = stat_cell(rs, lambda r, i=i: (r.steps - r.entered[i]) if i in r.entered else None)
                if ours != DASH and not ours.startswith("not "):
                    ours = "≥ " + ours + " (to the last step recorded)"
            if m in SEED_TABLE2:
                col = SEED_TABLE2[m]
                row += [_seed_step(col[i - start]) if i - start < len(col) else DASH, ours]
            else:
                row.append(ours)
        rows.append(row)
    row = [f"**lesson {last} entered at step**"]
    for m in shown:
        rs = cell_runs(runs, m, mode)
        ours = stat_cell(rs, lambda r: r.entered.get(last))
        if m in SEED_TABLE2:
            row += [_seed_step(seed_entered(m, start).get(last)), ours]
        else:
            row.append(ours)
    rows.append(row)
    return md_table(head, rows)


def mode_lessons(runs: list[Run], mode: str) -> tuple[int, int] | None:
    """(start lesson, number of lessons) of the runs in one actuation mode, or None if it has none."""
    rs = [r for r in runs if r.mode == mode]
    if not rs:
        return None
    cfg = rs[0].data.cfg
    return int(cfg.curriculum.start_lesson), len(cfg.lesson_list())


def per_mode_tables(runs: list[Run], modes: list[str], table: Callable[[str, int, int], str]) -> str:
    """Per actuation mode, '**mode**' over ``table(mode, start lesson, number of lessons)``; 'no runs' if none."""
    out = []
    for mode in modes:
        lessons = mode_lessons(runs, mode)
        if lessons is None:
            out.append(fill("results", "mode_no_runs", mode=mode))
            continue
        out.append(fill("results", "mode_table", mode=mode, table=table(mode, *lessons)))
    return paragraphs(out)


def lesson_cells(runs: list[Run], model: str, mode: str, start: int, lesson: int) -> list[str]:
    """[the seed's step into `lesson`, ours (mean and spread over the cell's runs)] for one model and mode."""
    return [_seed_step(seed_entered(model, start).get(lesson)),
            stat_cell(cell_runs(runs, model, mode), lambda r: r.entered.get(lesson))]
