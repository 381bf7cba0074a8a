"""``gaitforge train``: start a run from a preset / YAML / --set, or resume one."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Callable

from .. import numerics
from ..errors import seed_arg
from .config import PRESETS, ConfigError, RunConfig, resolve
from .store import RunDir, RunDirError, champion_body


#: The default of ``--threads`` where the flag is not given (as OMP_NUM_THREADS is torch's): several runs side by side
THREADS_ENV = "GAITFORGE_THREADS"


def _threads(args: argparse.Namespace) -> int | None:
    """This process's physics and PPO-update threads: ``--threads``, else $GAITFORGE_THREADS, else None (the
    config's).  Either must be a whole number >= 1."""
    from ..errors import UserError

    if args.threads is not None:
        if args.threads < 1:
            raise UserError(f"--threads {args.threads}: must be >= 1")
        return args.threads
    value = os.environ.get(THREADS_ENV, "").strip()
    if not value:
        return None
    if not value.isdigit() or int(value) < 1:
        raise UserError(f"{THREADS_ENV}={value!r}: must be a whole number >= 1")
    return int(value)


#: What other rooms add to the end of a finished training, each called with (run directory, config, progress bar
#: wanted): report/map.py draws a MAP-Elites run's map.  Registered when the commands are (``commands.py``).
AFTER_TRAINING: list[Callable[[Path, RunConfig, bool], None]] = []


def _train(args: argparse.Namespace) -> int:
    """``gaitforge train``: the run it opens or creates stays locked (``RunDir.lock``) until it returns."""
    held: list[RunDir] = []
    try:
        return _train_held(args, held)
    finally:
        for run in held:
            run.unlock()


def _open_run(args: argparse.Namespace, held: list[RunDir]):
    """The run to train and its config: a resumed run's saved one (with a new --steps as ``extended``, saved only
    once the run has loaded), or a new run from the preset, file and --set overrides.  ``None`` as the run: a
    resumed run already finished, nothing to do."""
    from ..errors import UserError

    extended = None
    try:
        _threads(args)  # a bad thread count is named before anything is created
        if not args.resume:
            over: dict = {}
            if args.steps is not None:
                over["total_steps"] = args.steps
            if args.seed is not None:
                over["seed"] = args.seed
            cfg = resolve(args.preset, args.config, args.set, over)
            out = Path(args.out) if args.out else Path("runs") / f"{args.preset or 'default'}-{time.strftime('%Y%m%d-%H%M%S')}"
            run = RunDir.create(out, cfg.to_dict(), args.preset or "default")
            held.append(run)
            return run, cfg, extended
        if args.preset or args.config or args.set or args.seed is not None or args.out:
            raise UserError("--resume continues a run with its saved config; drop --preset/--config/--set/--seed/--out")
        run = RunDir.open(args.resume)
        saved = run.config()  # read only: an unreadable config is named before anything else
        run.lock()  # before anything is read for writing: one training process per run
        held.append(run)
        cfg = RunConfig.from_dict(saved)
        if args.steps is not None:
            if args.steps < cfg.total_steps:
                raise UserError(f"--steps {args.steps} is below the run's total_steps {cfg.total_steps}")
            cfg.total_steps = args.steps
            cfg.validate()
            extended = cfg.to_dict()
        why = numerics.resume_warning(run.meta().get("numerics"))
        if why:
            print(f"gaitforge: warning: {run.path}: {why}", file=sys.stderr)
        done = run.latest_checkpoint()
        steps_done = int(run.metrics()[-1]["steps"]) if (done and run.metrics()) else 0
        if run.meta().get("status") == "finished" and steps_done >= cfg.total_steps:
            print(f"{run.path}: run already finished ({steps_done:,} of {cfg.total_steps:,} steps); nothing to do")
            return None, cfg, extended
        return run, cfg, extended
    except (ConfigError, RunDirError) as e:
        raise UserError(str(e)) from None


