"""Pick best/ of finished runs again by the champion rule (run/trainer.py ``pick_champion``).

Runs trained before ``champion_episodes`` existed keep the fittest body of their last generation in best/;
this plays K deterministic episodes of each body of that generation under the final policy, on fresh goals of
the generation's lesson, and writes the champion to best/genome.json, best/body.xml and best/champion.json
(the body that was there is listed in champion.json's bodies).  The run's tables are not touched.

Usage: .venv/bin/python scripts/pick_champion.py [--episodes K] RUN [RUN ...]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys

from gaitforge.body.genome import Genome
from gaitforge.errors import UserError
from gaitforge.report.runs import RunData
from gaitforge.run.store import atomic_write
from gaitforge.run.trainer import pick_champion
from gaitforge.world.scene import export_mjcf


def pick(path: str, episodes: int) -> str:
    run = RunData(path)
    if run.meta.get("status") != "finished" or not run.metrics:
        raise UserError(f"{path}: not a finished run")
    gen = int(run.metrics[-1]["generation"])
    lesson = int(run.metrics[-1]["lesson"])
    last = [r for r in run.population if int(r["generation"]) == gen]
    act, _ = run.load_policy()
    cfg = dataclasses.replace(run.cfg, champion_episodes=episodes)
    genomes = [Genome.from_dict(r["genome"]) for r in last]
    k, doc = pick_champion(cfg, act, genomes, [int(r["id"]) for r in last], [float(r["fitness"]) for r in last],
                           lesson, gen)
    best = run.path / "best"
    genomes[k].save(best / "genome.json")
    export_mjcf(genomes[k], best / "body.xml", cfg.body_config())
    atomic_write(best / "champion.json", json.dumps(doc, indent=1) + "\n")
    me = doc["bodies"][k]
    return f"{run.name}: body {me['id']} ({me['arrivals']} of {episodes} arrivals, lesson {lesson})"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=4, help="deterministic episodes per body (default 4)")
    ap.add_argument("runs", nargs="+", metavar="RUN")
    args = ap.parse_args(argv)
    if args.episodes < 1:
        print("error: --episodes must be >= 1", file=sys.stderr)
        return 2
    for r in args.runs:
        try:
            print(pick(r, args.episodes), flush=True)
        except UserError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
