"""``gaitforge collect RUN [RUN ...] --out DIR``: copy runs' small files into a study folder, for committing.

DIR/<run name>/ gets the files of ``SMALL_FILES`` that the run has (and ``population.jsonl`` with
``--population``): what ``gaitforge eval``, ``gait``, ``play``, ``export`` and the study pages read, the final
policy included (best/policy.zip without the optimiser's state, which only training needs: ~0.3 MB for a
[256, 256] net instead of ~0.9 MB; and best/vecnormalize.pkl).  Never the checkpoints or TensorBoard logs.

Idempotent: collect again at any time (also while a run is still training) and DIR holds the newest copy.
Each file is written to a temporary name and renamed (a reader never sees half a file); a table being appended
to right now loses its half-written last line (a consistent prefix, at worst without its newest generation); a
file of the list that vanished from a run (or population.jsonl without ``--population``) is removed from its
copy; the other files of a copy (eval-near.json, gait.json, ...) are left alone.  Copies keep their source's
modification time.

What the study pages read beside the files is written into each copy by the ``eval`` and ``gait`` commands
themselves, run in this process: ``--eval`` (eval-near.json: 30 deterministic episodes on goals 15 m away within
±30°), ``--far`` (eval-far.json too: 30 at the last lesson's distance at any bearing) and ``--gait`` (gait.json
of a finished run, computed again only when its policy is newer).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import shutil
import zipfile
from pathlib import Path

from ..errors import UserError
from .store import RunDir, RunDirError

#: A run's small files, relative to its directory: everything a collected run keeps (when the run has it).
SMALL_FILES = (
    "run.json", "config.yaml", "metrics.csv", "lessons.json", "drawn.jsonl",
    "best/genome.json", "best/body.xml", "best/champion.json", "best/history.jsonl",
    "best/policy.zip", "best/vecnormalize.pkl",
    # a MAP-Elites run's (or --population) map, without its stills and videos: eval --body map:I,J reads it
    "map/map.json", "map/archive.jsonl", "map/arrivals.png", "map/speed.png",
)
#: The population table: megabytes for a long run; kept only with ``--population`` (the seed study's pages read it).
POPULATION = "population.jsonl"
OPTIMIZER_ENTRY = "policy.optimizer.pth"  # SB3's name for the optimiser's state inside policy.zip


def policy_without_optimizer(path: str | Path) -> bytes:
    """The bytes of an SB3 policy.zip whose optimiser keeps its settings (param_groups) but no state (Adam's
    moments): ``PPO.load`` reads it as before and the policy acts exactly as the original; only training would
    need the moments.  Entries, their order, names, dates and compression are the original's."""
    import torch

    out = io.BytesIO()
    with zipfile.ZipFile(path) as src, zipfile.ZipFile(out, "w") as dst:
        for info in src.infolist():
            data = src.read(info)
            if info.filename == OPTIMIZER_ENTRY:
                state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
                state["state"] = {}
                buf = io.BytesIO()
                torch.save(state, buf)
                data = buf.getvalue()
            dst.writestr(info, data)
    return out.getvalue()


def _contents(src: Path, rel: str) -> bytes:
    """What the copy of ``src`` holds: its bytes (a table cut back to its last whole line; a policy stripped)."""
    if rel == "best/policy.zip":
        return policy_without_optimizer(src)
    data = src.read_bytes()
    if rel.endswith((".csv", ".jsonl")) and data and not data.endswith(b"\n"):
        data = data[: data.rfind(b"\n") + 1]  # a row being written right now: drop it
    return data


def collect_run(run: str | Path, out: str | Path, population: bool = False) -> list[str]:
    """Copy one run's small files into the folder ``out`` (made if needed); returns the files copied."""
    run, out = Path(run), Path(out)
    names = [*SMALL_FILES, POPULATION]
    wanted = {rel for rel in names if (rel != POPULATION or population) and (run / rel).is_file()}
    try:
        contents = {rel: _contents(run / rel, rel) for rel in sorted(wanted)}  # all read before anything is written
    except (OSError, zipfile.BadZipFile, RuntimeError, ValueError, KeyError, EOFError) as e:
        raise UserError(f"cannot collect {run}: {type(e).__name__}: {e}") from None
    for rel in names:
        dest = out / rel
        if rel not in contents:
            dest.unlink(missing_ok=True)
            continue
        dest.parent.mkdir(parents=True, exist_ok=True)
        tmp = dest.with_name(f".{dest.name}.tmp.{os.getpid()}")
        try:
            tmp.write_bytes(contents[rel])
            shutil.copystat(run / rel, tmp)
            os.replace(tmp, dest)
        finally:
            tmp.unlink(missing_ok=True)
    best = out / "best"
    if best.is_dir() and not any(best.iterdir()):
        best.rmdir()  # no generation finished yet
    return sorted(contents)


