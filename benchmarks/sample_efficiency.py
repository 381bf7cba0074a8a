"""Sample efficiency of training settings, across seeds: K seeds x C configs, lessons and returns compared.

One training run per (config, seed): the configs and seeds become a sweep (``sweep_spec``: a
setting per config) that ``gaitforge sweep`` trains on a local Ray, ``--parallel`` runs at a
time of one thread each (results do not depend on the thread count; 2 on a 2-core machine:
~50 % more steps/s in all than one 2-thread run).  A config is ``NAME=KEY=VALUE,KEY=VALUE``
(``--set`` overrides of the preset; ``NAME=`` for the preset as is).  Runs go to
``OUT/NAME-sK``; one that finished is reused, one that was killed is resumed, so the script can
be stopped and started again (``gaitforge sweep-report OUT`` summarises them too).

It prints, and writes to ``OUT/efficiency.md`` and ``OUT/efficiency.json`` (beside the sweep's own
``summary.md``):
  - per config and seed: the step at which each lesson was entered;
  - per config: for each lesson, how many seeds reached it and the median entry step
    (a seed that never reached it counts as later than any that did; the median is
    "not reached" when fewer than half did);
  - the curriculum progress, mean lesson over the run's steps (higher: further, sooner);
  - the mean episode return over the last 20 % of steps, and each run's steps/s (shared with
    the runs beside it: not a speed measurement, ``gaitforge bench`` is);
and draws ``OUT/lessons.png`` (lesson against steps, every seed) and ``OUT/returns.png``
(median episode return per config against steps, band: min to max over seeds).

Usage:
  python benchmarks/sample_efficiency.py --configs epochs5= epochs3=ppo.n_epochs=3 \\
      --seeds 0 1 2 3 4 5 --steps 1000000
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent


@dataclass
class Config:
    name: str
    overrides: list[str] = field(default_factory=list)  #: KEY=VALUE strings for --set


def parse_config(text: str) -> Config:
    """``NAME=KEY=VALUE,KEY=VALUE`` or ``NAME=`` -> Config; ValueError with one line if malformed."""
    name, sep, rest = text.partition("=")
    if not sep or not name or not all(c.isalnum() or c in "-_." for c in name):
        raise ValueError(f"--configs {text!r}: expected NAME=KEY=VALUE[,KEY=VALUE...] or NAME= "
                         "(NAME of letters, digits, - _ .)")
    # A comma starts the next override only before KEY=: list values keep theirs (ppo.net_arch=[128,128]).
    overrides = [s for s in re.split(r",(?=[A-Za-z_][\w.]*=)", rest) if s]
    for s in overrides:
        if "=" not in s or not s.partition("=")[0]:
            raise ValueError(f"--configs {text!r}: override {s!r} is not KEY=VALUE")
    return Config(name, overrides)


def sweep_spec(configs: list[Config], seeds: list[int], preset: str, steps: int) -> dict:
    """The configs and seeds as a sweep file's mapping (``gaitforge sweep``): a setting per config."""
    return {"preset": preset, "seeds": list(seeds), "steps": steps,
            "settings": [{"name": c.name, "set": list(c.overrides)} for c in configs]}


def run_dir(out: Path, name: str, seed: int) -> Path:
    """Where the sweep puts a config's run of a seed."""
    return out / f"{name}-s{seed}"


def run_all(configs: list[Config], seeds: list[int], out: Path, preset: str, steps: int,
            parallel: int, log=print) -> None:
    """Train every (config, seed) not finished yet: ``gaitforge sweep`` (a local Ray), `parallel` runs at a
    time of one thread each.  A finished run is skipped (a longer one too), a killed one resumes, a
    shorter one is extended; a run directory of another config, or anything else where a run goes, is a
    one-line ValueError before anything starts."""
    import tempfile

    import yaml

    with tempfile.NamedTemporaryFile("w", suffix=".yaml", prefix="sample-efficiency-", delete=False) as f:
        yaml.safe_dump(sweep_spec(configs, seeds, preset, steps), f, sort_keys=False)
    try:
        cmd = [sys.executable, "-m", "gaitforge.cli", "sweep", f.name, "--out", str(out), "--jobs", str(parallel),
               "--threads-per-run", "1", "--no-progress"]
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env={**os.environ, "PYTHONUNBUFFERED": "1"})
        for line in p.stdout:
            log(line.rstrip("\n"))
        err = p.stderr.read().strip().splitlines()
        p.wait()
    finally:
        os.unlink(f.name)
    if p.returncode == 2:  # the sweep's one-line error: bad input, nothing started
        raise ValueError(err[-1].removeprefix("gaitforge: error: ") if err else "gaitforge sweep: bad input")
    if p.returncode != 0:
        raise RuntimeError(f"gaitforge sweep failed (exit {p.returncode}): {err[-1] if err else 'no output'}")


