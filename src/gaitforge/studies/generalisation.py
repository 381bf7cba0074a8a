"""``gaitforge generalisation-results DIR``: the generalisation page (docs/GENERALISATION.md), from small files.

DIR (``results/generalisation``) holds one folder per run, named ``ARM-sSEED``: its small files (run.json,
config.yaml, metrics.csv, lessons.json, best/, population.jsonl, drawn.jsonl), its final policy
(best/policy.zip, best/vecnormalize.pkl, so anyone can judge it again) and ``eval/``, the JSON that
``scripts/judge_generalisation.sh RUN`` writes with ``gaitforge eval``:

| file | what | eval arguments |
|---|---|---|
| best.json | the run's best body, 15 m within +-30 deg | ``--episodes 30 --seed 101`` |
| default.json | the plan's default body | ``--body default --episodes 20 --seed 102`` |
| far100.json | the best body, 100 m at any bearing | ``--goal-distance 100 --goal-angle 180 --episodes 10 --seed 103`` |
| course10.json | courses of 10 goals | ``--course 10 --episodes 10 --seed 104`` |
| morph.json | the default body changing into the best over 10 s | ``--morph default:best --episodes 20 --seed 105`` |
| bodies.json | 100 random valid bodies | ``--bodies random:100 --seed 1000 --episodes 10`` |
| bodies-blind.json | the same, genome columns at the trained mean | ``... --genome-obs mean`` |

A ceiling run trains one held-out body alone (``start_body`` set, ``search.ga.mutate: false``); its
``eval/own.json`` is ``gaitforge eval RUN --body G.json --episodes 10 --seed 1000``, the goals its body gets in
``bodies.json``, so the other arms' arrivals on that body divide by it.

A hand-written ``NOTES.md`` in DIR (what was tried, what did not work) is printed on the page as it is.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError
from ..run.config import RunConfig
from ..run.store import RunFiles
from ..learn.config import PPOConfig
from . import add_study_command, fill, md_table, num, pct, spread
from .configs import bodies_of

EVALS = ("best", "default", "far100", "course10", "morph", "bodies", "bodies-blind", "own")


def _read(path: Path) -> dict[str, Any]:
    """One run folder's figures (missing evaluations are None)."""
    run = RunFiles.read(path)
    return {"name": run.name, "arm": run.arm, "seed": run.seed_of_name, "cfg": run.config, "steps": run.steps,
            "last_lesson": run.last_lesson, "last_lesson_step": run.last_lesson_step, "wall_min": run.wall_s / 60,
            "eval": {k: run.doc(f"eval/{k}.json") for k in EVALS}}


def _get(run: dict[str, Any], ev: str, key: str) -> float | None:
    doc = run["eval"][ev]
    return None if doc is None else doc.get(key)





def _setting(cfg: dict[str, Any]) -> str:
    obs = cfg["task"].get("goal_obs_max", 0)
    bodies = bodies_of(cfg)
    net = " x ".join(str(w) for w in cfg["ppo"].get("net_arch", PPOConfig().net_arch))
    noise = math.exp(cfg["ppo"].get("log_std_init", PPOConfig().log_std_init))
    return (f"{bodies}; goal distance observed {'up to %g m' % obs if obs else 'unbounded'}; "
            f"{cfg['ppo'].get('minibatches')} minibatches; {net} networks; action noise std {noise:.2f} at the "
            f"start{_task_changes(cfg)}{_training_changes(cfg)}")


def _training_changes(cfg: dict[str, Any]) -> str:
    """'; genome FiLM; mirror loss 10; 2,000 steps a body a round; learning rate 0.0001; learning rate annealed to 0;
    clip range 0.1; discount 0.97; control step 0.06 s; reset noise 0.1; pushes up to 0.5 m/s every 5 s; the last 3
    control steps observed; lesson clocks 28-28-40-40-40 s' for a genome-conditioned policy, a mirror loss, a round's
    steps per body, a learning rate, an annealed one, PPO's clip range, a discount, a control step, the reset's
    noise, pushes, an observed history and lesson time limits other than the defaults; '' for none."""
    def step(c: RunConfig) -> float:  # s per control step
        return c.task.frame_skip * c.arena().timestep

    def clocks(c: RunConfig) -> list[float]:  # each lesson's episode limit in s, as training applied it
        return [c.episode_steps(i) * step(c) for i in range(len(c.lesson_list()))]

    def per_body(c: RunConfig) -> float:  # steps each body plays a round
        return c.round_steps / (c.population + c.drawn_bodies.count)

    rc, base = RunConfig.from_dict(cfg), RunConfig()
    ours, default = clocks(rc), clocks(base)
    return (("; genome FiLM" if cfg["ppo"].get("genome_film") else "")
            + (f"; mirror loss {rc.ppo.mirror_coef:g}" if rc.ppo.mirror_coef else "")
            + (f"; {per_body(rc):,.0f} steps a body a round" if per_body(rc) != per_body(base) else "")
            + (f"; learning rate {rc.ppo.learning_rate:g}" if rc.ppo.learning_rate != base.ppo.learning_rate else "")
            + ("; learning rate annealed to 0" if cfg["ppo"].get("anneal_lr") else "")
            + (f"; clip range {rc.ppo.clip_range:g}" if rc.ppo.clip_range != base.ppo.clip_range else "")
            + (f"; discount {rc.ppo.gamma:g}" if rc.ppo.gamma != base.ppo.gamma else "")
            + (f"; control step {step(rc):g} s" if rc.task.frame_skip != base.task.frame_skip else "")
            + (f"; reset noise {rc.task.reset_noise:g}" if rc.task.reset_noise != base.task.reset_noise else "")
            + (f"; pushes up to {rc.push.speed:g} m/s every {rc.push.interval:g} s" if rc.push.on else "")
            + (f"; the last {rc.task.history} control steps observed" if rc.task.history else "")
            + (f"; lesson clocks {'-'.join(f'{t:g}' for t in ours)} s" if ours != default else ""))


