"""``gaitforge eval RUN --bodies SET``: one policy on many bodies, and how far each lies from what it trained on.

SET is a folder of genome files (``*.json``, in name order), a JSONL file (one genome, or a record with a
``genome`` key, a line), or ``random:N``: the N bodies ``gaitforge body --random N --seed S`` draws.  Every genome
is read and checked (plan, bounds, constraints) before any episode runs; the first bad one is refused by name.

Each body gets the evaluation ``gaitforge eval RUN --body G.json`` gives it (``evaluate``, same goals and seed),
so the figures agree number for number.  Beside them:

- ``train_distance``: the body's distance to the nearest body the policy trained on (every genome of
  ``population.jsonl`` and ``drawn.jsonl``), the Euclidean norm of the difference of the natural logs of the
  scales; None where the run keeps no population
- ``walked``: the share of bodies with arrivals >= ``WALKED`` (the top-level key of the JSON)
- the medians of arrivals and falls over the bodies, and ``fall_kinds``: how the falls of all bodies fell
  (``gait.fall_kind``), each body's own in its row

The zero-shot curve (``plot_zero_shot``) draws each body's arrivals against its ``train_distance``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import UserError

#: A body walks when at least this share of its episodes arrive.
WALKED = 0.8
FORMAT_VERSION = 1


def read_body_set(spec: str, seed: int, plan) -> tuple[list[str], list]:
    """(names, genomes) of a body set (module docstring), every genome a valid one of ``plan``; UserError else."""
    from ..body.genome import Genome, GenomeError, sample_mutated_default

    if spec.startswith("random:"):
        try:
            n = int(spec[len("random:"):])
        except ValueError:
            raise UserError(f"--bodies {spec}: random:N needs a whole number N") from None
        if n < 1:
            raise UserError(f"--bodies {spec}: N must be >= 1")
        rng = np.random.default_rng(seed)  # the bodies of gaitforge body --random N --seed S, in order
        return [f"body_{i:03d}" for i in range(n)], [sample_mutated_default(rng, plan=plan) for i in range(n)]
    p = Path(spec)
    if not p.exists():
        raise UserError(f"--bodies {spec}: no such file or folder")
    names, genomes = [], []
    if p.is_dir():
        files = sorted(p.glob("*.json"))
        if not files:
            raise UserError(f"--bodies {spec}: the folder holds no genome files (*.json)")
        for f in files:
            try:
                genomes.append(Genome.load(f))
            except GenomeError as e:
                raise UserError(f"--bodies {f}: {e}") from None
            names.append(f.stem)
    else:
        try:
            lines = p.read_text().splitlines()
        except (OSError, UnicodeDecodeError) as e:
            raise UserError(f"--bodies {spec}: cannot read it: {getattr(e, 'strerror', None) or e}") from None
        for k, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                d = json.loads(line)
                g = Genome.from_dict(d.get("genome", d) if isinstance(d, dict) else d)
            except (json.JSONDecodeError, GenomeError) as e:
                raise UserError(f"--bodies {spec} line {k}: {e}") from None
            names.append(f"line_{k}")
            genomes.append(g)
        if not genomes:
            raise UserError(f"--bodies {spec}: the file holds no genome")
    return names, genomes


def trained_genomes(run) -> np.ndarray | None:
    """(M, genes) log scales of every distinct body the run trained on (population and drawn bodies); None when
    the run keeps no population."""
    from ..body.genome import Genome

    recs = run.population + run.drawn
    if not recs:
        return None
    logs = {tuple(np.log(Genome.from_dict(r["genome"]).scales).ravel()) for r in recs}
    return np.array(sorted(logs))


def train_distance(trained: np.ndarray | None, genome) -> float | None:
    """The Euclidean distance of the genome's log scales to the nearest trained body's (None without them)."""
    if trained is None:
        return None
    x = np.log(genome.scales).ravel()
    return float(np.sqrt(((trained - x) ** 2).sum(axis=1)).min())


def genome_blind(run, policy):
    """The policy (act, which) with the observation's genome columns held at the mean of the trained bodies'
    (the ablation: does the policy read the body?); UserError for a run that keeps no population."""
    from ..body.genome import Genome

    task = run.cfg.task_model()
    cols = task.observation_structure(run.cfg.body.body_plan(), run.cfg.task_config(0)).get("genome")
    if cols is None:
        raise UserError("--genome-obs mean needs the walking task (the seed's observation has no genome)")
    recs = run.population + run.drawn
    if not recs:
        raise UserError(f"{run.path} keeps no population.jsonl: --genome-obs mean needs the trained bodies")
    mean = np.mean(task.genome_features([Genome.from_dict(r["genome"]) for r in recs]), axis=0).astype(np.float32)
    act, which = policy

    def blind(obs: np.ndarray) -> np.ndarray:
        o = np.array(obs, dtype=np.float32, copy=True)
        o[..., cols] = mean
        return act(o)
    return blind, f"{which}, genome observed as the trained bodies' mean"


_ROW_KEYS = ("arrivals", "falls", "fall_kinds", "median_time_to_goal_s", "speed_to_goal_mps", "torso_height_rel",
             "tilt_deg", "label")


def _figures(doc: dict[str, Any]) -> dict[str, Any]:
    return {k: doc[k] for k in _ROW_KEYS}


def _body_figures(job) -> dict[str, Any]:
    """One body's figures in a worker process: (run path, genome mapping, evaluate's arguments, genome_obs)."""
    from ..body.genome import Genome
    from .evaluate import evaluate
    from ..run.store import RunData

    path, genome, kwargs, genome_obs = job
    run = RunData(path)
    policy = run.load_policy()
    if genome_obs == "mean":
        policy = genome_blind(run, policy)
    return _figures(evaluate(run, body=Genome.from_dict(genome), policy=policy, **kwargs))


def evaluate_bodies(run, spec: str, *, seed: int = 0, goal_distance: float = 15.0, goal_angle: float = 30.0,
                    episodes: int = 30, time_limit: float | None = None, progress: bool = True,
                    genome_obs: str = "actual", jobs: int = 1) -> dict[str, Any]:
    """The many-bodies document (module docstring); genome_obs 'mean': the ablation of ``genome_blind``; jobs:
    worker processes (the figures do not depend on it)."""
    if jobs < 1:
        raise UserError(f"--jobs must be >= 1, got {jobs}")
    from .evaluate import check_episode_args, check_genome, eval_task, evaluate, check_policy_fits
    from .gait import FALL_KINDS
    from ..run.store import RunData

    check_episode_args(goal_distance=goal_distance, goal_angle=goal_angle, episodes=episodes, time_limit=time_limit)
    if not isinstance(run, RunData):
        run = RunData(run)
    names, genomes = read_body_set(spec, seed, run.cfg.body.body_plan())
    genomes = [check_genome(run, g, f"--bodies {spec}: {n}") for n, g in zip(names, genomes)]
    policy = run.load_policy()
    if genome_obs == "mean":
        policy = genome_blind(run, policy)
    check_policy_fits(run, genomes[0], eval_task(run.cfg, goal_distance, goal_angle, time_limit), policy[0])
    trained = trained_genomes(run)
    rows = []
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(genomes), unit="body", desc="bodies", dynamic_ncols=True)
    kwargs = dict(goal_distance=goal_distance, goal_angle=goal_angle, episodes=episodes, seed=seed,
                  time_limit=time_limit)
    pool = None
    try:
        if jobs > 1:  # each body's episodes are its own: worker processes give the same figures, sooner
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor

            pool = ProcessPoolExecutor(jobs, mp.get_context("spawn"))
            docs = pool.map(_body_figures, [(str(run.path), g.to_dict(), kwargs, genome_obs) for g in genomes])
        else:
            docs = (_figures(evaluate(run, body=g, policy=policy, **kwargs)) for g in genomes)
        for n, g, doc in zip(names, genomes, docs):
            dist = train_distance(trained, g)
            rows.append({"name": n, "genome": g.to_dict(), "train_distance": None if dist is None else round(dist, 6),
                         **doc})
            if bar:
                bar.update(1)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
        if bar:
            bar.close()
    arr = np.array([r["arrivals"] for r in rows])
    return {
        "version": FORMAT_VERSION, "run": run.name, "policy": policy[1], "bodies_from": spec, "genome_obs": genome_obs,
        "walked": round(float(np.mean(arr >= WALKED)), 6), "walked_threshold": WALKED, "n_bodies": len(rows),
        "median_arrivals": round(float(np.median(arr)), 6),
        "median_falls": round(float(np.median([r["falls"] for r in rows])), 6),
        "fall_kinds": {k: sum(r["fall_kinds"][k] for r in rows) for k in FALL_KINDS},
        "episodes": episodes, "seed": int(seed), "goal_distance_m": float(goal_distance),
        "goal_angle_deg": float(goal_angle), "train_distance": "log-scale Euclidean, to the nearest trained body",
        "bodies": rows,
    }


def describe_bodies(doc: dict[str, Any]) -> str:
    from .evaluate import fall_counts

    lines = [f"{'body':<12} {'arrivals':>8} {'falls':>6} {'speed':>6} {'distance':>8}  gait (falls by kind)"]
    for r in doc["bodies"]:
        d = "-" if r["train_distance"] is None else f"{r['train_distance']:.2f}"
        kinds = fall_counts(r)
        lines.append(f"{r['name']:<12} {100 * r['arrivals']:>7.0f}% {100 * r['falls']:>5.0f}% "
                     f"{r['speed_to_goal_mps']:>6.2f} {d:>8}  {r['label']}" + (f" ({kinds})" if kinds else ""))
    kinds = fall_counts(doc)
    lines.append(f"{doc['run']}: {doc['n_bodies']} bodies from {doc['bodies_from']}, {doc['episodes']} episodes each "
                 f"(goals {doc['goal_distance_m']:g} m within +-{doc['goal_angle_deg']:g} deg, seed {doc['seed']}): "
                 f"walked (>= {100 * WALKED:.0f} % arrivals) {100 * doc['walked']:.0f} %, median arrivals "
                 f"{100 * doc['median_arrivals']:.0f} %, median falls {100 * doc['median_falls']:.0f} %"
                 + (f"; episodes fallen by {kinds}" if kinds else ""))
    return "\n".join(lines)


def judge_archive(run, arch: dict[str, Any], *, episodes: int, seed: int,
                  progress: bool = False) -> list[dict[str, Any]]:
    """Every elite of a MAP-Elites archive (``archive.read_archive``) in ``episodes`` deterministic episodes of the
    final policy (``evaluate.evaluate``: goals 15 m away within +-30 deg, episode i seeded by (seed, i)):
    archive.jsonl's rows (their keys: ``report/map.py``)."""
    from .archive import design_genome
    from .evaluate import evaluate

    policy = run.load_policy()
    cells = arch["cells"]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cells), unit="cell", desc="map", dynamic_ncols=True)
    rows = []
    try:
        for c in cells:
            g = design_genome(run, c["design"])
            doc = evaluate(run, body=g, episodes=episodes, seed=seed, policy=policy)
            rows.append({"index": [int(v) for v in c["index"]], "descriptors": [float(v) for v in c["descriptors"]],
                         "genome": g.to_dict(), "id": int(c["id"]), "fitness": float(c["objective"]),
                         "arrivals": doc["arrivals"], "falls": doc["falls"], "fall_kinds": doc["fall_kinds"],
                         "speed": doc["speed_to_goal_mps"], "label": doc["label"]})
            if bar:
                bar.update(1)
    finally:
        if bar:
            bar.close()
    return rows


def plot_zero_shot(docs: list[dict[str, Any]], out: Path, labels: list[str] | None = None) -> Path:
    """The zero-shot curve: each body's arrivals against its distance to the nearest trained body, per document."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    for k, doc in enumerate(docs):
        pts = [(r["train_distance"], r["arrivals"]) for r in doc["bodies"] if r["train_distance"] is not None]
        if not pts:
            continue
        x, y = np.array(pts).T
        lab = labels[k] if labels else doc["run"]
        ax.scatter(x, 100 * y, s=14, alpha=0.6, label=f"{lab} (walked {100 * doc['walked']:.0f} %)")
        if len(x) >= 5:  # a running median along the distance
            o = np.argsort(x)
            w = max(3, len(x) // 8)
            med = [np.median(y[o][max(0, i - w):i + w + 1]) for i in range(len(x))]
            ax.plot(x[o], 100 * np.array(med), lw=1.5)
    ax.axhline(100 * WALKED, color="grey", ls=":", lw=1)
    ax.set_xlabel("distance to the nearest trained body (log-scale genome space)")
    ax.set_ylabel("arrivals (%)")
    ax.set_ylim(-3, 103)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    return out
