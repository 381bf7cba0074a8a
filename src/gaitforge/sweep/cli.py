"""``gaitforge sweep`` and ``gaitforge sweep-report``: many runs (seeds x settings) on Ray, and their summary.

Ray is imported only when a sweep starts (``runner.start_ray``): ``gaitforge train`` and the
other commands do not pay for it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import UserError, seed_arg


def _positive(flag: str, v: int | None) -> None:
    if v is not None and v < 1:
        raise UserError(f"{flag} {v}: must be >= 1")


def _sweep(args: argparse.Namespace) -> int:
    from .runner import check_address, node_cpus, plan, run_sweep, start_ray
    from .spec import check_runs, load_spec, spec_from_dict, with_overrides
    from .store import SweepDir

    for flag, v in (("--jobs", args.jobs), ("--threads-per-run", args.threads_per_run), ("--steps", args.steps)):
        _positive(flag, v)
    if args.retries < 0:
        raise UserError(f"--retries {args.retries}: must be >= 0")
    # 1. Everything is checked before anything is written or started.
    if args.resume:
        if args.file or args.out:
            raise UserError("--resume DIR continues a sweep with its saved sweep file; drop SWEEP.yaml and --out")
        sweep = SweepDir.open(args.resume)
        meta = sweep.meta()
        source = meta.get("source")
        d = {k: v for k, v in meta["spec"].items() if v is not None}
        spec = spec_from_dict(with_overrides(d, args.steps, args.seeds), f"{sweep.path}/sweep.json")
        where = f"{sweep.path}/sweep.json"
    else:
        if not args.file:
            raise UserError("give a sweep file (gaitforge sweep SWEEP.yaml) or --resume DIR")
        spec = load_spec(args.file, args.steps, args.seeds)
        source, where = str(Path(args.file).resolve()), args.file
        sweep = SweepDir(Path(args.out) if args.out else Path("runs") / Path(args.file).stem)
    runs = check_runs(spec, where)
    if not args.resume:  # UserError unless absent, empty, a sweep, or only this sweep's runs
        SweepDir.check_new_or_ours(sweep.path, [r.name for r, _ in runs])
    if args.address is not None:
        check_address(args.address)
    threads = args.threads_per_run or 1
    if args.jobs and not args.threads_per_run and args.address is None:
        import os

        threads = max(1, (os.cpu_count() or 1) // args.jobs)
    if sweep.path.is_dir():  # resuming: every run directory must hold what the sweep expects
        states, jobs = plan(sweep, runs, threads)
    if args.dry_run:
        for r, _ in runs:
            print(f"{r.name}: gaitforge train {' '.join(r.train_args(sweep.path / r.name))}")
        return 0

    # 2. Write the sweep's files, hold it, start Ray.
    sweep.path.mkdir(parents=True, exist_ok=True)
    sweep.lock()  # (before sweep.json is written: a second driver changes nothing)
    sweep.write_meta(source, spec.to_dict(), [{"name": r.name, "setting": r.setting, "seed": r.seed} for r, _ in runs])
    states, jobs = plan(sweep, runs, threads)
    if not jobs:  # nothing to train: no Ray
        sweep.write_status([s.row() for s in states])
        return _finish(sweep, states)
    try:
        ray = start_ray(args.address, None)
    except Exception as e:  # Ray's own errors (a head that is not Ray, a version mismatch): one line
        msg = str(e).strip().splitlines()
        raise UserError(f"cannot start Ray{' at ' + args.address if args.address else ''}: "
                        f"{msg[0] if msg else type(e).__name__}") from None
    try:
        cpus = node_cpus(ray)
        if threads > max(cpus, default=0):
            raise UserError(f"--threads-per-run {threads}: no Ray node has that many CPUs (nodes: {cpus})")
        max_jobs = args.jobs or max(1, sum(c // threads for c in cpus))
        where_ray = f"the Ray cluster at {args.address}" if args.address else "a local Ray"
        print(f"sweep {sweep.path}: {len(states)} runs ({len(states) - len(jobs)} finished, "
              f"{len(jobs)} to train), {max_jobs} at a time, {threads} thread(s) each, on {where_ray} "
              f"({sum(cpus)} CPUs on {len(cpus)} node(s))", flush=True)
        try:
            failed = run_sweep(sweep, states, jobs, ray, max_jobs, threads, args.retries, not args.no_progress)
        except KeyboardInterrupt:
            print(f"\ninterrupted; continue with: gaitforge sweep --resume {sweep.path}")
            return 130
    finally:
        ray.shutdown()
    if failed:
        for s in failed:
            print(f"  {s.name}: {s.message}")
        print(f"{len(failed)} of {len(states)} runs failed (logs in {sweep.path}/.logs); "
              f"fix and run again: gaitforge sweep --resume {sweep.path}")
        return 1
    return _finish(sweep, states)


def _finish(sweep, states) -> int:
    from .summary import write_summary

    paths = write_summary(sweep.path)
    print(f"all {len(states)} runs finished in {sweep.path}; summary: {', '.join(str(p) for p in paths)}")
    return 0


def sweep_report(path: str | Path, out: str | Path | None = None) -> int:
    """``gaitforge sweep-report DIR`` (and ``gaitforge report DIR --out OUT`` of a sweep): the summary written
    into `out` (default DIR), its table and files printed."""
    from .summary import write_summary

    for p in write_summary(path, out, print_table=True):
        print(f"wrote {p}")
    return 0


def _sweep_report(args: argparse.Namespace) -> int:
    return sweep_report(args.dir)


def add_sweep_commands(sub) -> None:
    """Add ``sweep`` and ``sweep-report`` to the ``gaitforge`` parser's subcommands."""
    s = sub.add_parser(
        "sweep", help="run many runs (seeds x settings of a sweep file) on Ray; resumable",
        description="Train every run of a sweep file (a base preset or config, a grid or list of --set "
                    "overrides, seeds), each an ordinary run directory under --out, on a local Ray or a "
                    "Ray cluster (--address). Run the same command again (or --resume DIR) after a kill: "
                    "finished runs are skipped, the others resume from their checkpoints.")
    s.add_argument("file", nargs="?", metavar="SWEEP.yaml", help="the sweep file (see sweeps/)")
    s.add_argument("--out", metavar="DIR", help="the sweep directory (default runs/<sweep file name>)")
    s.add_argument("--resume", metavar="DIR", help="continue the sweep in DIR with its saved sweep file")
    s.add_argument("--address", metavar="HOST:PORT",
                   help="join the Ray cluster whose head is there (default: start a local Ray on this machine)")
    s.add_argument("--jobs", type=int, metavar="N",
                   help="runs at a time (default: as many as fit the CPUs Ray sees)")
    s.add_argument("--threads-per-run", type=int, metavar="K",
                   help="CPUs (physics and PPO threads) of each run (default: this machine's cores / --jobs when "
                        "--jobs is given on a local Ray, else 1); results do not depend on it")
    s.add_argument("--steps", type=int, metavar="N", help="total env steps of every run (replaces the file's)")
    s.add_argument("--seeds", type=seed_arg, nargs="+", metavar="S", help="the seeds (replace the file's)")
    s.add_argument("--retries", type=int, default=3, metavar="R",
                   help="times a run whose worker or training process died is started again (default 3)")
    s.add_argument("--dry-run", action="store_true", help="check everything and print each run's train command")
    s.add_argument("--no-progress", action="store_true", help="no progress bar: a line per finished run")
    s.set_defaults(func=_sweep)

    r = sub.add_parser(
        "sweep-report", help="summary of a sweep: lessons, arrivals, final fitness per setting, curves",
        description="Write DIR/summary.md and summary.json (per setting: lesson entry steps, arrivals, final "
                    "fitness, the mean lesson over the run's steps and the mean return over its last 20 %%, "
                    "median and range over seeds; then each seed's lesson entry steps) and one figure of the "
                    "curves per setting (DIR/curves-<setting>.png). Settings compared for sample efficiency "
                    "are a sweep file with a setting each (sweeps/ppo-epochs.yaml).")
    r.add_argument("dir", metavar="DIR", help="a sweep directory (from gaitforge sweep)")
    r.set_defaults(func=_sweep_report)