def _task_changes(cfg: dict[str, Any]) -> str:
    """'; target speed 0.7 m/s; a fall past 40 deg of tilt; reward weights: upright 1' for the target speed, the tilt
    that ends an episode and reward weights a config sets otherwise than the defaults (a config saved before a term
    existed has it at its default); '' for none."""
    task = RunConfig().to_dict()["task"]
    speed = cfg["task"].get("target_speed", task["target_speed"])
    tilt = cfg["task"].get("max_tilt_deg", task["max_tilt_deg"])
    default, ours = task.get("rewards", {}), cfg["task"].get("rewards", {})
    changed = [f"{k} {ours[k]:g}" for k in default if k in ours and ours[k] != default[k]]
    return ((f"; target speed {speed:g} m/s" if speed != task["target_speed"] else "")
            + (f"; a fall past {tilt:g} deg of tilt" if tilt != task["max_tilt_deg"] else "")
            + (f"; reward weights: {', '.join(changed)}" if changed else ""))


def build_generalisation(results: str | Path, out: str | Path, log=print) -> Path:
    results, out = Path(results), Path(out)
    if results.exists() and not results.is_dir():
        raise UserError(f"{results} is not a folder of runs")
    paths = sorted(p for p in results.iterdir() if (p / "run.json").exists()) if results.is_dir() else []
    everything = [_read(p) for p in paths]
    ceilings = [r for r in everything if r["cfg"].get("start_body")]
    runs = [r for r in everything if not r["cfg"].get("start_body")]
    figs = out.parent / out.stem.lower()
    figs.mkdir(parents=True, exist_ok=True)
    arms: dict[str, list[dict[str, Any]]] = {}
    for r in runs:
        arms.setdefault(r["arm"], []).append(r)
    src = results.as_posix()
    blocks = [_intro(src, out, runs)]
    if not runs:
        blocks.append(fill("generalisation", "no_runs", src=src))
    else:
        blocks.append(fill("generalisation", "arms", table=_arms_table(arms)))
        zero_shot = _zero_shot(arms, figs)
        if zero_shot:
            blocks.append(zero_shot)
        blocks.append(fill("generalisation", "runs", table=_runs_table(runs)))
    if ceilings:
        blocks.append(fill("generalisation", "ceilings", table=_ceilings_table(ceilings, arms),
                           episodes=next((_get(c, "own", "episodes") for c in ceilings if c["eval"]["own"]), "–")))
    notes = results / "NOTES.md"
    if notes.exists():
        blocks.append(notes.read_text().rstrip() + "\n")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(blocks))
    return out


def _intro(src: str, out: Path, runs: list[dict[str, Any]]) -> str:
    """The page's opening: what a walk is and where the random bodies come from, as the code and evals say."""
    import inspect

    from ..body.genome import sample_mutated_default
    from ..analysis.bodies import WALKED

    doc = _first(runs, "bodies")
    count = doc.get("bodies_from", "random:–").removeprefix("random:")
    sigma = inspect.signature(sample_mutated_default).parameters["sigma"].default
    return fill("generalisation", "intro", src=src, out=out.as_posix(), walked=f"{100 * WALKED:.0f} %",
                random_count=count, random_seed=doc.get("seed", "–"), sigma=f"{sigma:g}")


def _first(runs: list[dict[str, Any]], ev: str) -> dict[str, Any]:
    """The first of the runs' evaluation documents `ev` (they share their arguments), {} if none has it."""
    return next((r["eval"][ev] for r in runs if r["eval"][ev]), {})