def collect(runs: list[str | Path], out: str | Path, population: bool = False) -> list[Path]:
    """Collect every run into ``out/<run name>/``; every argument is checked before anything is written."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} exists and is not a directory")
    paths, seen = [], {}
    for r in runs:
        p = Path(r)
        try:
            RunDir.open(p)
        except RunDirError as e:
            raise UserError(str(e)) from None
        name = p.resolve().name
        if name in seen:
            raise UserError(f"{seen[name]} and {p} have the same name {name!r}: collect them into different folders")
        if (out / name).resolve() == p.resolve():
            raise UserError(f"{p} is its own copy under --out {out}: choose another folder")
        seen[name] = p
        paths.append(p)
    done = []
    for p in paths:
        dest = out / p.resolve().name
        try:
            files = collect_run(p, dest, population)
        except OSError as e:
            raise UserError(f"cannot write {dest}: {e.strerror or e}") from None
        size = sum((dest / f).stat().st_size for f in files)
        print(f"collected {p} into {dest} ({len(files)} files, {size / 1e6:.1f} MB)")
        done.append(dest)
    return done


#: the eval-near.json and eval-far.json episodes: goals near within ±30°, and at the last lesson's distance anywhere
NEAR = ["--goal-distance", "15", "--goal-angle", "30", "--episodes", "30"]
FAR_EPISODES = ["--goal-angle", "180", "--episodes", "30"]


def judge_commands(copy: Path, near: bool, far: bool, gait: bool) -> list[list[str]]:
    """The ``gaitforge`` commands (argv) that write a collected copy's eval-near.json (``near``), eval-far.json
    (``far``) and gait.json (``gait``: a finished run's, when missing or older than its policy)."""
    from .store import RunDir

    run = RunDir.open(copy)
    cmds = [["eval", str(copy), *NEAR, "--json", str(copy / "eval-near.json")]] if near else []
    if far:
        last = float(run.config()["curriculum"]["lessons"][-1]["distance"])  # as saved: every run's config has it
        cmds.append(["eval", str(copy), "--goal-distance", f"{last:g}", *FAR_EPISODES,
                     "--json", str(copy / "eval-far.json")])
    policy, done = copy / "best" / "policy.zip", copy / "gait.json"
    if gait and run.meta().get("status") == "finished" and policy.is_file() and (
            not done.is_file() or policy.stat().st_mtime > done.stat().st_mtime):
        cmds.append(["gait", str(copy), "--out", str(done)])
    return cmds


def _collect_cmd(args: argparse.Namespace, commands: dict[str, argparse.ArgumentParser]) -> int:
    """Collect, then run the judging commands on each copy through their own parsers (their output muted)."""
    for copy in collect(args.runs, args.out, population=args.population):
        for argv in judge_commands(copy, args.eval or args.far, args.far, args.gait):
            ns = commands[argv[0]].parse_args(argv[1:])
            with contextlib.redirect_stdout(io.StringIO()):
                ns.func(ns)
            print(f"  wrote {argv[-1]}")
    return 0


def add_collect_command(sub) -> None:
    """Add ``collect`` to an argparse subparsers object."""
    c = sub.add_parser(
        "collect", help="copy runs' small files and final policy into a study folder (for committing)",
        description="Copy each run's small files (" + ", ".join(SMALL_FILES) + "; best/policy.zip without the "
                    "optimiser's state) into DIR/<run name>/, so that gaitforge eval, gait, play and export "
                    "work on the copy. Again at any time: DIR holds the newest copy.")
    c.add_argument("runs", nargs="+", metavar="RUN", help="run directories (from gaitforge train)")
    c.add_argument("--out", required=True, metavar="DIR", help="the study folder (made if needed)")
    c.add_argument("--population", action="store_true",
                   help="also population.jsonl (every individual of every generation: megabytes)")
    c.add_argument("--eval", action="store_true",
                   help="then evaluate each copy: eval-near.json, 30 deterministic episodes to goals 15 m away "
                        "within ±30° (gaitforge eval)")
    c.add_argument("--far", action="store_true",
                   help="with --eval (implied), also eval-far.json: 30 at the last lesson's distance at any bearing")
    c.add_argument("--gait", action="store_true",
                   help="then write a finished run's gait.json (gaitforge gait), again only when its policy is newer")
    c.set_defaults(func=lambda args: _collect_cmd(args, sub.choices))
