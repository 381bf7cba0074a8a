"""The measurements behind the seed's claims (a) to (c), and the best bodies' genome table."""

from __future__ import annotations

import numpy as np

from ...body.genome import Genome
from ...body.plans import quadruped
from .. import fill, md_table
from .bodies import BodyFacts, population_facts
from .cells import DASH, fmt_float, fmt_int, stat_cell
from .runs import LAST_GENERATIONS, MODELS, Run, model_title, model_torque, seed_entered
from .tables import cell_runs, fmt_lesson, lesson_cells, per_mode_tables


def claim_a(runs: list[Run], models: list[str], modes: list[str]) -> str:
    """Steps to reach each lesson (cumulative) vs T, the mutated models only (1-3)."""
    mutated = [m for m in MODELS[:3]]

    def table(mode: str, start: int, nles: int) -> str:
        head = ["reached lesson"]
        for m in mutated:
            t = model_torque(m, runs)
            head += [f"T = {t:g}: seed", "ours"]
        head.append("ours, fastest first (mean over the runs that reached it)")
        rows = []
        for i in range(start + 1, nles):
            row = [str(i)]
            means = []
            for m in mutated:
                rs = cell_runs(runs, m, mode)
                row += lesson_cells(runs, m, mode, start, i)
                have = [r.entered[i] for r in rs if i in r.entered]
                if have:
                    means.append((float(np.mean(have)), f"T = {model_torque(m, runs):g}", len(have), len(rs)))
            means.sort()
            row.append(" < ".join(f"{name} ({n}/{N})" for _, name, n, N in means) or DASH)
            rows.append(row)
        fin = ["final lesson"]
        fit = [f"mean fitness, last {LAST_GENERATIONS} generations"]
        for m in mutated:
            rs = cell_runs(runs, m, mode)
            fin += [str(max(seed_entered(m, start))),
                    stat_cell(rs, lambda r: float(r.data.final_lesson), fmt=fmt_lesson)]
            fit += [DASH, stat_cell(rs, lambda r: r.last_fitness(), fmt=lambda x: f"{x:.1f}")]
        rows += [fin + [""], fit + [""]]
        return md_table(head, rows)

    return per_mode_tables(runs, modes, table)


def claim_b(runs: list[Run], modes: list[str]) -> str:
    """Model 3 (mutation) vs model 4 (no mutation) at T = 500, with model 1 beside (the seed: 4 ends near 1)."""
    ms = ["seed-model3", "seed-model4", "seed-model1"]

    def table(mode: str, start: int, nles: int) -> str:
        head = ["measurement"] + [f"{model_title(m)}: {w}" for m in ms for w in ("seed", "ours")]
        rows = []
        for i in range(start + 1, nles):
            row = [f"steps to reach lesson {i}"]
            for m in ms:
                row += lesson_cells(runs, m, mode, start, i)
            rows.append(row)
        specs = [
            ("final lesson", lambda r: float(r.data.final_lesson), fmt_lesson),
            (f"mean fitness, last {LAST_GENERATIONS} generations", lambda r: r.last_fitness(), lambda x: f"{x:.1f}"),
            (f"best fitness (generation max), mean of last {LAST_GENERATIONS} generations",
             lambda r: r.last_fitness("fitness_max"), lambda x: f"{x:.1f}"),
            (f"goal-reach rate, mean of last {LAST_GENERATIONS} generations", lambda r: r.last_fitness("goal_rate"),
             lambda x: f"{x:.0%}"),
            (f"fall rate, mean of last {LAST_GENERATIONS} generations", lambda r: r.last_fitness("fall_rate"),
             lambda x: f"{x:.0%}"),
            ("steps trained", lambda r: float(r.steps), fmt_int),
        ]
        for label, fn, fmt in specs:
            row = [label]
            for m in ms:
                seed = str(max(seed_entered(m, start))) if label == "final lesson" else DASH
                row += [seed, stat_cell(cell_runs(runs, m, mode), fn, fmt=fmt, what="with data")]
            rows.append(row)
        return md_table(head, rows)

    return per_mode_tables(runs, modes, table)


def _facts_row(f) -> list[str]:
    larger = "front" if f.radius_ratio > 1 else ("back" if f.radius_ratio < 1 else "equal")
    return [fmt_float(f.front_r, 3), fmt_float(f.back_r, 3), f"{fmt_float(f.radius_ratio)} ({larger})",
            fmt_float(f.front_len), fmt_float(f.back_len), fmt_float(f.length_ratio), fmt_float(f.tail_r),
            fmt_float(f.tail_len), fmt_float(f.torso_height), fmt_float(f.mass, 0)]


FACT_HEAD = ["front leg r (m)", "back leg r (m)", "front/back r (thicker)", "front leg length (m)",
             "back leg length (m)", "front/back length", "tail r / default", "tail length / default",
             "torso height (m)", "mass (kg)"]


def claim_c(runs: list[Run], models: list[str], modes: list[str]) -> str:
    order = [r for m in models for mode in modes for r in cell_runs(runs, m, mode)]
    default = BodyFacts.of(Genome.default())
    rows = [["default body", DASH, DASH, DASH, DASH] + _facts_row(default)]
    for r in order:
        b = r.final_body()
        if b is None:
            rows.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), "no generation yet"]
                        + [DASH] * len(FACT_HEAD))
            continue
        rows.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), str(b.generation)]
                    + _facts_row(BodyFacts.of(b.genome)))
    best = md_table(["run", "T", "mode", "seed", "generation"] + FACT_HEAD, rows)
    prow = []
    for r in order:
        pf = population_facts(r)
        gens = r.last_generations()
        span = f"{gens[0]}–{gens[-1]} ({pf.n} bodies)" if pf else "no generation yet"
        prow.append([f"`{r.name}`{r.mark()}", f"{r.torque:g}", r.mode, str(r.seed), span]
                    + (_facts_row(pf) if pf else [DASH] * len(FACT_HEAD)))
    pop = md_table(["run", "T", "mode", "seed", "generations"] + FACT_HEAD, prow)
    # torso height vs T, mutated models, per mode: mean over seeds
    trow = []
    for mode in modes:
        row = [mode]
        for m in MODELS[:3]:
            rs = [r for r in cell_runs(runs, m, mode)]
            row.append(stat_cell(rs, lambda r: (BodyFacts.of(r.final_body().genome).torso_height
                                                if r.final_body() else None), fmt=lambda x: f"{x:.2f}",
                                 what="with a body"))
            row.append(stat_cell(rs, lambda r: (population_facts(r).torso_height if population_facts(r) else None),
                                 fmt=lambda x: f"{x:.2f}", what="with a body"))
        trow.append(row)
    thead = ["mode"] + [f"T = {model_torque(m, runs):g} {w}" for m in MODELS[:3]
                        for w in ("final best", f"population, last {LAST_GENERATIONS}")]
    return fill("results", "claim_c", best=best, population=pop, heights=md_table(thead, trow),
                last_generations=LAST_GENERATIONS, default_height=f"{default.torso_height:.2f}")[:-1]


def genome_table(bodies: list[tuple[str, Genome]]) -> str:
    head = ["section (x / y / z)"] + [name for name, _ in bodies]
    rows = []
    for i, sec in enumerate(quadruped.SECTIONS):
        rows.append([sec.replace("_", " ")] + [" / ".join(f"{v:.2f}" for v in g.scales[i]) for _, g in bodies])
    return md_table(head, rows)
