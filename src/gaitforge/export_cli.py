"""``gaitforge export RUN``: take a creature out as files other tools read (docs/EXPORT.md).

- ``--gltf walk.glb``: one deterministic episode of the final policy as a glTF 2.0 animation (``media.gltf``);
- ``--onnx policy.onnx``: the final policy, raw observation to action, as one ONNX graph, and beside it
  ``policy.json``, the observation table and the action names (``media.onnx_export``);
- ``--mjcf body.xml``: the body's MuJoCo scene (as ``gaitforge body --genome`` writes it).

Any of them at once.  Every input is checked before anything is written, and the files appear together at the
end (each written beside itself and renamed): bad input is one line ``gaitforge: error: ...``, exit 2, no file.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

from .errors import UserError, seed_arg

SUFFIXES = {"gltf": (".glb",), "onnx": (".onnx",), "mjcf": (".xml",)}


def _out_path(flag: str, value: str | None, kind: str) -> Path | None:
    """The output file of ``--<flag>``, checked: its suffix, its folder exists, it is not a folder."""
    if value is None:
        return None
    p = Path(value)
    if p.suffix.lower() not in SUFFIXES[kind]:
        raise UserError(f"--{flag} must name a {' or '.join(SUFFIXES[kind])} file, got {p} "
                        f"(unknown format {p.suffix or 'without a suffix'!r})")
    if p.is_dir():
        raise UserError(f"--{flag} {p} is a directory")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise UserError(f"--{flag} {p}: folder {parent} does not exist")
    if not os.access(parent, os.W_OK):
        raise UserError(f"--{flag} {p}: folder {parent} is not writable")
    return p


def observation_table(cfg, plan) -> dict[str, slice]:
    """The observation's named slices for the run's task (its ``observation_structure``)."""
    return cfg.task_model().observation_structure(plan, cfg.task_config(0))


def export(args) -> int:
    from .analysis.evaluate import check_policy_fits, eval_task, load_body
    from .run.store import RunData

    outs = {"gltf": _out_path("gltf", args.gltf, "gltf"), "onnx": _out_path("onnx", args.onnx, "onnx"),
            "mjcf": _out_path("mjcf", args.mjcf, "mjcf")}
    if not any(outs.values()):
        raise UserError("nothing to export: give --gltf FILE.glb, --onnx FILE.onnx and/or --mjcf FILE.xml")
    sidecar = outs["onnx"].with_suffix(".json") if outs["onnx"] else None
    targets = [p.resolve() for p in (*outs.values(), sidecar) if p is not None]
    if len(set(targets)) < len(targets):
        raise UserError("two outputs name the same file")
    if args.seconds is not None and not (args.seconds > 0 and math.isfinite(args.seconds)):
        raise UserError(f"--seconds must be a finite number > 0, got {args.seconds:g}")
    if not (args.goal_distance > 0 and math.isfinite(args.goal_distance)):
        raise UserError(f"--goal-distance must be a finite number > 0, got {args.goal_distance:g}")
    if not 0 <= args.goal_angle <= 180:
        raise UserError(f"--goal-angle must be in [0, 180] deg, got {args.goal_angle:g}")

    run = RunData(args.run)
    cfg = run.cfg
    plan = cfg.body.body_plan()
    genome = load_body(run, args.body)
    if genome.plan.variant(False) is not plan.variant(False):
        raise UserError(f"--body {args.body} is a genome of body plan '{genome.plan.name}'; "
                        f"this run's bodies are '{plan.name}'")
    need_policy = outs["gltf"] is not None or outs["onnx"] is not None
    policy = run.policy_files() if need_policy else None  # UserError: the run has no policy

    staged: list[tuple[Path, Path]] = []  # (temporary file, destination)

    def stage(dest: Path) -> Path:
        tmp = dest.with_name(f".{dest.name}.tmp")
        staged.append((tmp, dest))
        return tmp

    notes = []
    try:
        rec = None
        if need_policy:
            from .media.episode import record

            act, which = run.load_policy()
            task = eval_task(cfg, args.goal_distance, args.goal_angle, args.seconds)  # as gaitforge eval's
            check_policy_fits(run, genome, task, act)
            rec = record(genome, cfg.body_config(), task, act, seed=args.seed, steps=task.max_episode_steps,
                         world=cfg.world_model())
            notes.append(f"episode ({which}, {args.body} body, goal {args.goal_distance:g} m within "
                         f"+-{args.goal_angle:g} deg, seed {args.seed}): {rec.outcome} after {rec.steps} steps "
                         f"({rec.steps * rec.dt:.2f} s), return {rec.ret:.1f}")
        if outs["gltf"] is not None:
            from .media.gltf import write_glb

            write_glb(rec, stage(outs["gltf"]), extras={"run": run.name, "body": args.body, "seed": int(args.seed),
                                                        "world": cfg.world.kind})
            notes.append(f"wrote {outs['gltf']}: {rec.model.nbody} nodes, {len(rec.times)} frames at "
                         f"{1 / rec.dt:g} Hz")
        if outs["onnx"] is not None:
            notes.append(_write_onnx(policy, act, rec, cfg, genome, run.name, stage(outs["onnx"]), stage(sidecar),
                                     outs["onnx"], sidecar))
        if outs["mjcf"] is not None:
            from .world.scene import export_mjcf

            export_mjcf(genome, stage(outs["mjcf"]), cfg.body_config())
            notes.append(f"wrote {outs['mjcf']}")
        for tmp, dest in staged:
            os.replace(tmp, dest)
        staged.clear()
    finally:
        for tmp, _ in staged:  # something failed: no partial output
            tmp.unlink(missing_ok=True)
    print("\n".join(notes))
    return 0


def _write_onnx(policy, act, rec, cfg, genome, run_name: str, tmp: Path, side_tmp: Path, onnx: Path,
                sidecar: Path) -> str:
    """The policy as ONNX at ``tmp`` and its observation table at ``side_tmp``, checked against the policy's actions
    on the episode's observations; the line that says so."""
    import mujoco
    import numpy as np

    from .media.onnx_export import export_onnx, onnx_actions, sidecar as sidecar_doc, write_sidecar

    z, vn, _ = policy
    sizes = export_onnx(z, vn, tmp)
    err = float(np.max(np.abs(onnx_actions(tmp)(rec.obs) - act(rec.obs))))
    if not err <= 1e-5:
        raise RuntimeError(f"the ONNX graph's actions differ from the policy's by {err:.3g}")
    names = [mujoco.mj_id2name(rec.model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in range(rec.model.nu)]
    if len(names) != sizes["nu"]:  # muscles: two actuators per action; name the hinges instead
        names = [mujoco.mj_id2name(rec.model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(rec.model.njnt)
                 if rec.model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE][:sizes["nu"]]
    write_sidecar(sidecar_doc(observation_table(cfg, genome.plan), names, run=run_name,
                              control_dt=rec.dt, normalised=vn is not None), side_tmp)
    return (f"wrote {onnx} ({sizes['obs_size']} observations -> {sizes['nu']} actions; "
            f"onnxruntime agrees with the policy within {err:.1e} on the episode's "
            f"{len(rec.obs)} observations) and {sidecar}")


def add_export_command(sub) -> None:
    """Add ``export`` to the ``gaitforge`` parser's subcommands."""
    e = sub.add_parser(
        "export", help="take a creature out: its walk as glTF, its policy as ONNX, its body as MJCF",
        description="Write one deterministic episode of a run's final policy as a glTF 2.0 animation (--gltf), "
                    "the policy as one ONNX graph from raw observation to action with an observation table "
                    "beside it (--onnx), and/or the body as MJCF (--mjcf). docs/EXPORT.md says how to open "
                    "each in Blender and Unity.")
    e.add_argument("run", metavar="RUN", help="run directory")
    e.add_argument("--gltf", metavar="FILE.glb", help="the episode as a binary glTF file")
    e.add_argument("--onnx", metavar="FILE.onnx", help="the final policy as ONNX (and FILE.json: its observation table)")
    e.add_argument("--mjcf", metavar="FILE.xml", help="the body's MuJoCo scene")
    e.add_argument("--body", default="best", metavar="best|default|GENOME.json",
                   help="the run's best body (default), the default body, or a genome file of the run's body plan")
    e.add_argument("--goal-distance", type=float, default=15.0, metavar="M", help="m from the start (default 15)")
    e.add_argument("--goal-angle", type=float, default=30.0, metavar="DEG",
                   help="the goal drawn within +-DEG of the forward axis (default 30)")
    e.add_argument("--seed", type=seed_arg, default=0, help="seed of the goal and the reset noise (default 0)")
    e.add_argument("--seconds", type=float, metavar="T",
                   help="at most T s of the episode (default: the time limit gaitforge eval uses for the goal)")
    e.set_defaults(func=export)