def _lesson_progress(lessons: list[tuple[int, int]], total: int) -> float:
    """Mean lesson over steps [0, total]: sum of lesson x steps spent in it, / total."""
    acc, pts = 0.0, sorted(lessons) + [(total, None)]
    for (s0, les), (s1, _) in zip(pts, pts[1:]):
        acc += les * (min(s1, total) - min(s0, total))
    return acc / total if total else float(pts[0][1] or 0)


def summarize(configs: list[Config], seeds: list[int], out: Path, steps: int) -> dict:
    """Read every run (report.runs.RunData: a corrupt one is a one-line error) into one summary dict."""
    from gaitforge.report.runs import RunData

    summary: dict = {"steps": steps, "seeds": seeds, "configs": {}}
    for c in configs:
        per_seed = {}
        for s in seeds:
            run = RunData(run_dir(out, c.name, s))
            m = []  # a longer run: its generations up to the one that reaches `steps`
            for r in run.metrics:
                m.append(r)
                if r["steps"] >= steps:
                    break
            total = int(m[-1]["steps"]) if m else 0
            entries = {int(le["lesson"]): int(le["step"]) for le in run.lessons if int(le["step"]) <= total}
            tail = [r for r in m if r["steps"] > 0.8 * total]
            rets = [r["episode_return_mean"] for r in tail if r["episode_return_mean"] == r["episode_return_mean"]]
            per_seed[s] = {
                "lesson_entered": entries,
                "final_lesson": max(entries, default=run.cfg.curriculum.start_lesson),
                "lesson_progress": _lesson_progress(sorted((v, k) for k, v in entries.items()), total),
                "return_last20pct": statistics.fmean(rets) if rets else None,
                "steps_per_s": total / m[-1]["wall_time"] if m and m[-1]["wall_time"] else None,
                "steps": total,
                "curve": [(int(r["steps"]), float(r["episode_return_mean"])) for r in m],
                "lesson_curve": [(int(r["steps"]), int(r["lesson"])) for r in m],
            }
        max_lesson = max(max(p["lesson_entered"]) for p in per_seed.values())
        lessons = {}
        for le in range(2, max_lesson + 1):
            # Censored median: a seed that never entered counts as +inf (later than any that did).
            xs = sorted(p["lesson_entered"].get(le, float("inf")) for p in per_seed.values())
            med = statistics.median(xs)
            lessons[le] = {"reached": sum(x != float("inf") for x in xs),
                           "median_step": None if med == float("inf") else med}
        prog = [p["lesson_progress"] for p in per_seed.values()]
        rets = [p["return_last20pct"] for p in per_seed.values() if p["return_last20pct"] is not None]
        sps = [p["steps_per_s"] for p in per_seed.values() if p["steps_per_s"]]
        summary["configs"][c.name] = {
            "overrides": c.overrides, "seeds": per_seed, "lessons": lessons,
            "lesson_progress_median": statistics.median(prog), "lesson_progress_mean": statistics.fmean(prog),
            "return_last20pct_median": statistics.median(rets) if rets else None,
            "steps_per_s_median": statistics.median(sps) if sps else None,
        }
    return summary


def _k(x) -> str:
    return "-" if x is None else f"{x / 1000:.0f} k"


def markdown(summary: dict) -> str:
    """The summary as Markdown tables."""
    seeds = summary["seeds"]
    cfgs = summary["configs"]
    max_lesson = max([2] + [max(c["lessons"], default=2) for c in cfgs.values()])
    lines = [f"Steps at which each lesson was entered ({summary['steps']:,} steps per run; '-': not reached)", ""]
    lines.append("| config | seed | " + " | ".join(f"L{le}" for le in range(2, max_lesson + 1))
                 + " | final lesson | mean lesson | return, last 20 % | steps/s (shared machine) |")
    lines.append("|---|---|" + "---|" * (max_lesson - 1) + "---|---|---|---|")
    for name, c in cfgs.items():
        for s in seeds:
            p = c["seeds"][s]
            cells = [_k(p["lesson_entered"].get(le)) for le in range(2, max_lesson + 1)]
            ret = "-" if p["return_last20pct"] is None else f"{p['return_last20pct']:.1f}"
            sps = "-" if not p["steps_per_s"] else f"{p['steps_per_s']:,.0f}"
            lines.append(f"| {name} | {s} | " + " | ".join(cells)
                         + f" | {p['final_lesson']} | {p['lesson_progress']:.2f} | {ret} | {sps} |")
    lines += ["", "Per config, over seeds: seeds that entered each lesson, and the median entry step "
              "(a seed that never did counts as later than all that did)", ""]
    lines.append("| config | " + " | ".join(f"L{le}" for le in range(2, max_lesson + 1))
                 + " | median mean lesson | median return, last 20 % | median steps/s |")
    lines.append("|---|" + "---|" * (max_lesson - 1) + "---|---|---|")
    n = len(seeds)
    for name, c in cfgs.items():
        cells = []
        for le in range(2, max_lesson + 1):
            r = c["lessons"].get(le, {"reached": 0, "median_step": None})
            cells.append(f"{r['reached']}/{n}, {_k(r['median_step'])}")
        ret = "-" if c["return_last20pct_median"] is None else f"{c['return_last20pct_median']:.1f}"
        sps = "-" if not c["steps_per_s_median"] else f"{c['steps_per_s_median']:,.0f}"
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {c['lesson_progress_median']:.2f} | {ret} | {sps} |")
    return "\n".join(lines) + "\n"


