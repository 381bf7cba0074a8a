"""``gaitforge eval`` and ``gaitforge gait``: a run's final policy judged in deterministic episodes.

``add_analysis_commands(sub)`` adds them to the ``gaitforge`` parser's subcommands; heavy imports (mujoco, torch)
wait until a command runs.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..errors import UserError, seed_arg


def add_analysis_commands(sub) -> None:
    """Add ``gait`` and ``eval`` to the ``gaitforge`` parser's subcommands."""
    _add_gait(sub)
    _add_eval(sub)


def _add_gait(sub) -> None:
    g = sub.add_parser(
        "gait", help="measure the gait of a run's final policy on its best body (speed, yaw rate, duty factor, "
                     "touchdowns) and label it",
        description="Replay N deterministic episodes of the run's best body with its final policy and measure "
                    "the gait: speed, progress, yaw rate, turns per metre, torso height and tilt, and each foot's "
                    "duty factor and touchdown rate; label each episode unstable / fell / topples / spins / still / slithers / steps "
                    "/ other (thresholds in gaitforge.analysis.gait). Prints a summary and writes JSON "
                    "(RUN/gait.json unless --out).")
    g.add_argument("run", metavar="RUN", help="run directory")
    g.add_argument("--episodes", type=int, default=5, metavar="N", help="episodes to replay (default 5)")
    g.add_argument("--seed", type=seed_arg, default=0, help="episode i's goal and reset noise come from (seed, i) "
                                                       "(default 0)")
    g.add_argument("--lesson", type=int, metavar="L", help="curriculum lesson (default: the run's last)")
    g.add_argument("--out", metavar="FILE", help="JSON file to write (default RUN/gait.json)")
    g.set_defaults(func=_gait)


def _add_eval(sub) -> None:
    e = sub.add_parser(
        "eval", help="deterministic episodes of a run's final policy on goals it may never have seen: arrivals, "
                     "falls, time to goal, gait",
        description="Replay N deterministic episodes of a run's final policy on a body, with goals at a distance "
                    "and within an angle you choose, and report arrivals, falls (each named: roll, pitch, sank "
                    "or touch), median time to goal, speed "
                    "towards the goal, the share of progress made in the second half (a lunge shows near 0), "
                    "torso height and tilt, and the gait label.")
    e.add_argument("run", metavar="RUN", help="run directory")
    e.add_argument("--body", default="best", metavar="best|default|map:I,J|GENOME.json",
                   help="the run's best body (default), the default body, cell (I, J) of a MAP-Elites run's archive, "
                        "or a genome file")
    e.add_argument("--goal-distance", type=float, default=15.0, metavar="M", help="m from the start (default 15)")
    e.add_argument("--goal-angle", type=float, default=30.0, metavar="DEG",
                   help="goals drawn uniformly within +-DEG of the forward axis (default 30)")
    e.add_argument("--episodes", type=int, default=30, metavar="N", help="episodes (default 30)")
    e.add_argument("--seed", type=seed_arg, default=0, help="episode i's goal and reset noise come from (seed, i)")
    e.add_argument("--time-limit", type=float, metavar="S",
                   help="episode limit in s (default: that of the run's first lesson at least this far; beyond "
                        "every lesson, the farthest one's time per metre walked, scaled to the distance)")
    e.add_argument("--json", metavar="FILE", help="also write the figures as JSON")
    e.add_argument("--course", type=int, metavar="N",
                   help="each episode a course of N goals in a row: when one is reached the next appears at any "
                        "bearing, at a distance within the run's lessons' range; reports the share of courses "
                        "completed (courses_completed) and the goals reached")
    e.add_argument("--bodies", metavar="DIR|FILE.jsonl|random:N",
                   help="evaluate every body of a set (genome files in a folder, a JSONL file, or the N bodies "
                        "'gaitforge body --random N --seed S' draws, S from --seed): a table per body, the share of "
                        "bodies walked (>= 80 %% arrivals) and each body's distance to the nearest trained body")
    e.add_argument("--figure", metavar="FILE.png",
                   help="with --bodies: the zero-shot curve, arrivals against that distance (default: beside --json)")
    e.add_argument("--morph", metavar="A.json:B.json",
                   help="the body changes shape while it walks, from genome A to genome B (the policy is told the "
                        "current genome); 'best' and 'default' may stand for a genome file")
    e.add_argument("--morph-seconds", type=float, default=10.0, metavar="T",
                   help="seconds the --morph takes (default 10)")
    e.add_argument("--genome-obs", choices=("actual", "mean"), default="actual",
                   help="with --bodies: 'mean' holds the observation's genome columns at the trained bodies' mean "
                        "(an ablation: does the policy read the body?)")
    e.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="with --bodies: N worker processes (default 1; the figures are the same for any N)")
    e.add_argument("--no-progress", action="store_true", help="no progress bar (--bodies)")
    e.set_defaults(func=_eval)


