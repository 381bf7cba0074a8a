"""``gaitforge champion RUN [RUN ...]``: pick best/ of finished runs again by the champion rule (``pick_champion``).

A run trained without champions (``champion_episodes: 0``, the seed's presets and runs from before champions
existed) keeps the fittest body of its last generation in best/.  This plays K deterministic episodes of each
body of that generation (population.jsonl) under the run's final policy, on fresh goals of the generation's
lesson, exactly as training's end does, and writes the champion to best/genome.json, best/body.xml and
best/champion.json (whose ``bodies`` list the body that was there too).  The run's tables are not touched.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from ..errors import UserError
from .config import RunConfig
from .store import RunDir, RunDirError, atomic_write

#: Deterministic episodes per body when --episodes is not given: the default run's ``champion_episodes``.
DEFAULT_EPISODES = RunConfig.champion_episodes


def repick(path: str | Path, episodes: int = DEFAULT_EPISODES) -> str:
    """Pick the champion of a finished run's last generation into its best/; returns a line saying which."""
    from ..body.genome import Genome
    from ..learn.policy import load_policy
    from ..world.scene import export_mjcf
    from .trainer import pick_champion

    try:
        run = RunDir.open(path)
        meta, metrics, population = run.meta(), run.metrics(), run.population()
        cfg = RunConfig.from_dict(run.config())
    except RunDirError as e:
        raise UserError(str(e)) from None
    if meta.get("status") != "finished" or not metrics:
        raise UserError(f"{path}: not a finished run")
    best = run.path / "best"
    if not (best / "policy.zip").is_file():
        raise UserError(f"{path} keeps no final policy (best/policy.zip) to play the bodies with")
    gen, lesson = int(metrics[-1]["generation"]), int(metrics[-1]["lesson"])
    last = [r for r in population if int(r["generation"]) == gen]
    try:
        act = load_policy(best / "policy.zip", best / "vecnormalize.pkl")
    except Exception as e:  # a truncated zip, a foreign pickle: one line, not a traceback
        raise UserError(f"cannot load the policy {best / 'policy.zip'}: {type(e).__name__}: {e}") from None
    cfg = dataclasses.replace(cfg, champion_episodes=episodes)
    genomes = [Genome.from_dict(r["genome"]) for r in last]
    k, doc = pick_champion(cfg, act, genomes, [int(r["id"]) for r in last], [float(r["fitness"]) for r in last],
                           lesson, gen)
    genomes[k].save(best / "genome.json")
    export_mjcf(genomes[k], best / "body.xml", cfg.body_config())
    atomic_write(best / "champion.json", json.dumps(doc, indent=1) + "\n")
    me = doc["bodies"][k]
    return f"{run.path.name}: body {me['id']} ({me['arrivals']} of {episodes} arrivals, lesson {lesson})"


def add_champion_command(sub) -> None:
    """Add ``champion`` to an argparse subparsers object."""
    c = sub.add_parser(
        "champion", help="pick best/ of finished runs again: the body the final policy walks best",
        description="For each finished run, play K deterministic episodes of every body of its last generation "
                    "(population.jsonl) under its final policy on fresh goals of that generation's lesson, and "
                    "write the one with the most arrivals (then the highest mean return) to best/genome.json, "
                    "best/body.xml and best/champion.json, as training does at its end when champion_episodes "
                    "> 0. For runs trained without champions.")
    c.add_argument("runs", nargs="+", metavar="RUN", help="finished run directories (with population.jsonl)")
    c.add_argument("--episodes", type=int, default=DEFAULT_EPISODES, metavar="K",
                   help=f"deterministic episodes per body (default {DEFAULT_EPISODES})")
    c.set_defaults(func=_champion_cmd)


def _champion_cmd(args) -> int:
    if args.episodes < 1:
        raise UserError(f"--episodes must be >= 1, got {args.episodes}")
    for r in args.runs:
        print(repick(r, args.episodes), flush=True)
    return 0
