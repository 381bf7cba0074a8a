"""The page: its fields filled from the runs, the kept blocks a person writes, and the figures' folder."""

from __future__ import annotations

from pathlib import Path

from ...body.genome import Genome
from ...errors import UserError
from .. import fill, md_table, paragraphs
from .claims import claim_a, claim_b, claim_c, genome_table
from .figures import SMOOTH, learning_curves
from .gaits import gait_rules, gait_section
from .runs import LAST_GENERATIONS, MODELS, MODES, Run, load_runs, model_order, model_title, model_torque
from .tables import cell_runs, count_range, runs_section, table2_section
from .verdicts import verdict_a, verdict_b, verdict_c


VERDICT_START = "<!-- human verdict: start (kept when gaitforge results rebuilds this page) -->"
VERDICT_END = "<!-- human verdict: end -->"
VERDICT_PLACEHOLDER = ("_No notes yet from a person who has watched the videos "
                       "(`gaitforge play RUN --video FILE` on the full run directories); "
                       "`gaitforge results` never writes this block._")
DISCUSSION_START = "<!-- discussion: start (kept when gaitforge results rebuilds this page) -->"
DISCUSSION_END = "<!-- discussion: end -->"
DISCUSSION_PLACEHOLDER = "_No discussion written yet; `gaitforge results` never writes this block._"


def _kept_block(out: Path, start: str = VERDICT_START, end: str = VERDICT_END,
                  placeholder: str = VERDICT_PLACEHOLDER) -> str:
    """The text between the markers start and end in the page out as it is now, else the placeholder."""
    if out.is_file():
        text = out.read_text()
        a, b = text.find(start), text.find(end)
        if a >= 0 and b > a:
            kept = text[a + len(start):b].strip("\n")
            if kept.strip():
                return kept
    return placeholder


def _prepare(out: Path) -> Path:
    if out.suffix.lower() != ".md":
        raise UserError(f"--out must name a Markdown file (.md), got {out}")
    if out.is_dir():
        raise UserError(f"--out {out} is a directory")
    figs = out.parent / out.stem.lower()
    if figs == out:
        figs = out.parent / (out.stem.lower() + "_files")
    try:
        figs.mkdir(parents=True, exist_ok=True)
        probe = figs / ".gaitforge_write_test"
        probe.write_text("")
        probe.unlink()
        if out.exists():
            with open(out, "a"):
                pass
    except OSError as e:
        raise UserError(f"cannot write {out} and its figures in {figs}: {e.strerror or e}") from None
    for old in list(figs.glob("curves_*.png")) + list(figs.glob("body_*.png")):
        old.unlink()
    return figs


def build_results(src: str | Path, out: str | Path = "docs/RESULTS.md", *, log=print) -> Path:
    """Write the results page `out` and its figures from the run folders in `src`; returns `out`."""
    runs = load_runs(src)
    out = Path(out)
    figs = _prepare(out)
    models = [m for m in model_order(runs) if m in MODELS or any(r.model == m for r in runs)]
    present_modes = sorted({r.mode for r in runs}, key=lambda x: (MODES.index(x) if x in MODES else 9, x))
    modes = list(MODES) + [m for m in present_modes if m not in MODES]
    fields = {"src": Path(src).as_posix(), "figs": figs.name, "verdict_start": VERDICT_START,
              "verdict": _kept_block(out), "verdict_end": VERDICT_END, "discussion_start": DISCUSSION_START,
              "discussion": _kept_block(out, DISCUSSION_START, DISCUSSION_END, DISCUSSION_PLACEHOLDER),
              "discussion_end": DISCUSSION_END}
    fields.update(_found_fields(runs, models, modes))
    fields.update(_figure_fields(runs, models, modes, figs, log))
    fields.update(_claim_fields(runs, models, modes))
    fields.update(gait_rules(runs[0]))
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(fill("results", "page", **fields))
    return out