def _arms_table(arms: dict[str, list[dict[str, Any]]]) -> str:
    """Per arm, the median and range over seeds of every held-out measure."""
    runs = [r for rs in arms.values() for r in rs]
    best, bodies, far = _first(runs, "best"), _first(runs, "bodies"), _first(runs, "far100")
    rows = []
    for arm, rs in arms.items():
        rows.append([f"`{arm}`", str(len(rs)), _setting(rs[0]["cfg"]),
                     f"{np.median([r['steps'] for r in rs]) / 1e6:.1f} M",
                     spread([r["last_lesson"] for r in rs], lambda x: f"{x:.0f}"),
                     spread([_get(r, "best", "arrivals") for r in rs]),
                     spread([_get(r, "best", "speed_to_goal_mps") for r in rs], lambda x: f"{x:.2f}"),
                     spread([_get(r, "bodies", "walked") for r in rs]),
                     spread([_get(r, "bodies-blind", "walked") for r in rs]),
                     spread([_get(r, "default", "arrivals") for r in rs]),
                     spread([_get(r, "far100", "arrivals") for r in rs]),
                     spread([_get(r, "course10", "courses_completed") for r in rs]),
                     spread([_get(r, "morph", "arrivals") for r in rs])])
    return md_table(["arm", "seeds", "training bodies and observation", "steps", "last lesson",
                     f"best body: arrivals {num(best.get('goal_distance_m'))} m ±{num(best.get('goal_angle_deg'))}°",
                     "its speed to goal (m/s)", f"{bodies.get('n_bodies', '–')} random bodies walked",
                     "… genome held at the mean", "default body: arrivals",
                     f"best body: {num(far.get('goal_distance_m'))} m any bearing", "10-goal courses completed",
                     "default → best in 10 s: arrivals"], rows)


def _zero_shot(arms: dict[str, list[dict[str, Any]]], figs: Path) -> str | None:
    """Plot each arm's random bodies' arrivals against their distance to training; None without bodies.json."""
    from ..analysis.bodies import plot_zero_shot

    docs = [(arm, [r["eval"]["bodies"] for r in rs if r["eval"]["bodies"]]) for arm, rs in arms.items()]
    merged = [{"run": arm, "walked": float(np.mean([d["walked"] for d in ds])),
               "bodies": [b for d in ds for b in d["bodies"]]} for arm, ds in docs if ds]
    if not merged:
        return None
    png = plot_zero_shot(merged, figs / "zero_shot.png")
    return fill("generalisation", "zero_shot", figs=figs.name, png=png.name)


def _runs_table(runs: list[dict[str, Any]]) -> str:
    rows = []
    for r in runs:
        per_course = _get(r, "course10", "waypoints_reached_mean")
        rows.append([f"`{r['name']}`", f"{r['steps']:,}", f"{r['wall_min']:.0f} min",
                     f"{r['last_lesson']} (at {r['last_lesson_step']:,})",
                     pct(_get(r, "best", "arrivals")), pct(_get(r, "best", "falls")),
                     str(_get(r, "best", "label") or "–"),
                     pct(_get(r, "bodies", "walked")), pct(_get(r, "bodies", "median_arrivals")),
                     pct(_get(r, "bodies-blind", "walked")), pct(_get(r, "default", "arrivals")),
                     pct(_get(r, "default", "falls")), pct(_get(r, "far100", "arrivals")),
                     pct(_get(r, "course10", "courses_completed")),
                     "–" if per_course is None else f"{per_course:.1f}"])
    return md_table(["run", "steps", "training time", "last lesson", "best: arrivals", "best: falls",
                     "best: gait", "random bodies walked", "their median arrivals", "… genome at the mean",
                     "default body: arrivals", "default body: falls", "100 m", "courses", "goals per course"], rows)


def _ceilings_table(ceilings: list[dict[str, Any]], arms: dict[str, list[dict[str, Any]]]) -> str:
    """Per ceiling run: its own body's arrivals, and each arm's on that body (and the share of the ceiling)."""
    rows = []
    for c in ceilings:
        own = _get(c, "own", "arrivals")
        cells = [f"`{c['name']}`", f"{c['steps']:,}", pct(own)]
        for arm, rs in arms.items():
            got = [b["arrivals"] for r in rs if r["eval"]["bodies"] for b in r["eval"]["bodies"]["bodies"]
                   if b["genome"]["sections"] == c["cfg"]["start_body"].get("sections")]
            share = (f" ({float(np.median(got)) / own:.2f} of it)" if got and own else "")
            cells.append(spread(got) + share if got else "–")
        rows.append(cells)
    return md_table(["ceiling run", "steps", "its own body: arrivals", *[f"`{a}`" for a in arms]], rows)


def add_generalisation_commands(sub) -> None:
    """Add ``generalisation-results`` to an argparse subparsers object."""
    add_study_command(
        sub, "generalisation-results", build_generalisation, default_dir="results/generalisation",
        default_out="docs/GENERALISATION.md",
        help="rebuild docs/GENERALISATION.md: held-out bodies and goals of the generalisation runs",
        description="Read the run folders in DIR (each with eval/ from scripts/judge_generalisation.sh) into the "
                    "generalisation page: per arm, median and range over seeds of the best body's arrivals, the "
                    "share of 100 random bodies walked (and with the genome held at the mean), the default body, "
                    "100 m goals and 10-goal courses; the zero-shot curve; a row per run.")