def _save(plt, fig, ax, path: Path, ylabel: str, title: str) -> Path:
    """Label, legend and grid one chart, and write it as a PNG."""
    ax.set_xlabel("environment steps (summed over the population)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plots(summary: dict, out: Path) -> list[Path]:
    """lessons.png (every seed's lesson against steps) and returns.png (median return per config, band min-max)."""
    import matplotlib
    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt
    import numpy as np

    colors = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    paths = []
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for k, (name, c) in enumerate(summary["configs"].items()):
        for j, (s, p) in enumerate(c["seeds"].items()):
            pts = sorted((v, int(le)) for le, v in p["lesson_entered"].items()) + [(p["steps"], None)]
            xs = [a for a, _ in pts]
            ys = [b for _, b in pts[:-1]] + [pts[-2][1]]
            ax.step(xs, np.array(ys) + 0.06 * (k - 0.5), where="post", color=colors[k % 6], alpha=0.75,
                    lw=1.4, label=name if j == 0 else None)
    paths.append(_save(plt, fig, ax, out / "lessons.png", "lesson (offset per config)",
                       "Curriculum progress, every seed"))

    fig, ax = plt.subplots(figsize=(10, 4.5))
    for k, (name, c) in enumerate(summary["configs"].items()):
        curves = [p["curve"] for p in c["seeds"].values()]
        n = min(len(cv) for cv in curves)
        if n == 0:
            continue
        x = np.array([pt[0] for pt in curves[0][:n]])
        y = np.array([[pt[1] for pt in cv[:n]] for cv in curves])
        ax.plot(x, np.nanmedian(y, axis=0), color=colors[k % 6], lw=1.8, label=f"{name}: median of {len(curves)}")
        ax.fill_between(x, np.nanmin(y, axis=0), np.nanmax(y, axis=0), color=colors[k % 6], alpha=0.15)
    paths.append(_save(plt, fig, ax, out / "returns.png", "mean episode return per generation",
                       "Episode return (line: median over seeds, band: min to max); lessons change the task"))
    return paths


def main(argv: list[str] | None = None) -> int:
    from gaitforge.errors import UserError
    from gaitforge.run.store import RunDirError

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--configs", nargs="+", required=True, metavar="NAME=OVERRIDES",
                    help="configs to compare, e.g. epochs5= epochs3=ppo.n_epochs=3")
    ap.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2, 3, 4, 5])
    ap.add_argument("--steps", type=int, default=1_000_000, help="env steps per run")
    ap.add_argument("--preset", default="default")
    ap.add_argument("--parallel", type=int, default=2, help="training processes at a time (each 1 thread)")
    ap.add_argument("--out", type=Path, default=Path("runs/sample-efficiency"))
    ap.add_argument("--summary-only", action="store_true", help="train nothing; summarise the runs there")
    args = ap.parse_args(argv)
    try:
        configs = [parse_config(t) for t in args.configs]
        if len({c.name for c in configs}) != len(configs):
            raise ValueError("--configs: names must differ")
        if args.steps < 1 or args.parallel < 1 or len(set(args.seeds)) != len(args.seeds):
            raise ValueError("--steps and --parallel must be >= 1 and --seeds distinct")
        if not args.summary_only:
            run_all(configs, args.seeds, args.out, args.preset, args.steps, args.parallel)
        summary = summarize(configs, args.seeds, args.out, args.steps)
    except (ValueError, RuntimeError, OSError, UserError, RunDirError) as e:  # UserError, RunDirError: a bad run dir
        print(f"error: {e}", file=sys.stderr)
        return 2
    text = markdown(summary)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "efficiency.md").write_text(text)
    (args.out / "efficiency.json").write_text(json.dumps(summary, indent=1, default=str))
    for p in plots(summary, args.out):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