def _found_fields(runs: list[Run], models: list[str], modes: list[str]) -> dict[str, str]:
    """The page's header counts, the runs table and Table 2."""
    from ...report.runs import SEED_TABLE2

    filled = [n for n in (len(cell_runs(runs, m, mode)) for m in models for mode in modes) if n]
    cfg = runs[0].data.cfg
    start, last = int(cfg.curriculum.start_lesson), len(cfg.lesson_list()) - 1
    model3 = SEED_TABLE2["seed-model3"][:last - start]
    unfinished = sum(not r.finished for r in runs)
    return {
        "runs": f"{len(runs)} run{'s' if len(runs) != 1 else ''}", "finished": str(len(runs) - unfinished),
        "unfinished": str(unfinished), "filled": str(len(filled)), "cells": str(len(models) * len(modes)),
        "models": str(len(models)), "modes": str(len(modes)),
        "seeds": f"{count_range(filled)} seed{'s' if max(filled, default=0) != 1 else ''}",
        "runs_section": runs_section(runs, models, modes), "last_lesson": str(last),
        "seed_model3_sum": " + ".join(f"{v:,}" for v in model3) + f" = {sum(model3):,}",
        "table2": paragraphs(fill("results", "table2_mode", mode=mode, table=table2_section(runs, models, mode),
                                  no_runs="" if any(r.mode == mode for r in runs)
                                  else fill("results", "table2_no_runs", mode=mode) + "\n")
                             for mode in modes),
    }


def _figure_fields(runs: list[Run], models: list[str], modes: list[str], figs: Path, log) -> dict[str, str]:
    """Draw the learning curves and render the best bodies into `figs`; the page's figure sections."""
    from ...media.stills import render_stills
    from ...run.store import Body

    curves = []
    for mode in modes:
        f = figs / f"curves_{mode}.png"
        curves.append(fill("results", "curve", mode=mode, figs=figs.name, file=f.name)
                      if learning_curves(runs, mode, models, f) else fill("results", "no_curve", mode=mode))
    todo = [(Body(Genome.default(), "default body (every scale 1)"), "body_default.png")]
    todo += [(b, f"body_{r.data.slug}.png") for r in runs if (b := r.final_body()) is not None]
    log(f"rendering {len(todo)} bod{'y' if len(todo) == 1 else 'ies'} ...")
    stills = render_stills(todo, runs[0].data.cfg.body_config(), figs, progress=False)
    default = stills["body_default.png"]
    return {"smooth": str(SMOOTH), "curves": paragraphs(curves), "default_mass": f"{default.mass:.0f}",
            "default_height": f"{default.height:.2f}",
            "bodies": paragraphs(_model_bodies(runs, m, modes, stills, figs.name) for m in models)}


def _model_bodies(runs: list[Run], model: str, modes: list[str], stills: dict, rel: str) -> str:
    """One model's section of the best bodies: a still of each run's final best body and their genomes."""
    rs = [r for mode in modes for r in cell_runs(runs, model, mode)]
    if not rs:
        return fill("results", "model_no_bodies", title=model_title(model))
    imgs, caps, bodies = [], [], []
    for r in rs:
        b = r.final_body()
        col = f"{r.mode}, seed {r.seed}{r.mark()}"
        if b is None:
            imgs.append("no generation yet")
            caps.append(col)
            continue
        s = stills[f"body_{r.data.slug}.png"]
        imgs.append(f'<img src="{rel}/{s.file}" width="240" alt="{r.name}">')
        caps.append(f"{col}: generation {b.generation}, fitness {b.fitness:.1f}, {s.mass:.0f} kg, "
                    f"torso {s.height:.2f} m up")
        bodies.append((f"{r.mode}, seed {r.seed}", b.genome))
    tables = md_table([f"`{r.name}`" for r in rs], [imgs, caps])
    if bodies:
        tables += "\n\n" + genome_table(bodies)
    return fill("results", "model_bodies", title=model_title(model), tables=tables)


def _claim_fields(runs: list[Run], models: list[str], modes: list[str]) -> dict[str, str]:
    """The measurements and verdicts of the seed's claims (a) to (d)."""
    return {"mutated_torques": ", ".join(f"{model_torque(m, runs):g}" for m in MODELS[:3]),
            "model3_torque": f"{model_torque('seed-model3', runs):g}", "last_generations": str(LAST_GENERATIONS),
            "claim_a": claim_a(runs, models, modes), "verdict_a": verdict_a(runs, modes),
            "claim_b": claim_b(runs, modes), "verdict_b": verdict_b(runs, modes),
            "claim_c": claim_c(runs, models, modes), "verdict_c": verdict_c(runs, modes),
            "gaits": gait_section(runs, models, modes)}
