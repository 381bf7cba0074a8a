"""``gaitforge results DIR``: the seed's experiments (SPEC 6) reproduced side by side, as a Markdown page.

DIR holds one folder per run in the run-directory format, but only its small files
(``gaitforge collect --gait`` copies them: run.json, config.yaml, metrics.csv,
lessons.json, population.jsonl, best/genome.json, best/body.xml, best/history.jsonl).
The page (default ``docs/RESULTS.md``) and its figures (``docs/results/``, named after
the page) are rebuilt from those files alone, every time, so every number on it is a
measurement of those files; the seed's own numbers (its Table 2) are quoted beside them
and labelled as the seed's.

Runs are grouped into cells by model (the run's preset, ``seed-model1`` ... ``seed-model4``;
any other preset gets its own group) and actuation mode (``body.actuation``); the seeds
of a cell are averaged, with their spread (min–max).  Unfinished runs (run.json status
other than ``finished``) are included and marked.  Gaits (stepping, spinning, slithering)
come from each run's ``gait.json`` (``gaitforge gait RUN``: the final policy replayed on the
best body, written by ``gaitforge collect --gait`` for finished runs); a person's notes on the
videos go in a marked block that a rebuild keeps.

One module per concern: ``runs`` (the folders read as ``Run``), ``cells`` (numbers and a cell's spread),
``bodies`` (body proportions), ``figures`` (learning curves), ``tables`` (the runs and Table 2), ``claims`` and
``verdicts`` (claims (a) to (c): measured, then judged), ``gaits`` (claim (d)), ``page`` (the page assembled).
"""

from __future__ import annotations

from .. import add_study_command
from .bodies import BodyFacts, MeanFacts, population_facts
from .gaits import control_dt, gait_rules, gait_section
from .page import VERDICT_PLACEHOLDER, build_results
from .runs import MODELS, MODES, Run, load_runs, seed_entered
from .verdicts import LARGE_PAIR_RATIO, SHRUNK_TAIL, verdict_a, verdict_b, verdict_c

__all__ = ["BodyFacts", "LARGE_PAIR_RATIO", "MODELS", "MODES", "MeanFacts", "Run", "SHRUNK_TAIL",
           "VERDICT_PLACEHOLDER", "add_results_commands", "build_results", "control_dt", "gait_rules",
           "gait_section", "load_runs", "population_facts", "seed_entered", "verdict_a", "verdict_b", "verdict_c"]


def add_results_commands(sub) -> None:
    """Add ``results`` to an argparse subparsers object."""
    add_study_command(
        sub, "results", build_results, default_dir=None, default_out="docs/RESULTS.md",
        help="rebuild docs/RESULTS.md: the seed's experiments reproduced, side by side",
        description="Read the run folders in DIR (the small files that gaitforge collect --population --gait copies) and "
                    "write a Markdown page with its PNG figures beside it: steps per lesson per model and "
                    "actuation mode beside the seed's Table 2, learning curves (mean and spread over seeds), the "
                    "best body of each run with its genome, and measurements for each of the seed's claims.")
