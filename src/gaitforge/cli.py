"""``gaitforge`` command line: thin subcommands over run, report and body.

Every user error (bad genome, config, flag, file, run directory) prints one line
``gaitforge: error: ...`` and exits 2; nothing already saved is touched.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import numerics
from .errors import OneLineParser, UserError, seed_arg  # noqa: F401  (UserError re-exported: gaitforge.cli.UserError)


def _body(args: argparse.Namespace) -> int:
    from dataclasses import replace

    import numpy as np

    from .body.builder import BodyConfig
    from .world.scene import export_mjcf
    from .body.genome import Genome, GenomeError, repair, sample_mutated_default, violations
    from .body.plan import get_plan

    try:
        cfg = BodyConfig(actuation=args.actuation, torque_multiplier=args.torque)
        plan = get_plan(args.plan) if args.plan is not None else None
    except (ValueError, KeyError) as e:
        raise UserError(str(e.args[0] if isinstance(e, KeyError) else e)) from None
    if (args.genome is None) == (args.random is None):
        raise UserError("give exactly one of --genome G.json or --random N")
    out = Path(args.out)
    if args.genome is not None:
        try:
            g = Genome.load(args.genome)
        except GenomeError as e:
            raise UserError(str(e)) from None
        if plan is not None and g.plan is not plan:
            raise UserError(f"{args.genome} is a genome of body plan '{g.plan.name}', not '{plan.name}'")
        cfg = replace(cfg, tapered=g.plan.tapered)  # a tapered genome's file says so
        if args.repair:
            g = repair(g)
        bad = violations(g)
        if bad:
            raise UserError(f"{args.genome}: invalid genome, violates: {', '.join(bad)} (use --repair)")
        if out.suffix.lower() != ".xml":
            raise UserError(f"--out must name an .xml file, got {out}")
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise UserError(f"cannot write {out}: {e.strerror}") from None
        export_mjcf(g, out, cfg)
        msg = f"wrote {out}"
        if args.repair:
            dest = out.with_suffix(".json")
            if dest.resolve() == Path(args.genome).resolve():
                dest = out.with_suffix(".repaired.json")  # never overwrite the user's input
            g.save(dest)
            msg += f" and the repaired genome {dest}"
        print(msg)
        return 0
    if args.random < 1:
        raise UserError(f"--random must be >= 1, got {args.random}")
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UserError(f"cannot create --out {out}: {e.strerror}") from None
    rng = np.random.default_rng(args.seed)
    for i in range(args.random):
        g = sample_mutated_default(rng, plan=plan)
        g.save(out / f"body_{i:03d}.json")
        export_mjcf(g, out / f"body_{i:03d}.xml", cfg)
    print(f"wrote {args.random} genomes and their MJCF to {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    p = OneLineParser(
        prog="gaitforge",
        description="Evolve a simulated quadruped's body and learn its gait together "
                    "(MuJoCo physics, one shared PPO policy, a genetic algorithm between rounds).",
        epilog="Start with: gaitforge train --preset tiny --out runs/first; "
               "gaitforge report runs/first --out runs/first/report")
    p.add_argument("--version", action="version", version=f"gaitforge {__version__}")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND")

    b = sub.add_parser("body", help="export a genome as MJCF, or sample random valid bodies",
                       description="Export a genome (JSON) as an MJCF scene that mujoco.MjModel.from_xml_path "
                                   "loads, or write N random valid genomes and their MJCF.")
    b.add_argument("--genome", help="genome JSON file")
    b.add_argument("--repair", action="store_true",
                   help="repair the genome first; the repaired genome goes beside --out as .json "
                        "(.repaired.json if that would overwrite the input)")
    b.add_argument("--random", type=int, metavar="N", help="sample N mutated default bodies")
    b.add_argument("--plan", metavar="PLAN", help="body plan of --random (default quadruped; a genome file names "
                                                  "its own: --plan then only checks it)")
    b.add_argument("--seed", type=seed_arg, default=0, help="seed for --random (default 0)")
    b.add_argument("--out", required=True, help="output .xml (with --genome) or directory (with --random)")
    # body.builder.ACTUATIONS (not imported here: it loads MuJoCo; a test checks the two agree)
    b.add_argument("--actuation", default="joint_motor", choices=["joint_motor", "limb_torque", "pd_target", "muscle"])
    b.add_argument("--torque", type=float, default=250.0, help="torque multiplier T (default 250)")
    b.set_defaults(func=_body)

    from .commands import add_commands  # train, report, play, bench, sweep

    add_commands(sub)
    from .export_cli import add_export_command  # export: glTF, ONNX, MJCF of a run's creature

    add_export_command(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        try:
            numerics.check()
        except ValueError as e:
            raise UserError(str(e)) from None
        return int(args.func(args) or 0)
    except UserError as e:
        print(f"gaitforge: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("gaitforge: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
