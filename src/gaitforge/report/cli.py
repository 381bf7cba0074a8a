"""``gaitforge report`` and ``gaitforge play``: results a person can look at.

``add_report_commands(sub)`` adds them to the ``gaitforge`` parser's subcommands.
Heavy imports (mujoco, matplotlib, torch) wait until a command runs.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..errors import UserError, seed_arg


def _report(args: argparse.Namespace) -> int:
    from ..sweep.store import is_sweep

    if len(args.runs) == 1 and is_sweep(args.runs[0]):  # a sweep: its summary (issue 17)
        from ..sweep.cli import sweep_report

        return sweep_report(args.runs[0], args.out)
    from .build import build_report

    index = build_report(args.runs, args.out, video=not args.no_video, video_steps=args.video_steps,
                         seed=args.seed, milestones=args.milestones, progress=not args.no_progress)
    print(f"wrote {index}")
    print(f"open it with: xdg-open {index.resolve()}  (or file://{index.resolve()})")
    return 0


def _play(args: argparse.Namespace) -> int:
    from ..analysis.cli import check_writable
    from ..run.store import RunData

    run = RunData(args.run)
    if args.generation is not None:
        body = run.generation_best(args.generation)
    else:
        body = run.best_genome()
        if body is None:
            raise UserError(f"{run.path} has no best body yet (no generation finished)")
    nles = len(run.cfg.lesson_list())
    lesson = run.final_lesson if args.lesson is None else args.lesson
    if not 0 <= lesson < nles:
        raise UserError(f"--lesson {lesson} is out of range: this run has lessons 0..{nles - 1}")
    if args.steps is not None and args.steps < 1:
        raise UserError(f"--steps must be >= 1, got {args.steps}")
    viewer = args.video is None and bool(os.environ.get("DISPLAY"))
    if viewer:
        why = _no_window()
        if why:
            raise UserError(f"{why}; use --video FILE to write a video instead")
    out = None
    if not viewer:
        if args.video is None:
            out = run.path / "play.mp4"
            print(f"no display (DISPLAY is not set): writing a video to {out} (choose another file with --video)")
        else:
            out = Path(args.video)
            if out.suffix.lower() not in (".mp4", ".gif"):
                raise UserError(f"--video must name an .mp4 or .gif file, got {out}")
        check_writable(out, "--video")

    act, which = run.load_policy(args.generation)
    task = run.cfg.task_config(lesson)
    gen = f"generation {body.generation}" if body.generation is not None else "the end of the run"
    what = f"{run.name}: best body of {gen}, lesson {lesson} (goal {task.goal_distance:g} m), {which}"

    from ..media.video import record_episode

    if viewer:
        print(f"{what}; opening MuJoCo's viewer (close the window to stop)")
        try:
            res = record_episode(body.genome, run.cfg.body_config(), task, act, None, seed=args.seed,
                                 steps=args.steps, viewer=True, world=run.cfg.world_model())
        except Exception as e:  # no usable GL display, viewer failed to start
            raise UserError(f"cannot open the viewer ({type(e).__name__}: {e}); use --video FILE") from None
        print(f"episode: {res.describe()}")
        return 0

    print(what)
    res = record_episode(body.genome, run.cfg.body_config(), task, act, out, seed=args.seed, steps=args.steps,
                         world=run.cfg.world_model(), label=f"{run.name} · {gen} · lesson {lesson}", progress=not args.no_progress)
    if res.note:
        print(res.note)
    print(f"wrote {res.path} ({res.frames} frames, {res.seconds:.1f} s at {res.fps:g} fps)")
    print(f"episode: {res.describe()}")
    return 0


def _no_window() -> str | None:
    """Why MuJoCo's viewer cannot open a window here (None if it can): GLFW must initialise on DISPLAY."""
    try:
        import glfw
    except ImportError:
        return "the viewer needs the glfw package"
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ok = glfw.init()
    if not ok:
        return f"cannot open a window on DISPLAY={os.environ.get('DISPLAY')!s}"
    return None


def add_report_commands(sub) -> None:
    """Add ``report`` and ``play`` to an argparse subparsers object."""
    r = sub.add_parser(
        "report", help="an HTML report (charts, lesson table, body gallery, video) of one or more runs",
        description="Write DIR/index.html with its PNG charts, body stills and an MP4 of the best body walking: "
                    "learning curves (runs overlaid), steps per lesson (beside the seed's Table 2 for the "
                    "seed-model presets), the default, first-generation and best bodies with their genomes, "
                    "and each genome section's evolution.")
    r.add_argument("runs", nargs="+", metavar="RUN", help="run directories (from gaitforge train)")
    r.add_argument("--out", required=True, metavar="DIR", help="output directory (created; files in it are replaced)")
    r.add_argument("--no-video", action="store_true", help="skip the walking videos (faster)")
    r.add_argument("--video-steps", type=int, metavar="N", help="at most N control steps per video "
                                                                "(default: one whole episode)")
    r.add_argument("--milestones", type=int, default=4, metavar="N",
                   help="best bodies of N evenly spaced generations besides the last (default 4)")
    r.add_argument("--seed", type=seed_arg, default=0, help="seed of the video's goal and reset noise (default 0)")
    r.add_argument("--no-progress", action="store_true", help="no progress bars")
    r.set_defaults(func=_report)

    p = sub.add_parser(
        "play", help="watch (or record) the best body walking to a goal with the trained policy",
        description="Run one deterministic episode of a run's best body (or generation G's fittest) with the "
                    "trained policy. With a display and no --video: MuJoCo's interactive viewer. Otherwise an "
                    "MP4 (GIF where MP4 cannot be written): --video FILE, or RUN/play.mp4.")
    p.add_argument("run", metavar="RUN", help="run directory")
    p.add_argument("--generation", type=int, metavar="G", help="that generation's fittest body (default: the last)")
    p.add_argument("--video", metavar="FILE", help="write the episode to FILE (.mp4 or .gif)")
    p.add_argument("--steps", type=int, metavar="N", help="at most N control steps (default: the episode limit)")
    p.add_argument("--lesson", type=int, metavar="L", help="curriculum lesson to play (default: the run's last)")
    p.add_argument("--seed", type=seed_arg, default=0, help="seed of the goal's direction and reset noise (default 0)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_play)