def _print_summary(run: RunDir, s: dict) -> None:
    """The finished training's line, its lessons and its champion."""
    rows = run.metrics()
    last = rows[-1] if rows else {}
    print(f"done: {s['steps']:,} steps, {s['generations']} generations, lesson {s['lesson']}, "
          f"last best fitness {last.get('fitness_max', float('nan')):.1f}, "
          f"{s['steps'] / max(s['wall_time'], 1e-9):.0f} steps/s; results in {run.path}")
    for les in run.lessons():
        print(f"  lesson {les['lesson']} entered at step {les['step']:,}")
    champion = champion_body(run.path)
    if champion is not None:
        c, me = champion
        print(f"  best/: body {me['id']}, the champion of generation {c['generation']} "
              f"({me['arrivals']} of {c['episodes_per_body']} deterministic arrivals in lesson {c['lesson']}, "
              f"mean return {me['mean_return']:.1f})")


def _train_held(args: argparse.Namespace, held: list[RunDir]) -> int:
    from ..errors import UserError
    from .trainer import Trainer

    run, cfg, extended = _open_run(args, held)
    if run is None:
        return 0
    threads = _threads(args)
    if threads is not None:
        # Runtime only (config.yaml keeps its values): results do not depend on thread counts (tested).
        cfg.nthread = threads
        cfg.ppo.train_threads = threads

    try:
        trainer = Trainer(cfg, run)
    except RunDirError as e:
        raise UserError(str(e)) from None
    try:
        gen = trainer.restore()
        if extended is not None:  # (not before: a run that fails to load keeps its config as it was)
            run.write_config(extended)
        whole = cfg.generations * cfg.round_steps
        ends = (f" (it runs to {whole:,}: whole generations of {cfg.round_steps:,} steps)"
                if whole != cfg.total_steps else "")
        if gen >= 0:
            print(f"resuming {run.path} after generation {gen} ({trainer.steps:,} steps) "
                  f"towards {cfg.total_steps:,}{ends}")
        else:
            print(f"training into {run.path}: {cfg.total_steps:,} steps{ends}, population {cfg.population}, "
                  f"T = {cfg.body.torque_multiplier:g}, {cfg.body.actuation}")
        try:
            s = trainer.train(progress=not args.no_progress)
        except KeyboardInterrupt:
            print(f"\ninterrupted; continue with: gaitforge train --resume {run.path}")
            return 130
    except RunDirError as e:
        raise UserError(str(e)) from None
    finally:
        trainer.close()
    _print_summary(run, s)
    for hook in AFTER_TRAINING if not args.no_map else ():
        hook(run.path, cfg, not args.no_progress)
    return 0


def add_train_commands(sub) -> None:
    presets = "; ".join(f"{k}: {p.help}" for k, p in PRESETS.items())
    t = sub.add_parser("train", help="co-evolve bodies and one shared PPO policy",
                       description="Train a population of bodies with one PPO policy and a GA between rounds. "
                                   f"Presets: {presets}.")
    t.add_argument("--preset", choices=list(PRESETS), help="start from a preset (default: 'default')")
    t.add_argument("--config", help="YAML config file (keys as in a run's config.yaml)")
    t.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config key, e.g. --set body.actuation=limb_torque (repeatable)")
    t.add_argument("--steps", type=int, help="total env steps (with --resume: extend the run to this many)")
    t.add_argument("--seed", type=seed_arg, help="random seed (default 0)")
    t.add_argument("--out", help="run directory to create (default runs/<preset>-<time>)")
    t.add_argument("--resume", metavar="RUN_DIR", help="continue a run from its last checkpoint")
    t.add_argument("--threads", type=int, metavar="N",
                   help="physics threads and PPO-update threads of this process (default: $GAITFORGE_THREADS, "
                        "else the config's nthread and ppo.train_threads, 2). Results do not depend on it and it "
                        "is not saved; on a 2-core machine two runs of --threads 1 side by side train more steps "
                        "in all than one of 2 threads (docs/PERFORMANCE.md)")
    t.add_argument("--no-progress", action="store_true", help="no progress bar")
    t.add_argument("--no-map", action="store_true",
                   help="a MAP-Elites run: do not draw its map at the end (gaitforge map RUN draws it later)")
    t.set_defaults(func=_train)