def _eval(args: argparse.Namespace) -> int:
    from ..run.store import atomic_write
    from .evaluate import describe, describe_courses, evaluate

    out = Path(args.json) if args.json else None
    if out is not None and out.is_dir():
        raise UserError(f"--json {out} is a directory")
    if args.course is not None and args.course < 1:
        raise UserError(f"--course must be a whole number of goals >= 1, got {args.course}")
    given = [f for f, v in (("--course", args.course), ("--bodies", args.bodies), ("--morph", args.morph)) if v]
    if len(given) > 1:
        raise UserError(f"{' and '.join(given)} go one at a time")
    if (args.figure or args.genome_obs != "actual" or args.jobs != 1) and not args.bodies:
        raise UserError("--figure, --genome-obs and --jobs go with --bodies")
    if args.bodies:
        from .bodies import describe_bodies, evaluate_bodies, plot_zero_shot

        doc = evaluate_bodies(args.run, args.bodies, seed=args.seed, goal_distance=args.goal_distance,
                              goal_angle=args.goal_angle, episodes=args.episodes, time_limit=args.time_limit,
                              progress=not args.no_progress, genome_obs=args.genome_obs, jobs=args.jobs)
        print(describe_bodies(doc))
        fig = Path(args.figure) if args.figure else (out.with_suffix(".png") if out is not None else None)
        if fig is not None:
            try:
                print(f"wrote {plot_zero_shot([doc], fig)}")
            except OSError as e:
                raise UserError(f"cannot write {fig}: {e.strerror or e}") from None
    elif args.course:
        doc = evaluate(args.run, body=args.body, goal_distance=args.goal_distance, goal_angle=args.goal_angle,
                       episodes=args.episodes, seed=args.seed, time_limit=args.time_limit, course=args.course)
        print(describe_courses(doc))
    else:
        morph = None
        if args.morph:
            parts = args.morph.split(":")
            if len(parts) != 2 or not all(parts):
                raise UserError(f"--morph {args.morph}: expected A.json:B.json")
            if args.body != "best":
                raise UserError("--morph names its first body itself: leave --body out")
            args.body, morph = parts
        doc = evaluate(args.run, body=args.body, goal_distance=args.goal_distance, goal_angle=args.goal_angle,
                       episodes=args.episodes, seed=args.seed, time_limit=args.time_limit, morph=morph,
                       morph_seconds=args.morph_seconds)
        print(describe(doc))
    if out is not None:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            atomic_write(out, json.dumps(doc, indent=2) + "\n")
        except OSError as e:
            raise UserError(f"cannot write {out}: {e.strerror or e}") from None
        print(f"wrote {out}")
    return 0


def _gait(args: argparse.Namespace) -> int:
    from ..run.store import RunData
    from .gait import describe, measure_run, write_json

    run = RunData(args.run)
    out = run.path / "gait.json" if args.out is None else Path(args.out)
    check_writable(out, "--out")
    doc = measure_run(run, episodes=args.episodes, seed=args.seed, lesson=args.lesson)
    try:
        write_json(doc, out)
    except OSError as e:
        raise UserError(f"cannot write {out}: {e.strerror or e}") from None
    print(describe(doc))
    print(f"wrote {out}")
    return 0


def check_writable(out: Path, flag: str) -> None:
    """UserError (one line) unless the file `out` can be written; its folder is made, the file left as it was."""
    if out.is_dir():
        raise UserError(f"{flag} {out} is a directory")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        existed = out.exists()
        with open(out, "ab"):
            pass
        if not existed:
            out.unlink()
    except OSError as e:
        raise UserError(f"cannot write {out}: {e.strerror or e}") from None
