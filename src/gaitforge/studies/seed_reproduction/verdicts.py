"""Whether each of the seed's claims (a) to (c) holds in our finished runs."""

from __future__ import annotations

import math

import numpy as np

from ...body.genome import Genome
from .bodies import BodyFacts, population_facts
from .cells import fmt_int
from .runs import MODELS, Run, model_torque, seed_entered
from .tables import cell_runs, mode_lessons


#: A pair of legs is "large" against the other when its radius is at least this many times the other's.
LARGE_PAIR_RATIO = 1.5
#: The tail "shrinks" when its length is below this fraction of the default tail's.
SHRUNK_TAIL = 0.8


def _finished(runs: list[Run]) -> list[Run]:
    """Verdicts count finished runs only: an unfinished one is still moving."""
    return [r for r in runs if r.finished]


def _unfinished_note(runs: list[Run], mode: str) -> str:
    n = sum(1 for r in runs if r.mode == mode and not r.finished)
    return f" ({n} unfinished run{'s' if n != 1 else ''} of this mode not counted)" if n else ""


def verdict_word(n_yes: int, n: int) -> str:
    return "holds" if n_yes > n / 2 else "does not hold" if n_yes == 0 else "holds for some runs"


def _reach(runs: list[Run], lesson: int) -> tuple[float | None, int, int]:
    """(mean step lesson was entered over the runs that entered it, how many did, how many runs)."""
    have = [r.entered[lesson] for r in runs if lesson in r.entered]
    return (float(np.mean(have)) if have else None), len(have), len(runs)


def verdict_a(runs: list[Run], modes: list[str]) -> str:
    """Claim (a) per mode: is lesson 5 entered sooner as T rises (125 < 250 < 500)?"""
    out = []
    for mode in modes:
        lessons = mode_lessons(runs, mode)
        if lessons is None:
            out.append(f"- **{mode}**: not measured yet (no runs).")
            continue
        last = lessons[1] - 1
        cells = [(model_torque(m, runs), _reach(_finished(cell_runs(runs, m, mode)), last)) for m in MODELS[:3]]
        cells = [(t, c) for t, c in cells if c[2]]
        note = _unfinished_note(runs, mode)
        if len(cells) < 2:
            out.append(f"- **{mode}**: not measured yet (finished runs of {len(cells)} of the 3 mutated models)"
                       f"{note}.")
            continue
        # never entered counts as later than any step; order by T must give decreasing steps
        key = [(c[0] if c[0] is not None else math.inf) for _, c in cells]
        ok = all(a > b for a, b in zip(key, key[1:])) and not math.isinf(key[-1])
        txt = ", ".join(f"T = {t:g}: {fmt_int(c[0]) if c[0] is not None else 'not entered'} ({c[1]}/{c[2]})"
                        for t, c in cells)
        out.append(f"- **{mode}: {'holds' if ok else 'does not hold'}**: lesson {last} "
                   f"entered at {txt}" + ("" if len(cells) == 3 else f" (only {len(cells)} of 3 models have runs)")
                   + f"{note}.")
    return "\n".join(out)


def verdict_b(runs: list[Run], modes: list[str]) -> str:
    """Claim (b) per mode: does model 3 (mutation) enter lesson 5 sooner than model 4 (none), and by how much?"""
    seed3, seed4 = seed_entered("seed-model3"), seed_entered("seed-model4")
    last_seed = max(seed3)
    out = []
    for mode in modes:
        lessons = mode_lessons(runs, mode)
        r3, r4 = _finished(cell_runs(runs, "seed-model3", mode)), _finished(cell_runs(runs, "seed-model4", mode))
        if lessons is None or not r3 or not r4:
            out.append(f"- **{mode}**: not measured yet (needs finished runs of both model 3 and model 4)"
                       f"{_unfinished_note(runs, mode)}.")
            continue
        last = lessons[1] - 1
        (a, na, NA), (b, nb, NB) = _reach(r3, last), _reach(r4, last)
        if a is None:
            out.append(f"- **{mode}: does not hold** so far: model 3 has not entered lesson {last} (0/{NA}).")
            continue
        if b is None:
            out.append(f"- **{mode}: holds**: model 3 entered lesson {last} at {fmt_int(a)} ({na}/{NA}); model 4 "
                       f"never did (0/{NB}).")
            continue
        ratio = b / a
        out.append(f"- **{mode}: {'holds' if a < b else 'does not hold'}**: lesson {last} entered at {fmt_int(a)} "
                   f"with mutation ({na}/{NA}) against {fmt_int(b)} without ({nb}/{NB}), {ratio:.1f}× the steps "
                   f"(the seed: {fmt_int(seed3[last_seed])} against {fmt_int(seed4[last_seed])}, "
                   f"{seed4[last_seed] / seed3[last_seed]:.1f}×).")
    return "\n".join(out)


def verdict_c(runs: list[Run], modes: list[str]) -> str:
    """Claim (c) per mode, from the population means of the last generations of the mutated models."""
    out = []
    for mode in modes:
        rs = [(r, population_facts(r)) for m in MODELS[:3] for r in _finished(cell_runs(runs, m, mode))]
        rs = [(r, f) for r, f in rs if f is not None]
        if not rs:
            out.append(f"- **{mode}**: not measured yet (no finished mutated run){_unfinished_note(runs, mode)}.")
            continue
        big = [r for r, f in rs if max(f.radius_ratio, 1 / f.radius_ratio) >= LARGE_PAIR_RATIO]
        short = [r for r, f in rs if f.tail_len < SHRUNK_TAIL]
        out.append(f"- **{mode}, one large pair of legs: {verdict_word(len(big), len(rs))}**: in {len(big)} of "
                   f"{len(rs)} mutated runs one pair's radius is ≥ {LARGE_PAIR_RATIO:g}× the other's "
                   f"({', '.join(f'`{r.name}`' for r in big) or 'none'}).")
        out.append(f"- **{mode}, the tail shrinks: {verdict_word(len(short), len(rs))}**: in {len(short)} of {len(rs)} "
                   f"the tail is shorter than {SHRUNK_TAIL:g} of the default "
                   f"(lengths / default: {', '.join(f'{f.tail_len:.2f}' for _, f in rs)}).")
        hs = []
        for m in MODELS[:3]:
            fs = [f.torso_height for r, f in rs if r.model == m]
            if fs:
                hs.append((model_torque(m, runs), float(np.mean(fs))))
        if len(hs) < 2:
            out.append(f"- **{mode}, taller as T grows**: not measured yet (one T only).")
        else:
            up = all(a[1] < b[1] for a, b in zip(hs, hs[1:]))
            rest = BodyFacts.of(Genome.default()).torso_height
            taller = all(h > rest for _, h in hs)
            word = "holds" if up else ("partly: all taller than the default body, but not in order of T" if taller
                                       else "does not hold")
            heights = ", ".join(f"T = {t:g}: {h:.2f} m" for t, h in hs)
            out.append(f"- **{mode}, taller as T grows: {word}**: torso height {heights} (default body {rest:.2f} m).")
    return "\n".join(out)
