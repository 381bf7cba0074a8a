"""``gaitforge bench``: throughput against the physics limit and against SB3's defaults, in one run.

A shared machine's speed drifts over tens of seconds, so figures measured at different times
are compared only where the drift cancels. Three kinds of subprocess run one after another
(each has its own peak memory and warms no other's caches): ``physics``, then ``train``,
``sb3`` and ``train`` again. The figures:

- ``raw2``: the raw 2-thread MuJoCo limit on our bodies: ``mujoco.rollout`` over the P
  models, 150 physics steps of random control per call from the rest pose (control steps =
  physics steps / frame skip);
- ``batched``: our PopulationVecEnv stepping random actions (collection without a policy);
- both in the one ``physics`` process, in ``--windows`` pairs of timed ~1 s windows, raw first
  in even pairs and batched first in odd ones; each is reported as its median over the
  windows, and batched/raw as the median (and min-max) of the per-pair ratios, which drift
  between pairs leaves alone;
- ``train``: end-to-end co-evolution training (``Trainer``, PPO updates, GA, checkpoints),
  run before and after ``sb3`` (when both are measured) and reported as the mean of the two,
  so a drift across the ``sb3`` run cancels to first order in the ratio to SB3;
- ``sb3``: SB3's default PPO (n_steps 2048, batch 64, 10 epochs, 64x64) on a plain
  ``DummyVecEnv`` of P ``GoalReachEnv`` copies of the same bodies;
- ``env``: one default body alone, ``GoalReachEnv.step`` against a plain Python loop of
  ``mujoco.mj_step`` on the same model and controls, interleaved repeats: the share of the
  physics limit the single Gymnasium env keeps, and the microseconds of Python and numpy per step.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from statistics import median

SEED_STEPS_PER_S = 600.0


def _bodies(p: int, seed: int = 0):
    import numpy as np

    from .body.genome import sample_mutated_default

    rng = np.random.default_rng(seed)
    return [sample_mutated_default(rng) for _ in range(p)]


def _timed(step, window_s: float) -> float:
    """Call ``step`` (which returns the steps it made) for at least ``window_s`` seconds; steps/s."""
    n = 0
    t = time.perf_counter()
    while (dt := time.perf_counter() - t) < window_s:
        n += step()
    return n / dt


def _default_run(torque: float):
    """(body config, task config of the start lesson) of a default run at strength `torque`."""
    from .run.config import resolve

    cfg = resolve(None, overrides={"body": {"torque_multiplier": torque}})
    return cfg.body_config(), cfg.task_config(cfg.curriculum.start_lesson)


def stage_physics(p: int, torque: float, windows: int = 6, window_s: float = 1.0) -> dict:
    """``raw2`` and ``batched`` in alternating timed windows of one process, so drift cancels in their ratio."""
    import mujoco
    import numpy as np
    from mujoco import rollout

    from .world.scene import build_model
    from .sim.vec_env import PopulationVecEnv

    body, task = _default_run(torque)
    models = [build_model(g, body) for g in _bodies(p)]
    datas = [mujoco.MjData(models[0]) for _ in range(2)]
    full = mujoco.mjtState.mjSTATE_FULLPHYSICS
    s0 = np.zeros((p, mujoco.mj_stateSize(models[0], full)))
    for i, m in enumerate(models):
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        mujoco.mj_getState(m, d, s0[i], full)
    fs = task.frame_skip
    # Random controls from the rest pose, restarted every 150 physics steps: what the env does
    # under random actions (episodes end in falls after ~40 control steps), so the comparison is fair.
    nstep = 150
    ctrl = np.random.default_rng(0).uniform(-1, 1, (p, nstep, models[0].nu))
    env = PopulationVecEnv(_bodies(p), body, task, nthread=2, seed=0)
    env.reset()
    acts = np.random.default_rng(0).uniform(-1, 1, (64, p, 33)).astype(np.float32)
    k = 0

    def env_step() -> int:
        nonlocal k
        env.step(acts[k % 64])
        k += 1
        return p

    raw_sps, bat_sps = [], []
    with rollout.Rollout(nthread=2) as r:
        def raw_step() -> int:
            r.rollout(models, datas, s0, ctrl, nstep=nstep)
            return p * nstep

        raw_step()  # warm-up
        for _ in range(20):
            env_step()
        for w in range(windows):
            if w % 2 == 0:
                raw_sps.append(_timed(raw_step, window_s) / fs)
                bat_sps.append(_timed(env_step, window_s))
            else:
                bat_sps.append(_timed(env_step, window_s))
                raw_sps.append(_timed(raw_step, window_s) / fs)
    env.close()
    ratios = [b / r for b, r in zip(bat_sps, raw_sps)]
    return {
        "raw2": {"steps_per_s": median(raw_sps), "physics_steps_per_s": median(raw_sps) * fs,
                 "windows_steps_per_s": raw_sps},
        "batched": {"steps_per_s": median(bat_sps), "windows_steps_per_s": bat_sps,
                    "vs_raw_median": median(ratios), "vs_raw_min": min(ratios), "vs_raw_max": max(ratios),
                    "vs_raw_windows": ratios},
        "windows": windows, "window_s": window_s,
    }


def stage_train(p: int, steps: int, torque: float) -> dict:
    from .run.config import resolve
    from .run.store import RunDir
    from .run.trainer import Trainer

    base = resolve(None)
    per_body = base.steps_per_individual  # a default run's steps per body and generation
    rounds = max(2, steps // (p * per_body))
    # p bred bodies and none drawn: the same bodies as SB3's side of the benchmark
    cfg = resolve(None, overrides={"population": p, "round_steps": p * per_body, "drawn_bodies": {"count": 0},
                                   "total_steps": p * per_body * (rounds + 1), "body": {"torque_multiplier": torque}})
    with tempfile.TemporaryDirectory() as d:
        tr = Trainer(cfg, RunDir.create(os.path.join(d, "run"), cfg.to_dict(), "bench"))
        cfg.total_steps = p * per_body  # one warm-up generation
        tr.train(progress=False)
        cfg.total_steps = p * per_body * (rounds + 1)
        t = time.perf_counter()
        tr.train(progress=False)
        dt = time.perf_counter() - t
        tr.close()
    return {"steps_per_s": p * per_body * rounds / dt}


def stage_sb3(p: int, steps: int, torque: float) -> dict:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.logger import Logger
    from stable_baselines3.common.vec_env import DummyVecEnv

    from .sim.gym_env import GoalReachEnv

    torch.set_num_threads(1)
    bodies = _bodies(p)
    body, task = _default_run(torque)
    env = DummyVecEnv([lambda g=g: GoalReachEnv(genome=g, body=body, task=task, seed=0) for g in bodies])
    model = PPO("MlpPolicy", env, seed=0, device="cpu", verbose=0)
    model.set_logger(Logger(None, []))  # learn() would make an empty SB3-<time> folder in /tmp otherwise
    model.learn(2048 * p)  # warm-up: one default rollout + update
    n = max(2048 * p, (steps // (2048 * p)) * 2048 * p)
    t = time.perf_counter()
    model.learn(n, reset_num_timesteps=False)
    dt = time.perf_counter() - t
    return {"steps_per_s": n / dt}


def _raw_loop(model, data, ctrl, reset_every: int) -> float:
    """mj_step/s of a plain Python loop over precomputed controls (a row per physics step), reset every
    ``reset_every`` steps as the env resets its episodes."""
    import mujoco

    mujoco.mj_resetData(model, data)
    t = time.perf_counter()
    for k in range(ctrl.shape[0]):
        if k % reset_every == 0:
            mujoco.mj_resetData(model, data)
        data.ctrl[:] = ctrl[k]
        mujoco.mj_step(model, data)
    return ctrl.shape[0] / (time.perf_counter() - t)


def _env_loop(env, actions) -> tuple[float, list[int]]:
    """(control steps/s through ``env.step``, the lengths of the episodes it finished), auto-resetting."""
    lengths, n = [], 0
    env.reset(seed=0)
    t = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        n += 1
        if term or trunc:
            lengths.append(n)
            n = 0
            env.reset()
    return len(actions) / (time.perf_counter() - t), lengths


def stage_env(torque: float, steps: int = 3000, repeats: int = 3) -> dict:
    """``env``: the default body in one ``GoalReachEnv`` against a raw ``mj_step`` loop on its model.

    Random actions end an episode in a fall after a few dozen control steps, and a fallen body steps
    slower than a standing one, so the raw loop resets as often as the env's episodes end."""
    import mujoco
    import numpy as np

    from .body.genome import Genome
    from .sim.gym_env import GoalReachEnv
    from .world.scene import build_model

    body, task = _default_run(torque)
    genome = Genome.default()
    env = GoalReachEnv(genome=genome, body=body, task=task, seed=0)
    model = build_model(genome, body, textures=False)
    data = mujoco.MjData(model)
    fs = task.frame_skip
    actions = np.random.default_rng(0).uniform(-1, 1, (steps, model.nu)).astype(np.float32)
    _, lengths = _env_loop(env, actions[: min(steps, 500)])  # warm-up, and the episodes' length
    reset_every = fs * max(1, round(float(np.mean(lengths)) if lengths else steps))
    ctrl = np.repeat(actions.astype(np.float64), fs, axis=0)  # the same controls, held for frame_skip steps
    _raw_loop(model, data, ctrl[:1000], reset_every)
    env_sps, raw_sps = [], []
    for _ in range(repeats):  # interleaved, so drift touches both alike
        raw_sps.append(_raw_loop(model, data, ctrl, reset_every) / fs)
        env_sps.append(_env_loop(env, actions)[0])
    env.close()
    e, r = median(env_sps), median(raw_sps)
    return {"steps_per_s": e, "raw_steps_per_s": r, "vs_raw": e / r, "python_us": 1e6 * (1 / e - 1 / r),
            "runs_steps_per_s": env_sps, "raw_runs_steps_per_s": raw_sps, "episode_steps": reset_every // fs}


STAGES = ["raw2", "batched", "train", "sb3", "env"]  # the figures reported, in table order
LABELS = {"raw2": "raw MuJoCo, 2 threads (limit)", "batched": "batched collection (no policy)",
          "train": "end-to-end training (ours)", "sb3": "SB3 default PPO + DummyVecEnv (baseline)",
          "env": "one GoalReachEnv, one body"}


def _run_stage(name: str, p: int, steps: int, torque: float, windows: int) -> dict:
    """Run one ``--stage`` process of this module; its JSON figures."""
    cmd = [sys.executable, "-m", "gaitforge.bench", "--stage", name, "--population", str(p),
           "--steps", str(steps), "--torque", str(torque), "--windows", str(windows)]
    out = subprocess.run(cmd, check=False, capture_output=True, text=True)
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise RuntimeError(f"bench stage {name} failed (exit {out.returncode}): {last}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_all(p: int, steps: int, torque: float, stages: list[str], windows: int = 6) -> dict[str, dict]:
    """Run the processes that ``stages`` need; figures keyed by stage, in table order.

    ``raw2`` and ``batched`` always come together from one ``physics`` process; ``train`` runs
    before and after ``sb3`` when both are asked for, and is reported as the mean of its runs.
    """
    procs = (["physics"] if {"raw2", "batched"} & set(stages) else []) + [s for s in ("train", "sb3") if s in stages]
    if "train" in procs and "sb3" in procs:
        procs.append("train")
    if "env" in stages:
        procs.append("env")
    got: dict[str, list[dict]] = {}
    for s in procs:
        print(f"  running {s} ...", file=sys.stderr, flush=True)
        got.setdefault(s, []).append(_run_stage(s, p, steps, torque, windows))
    res: dict[str, dict] = {}
    if "physics" in got:
        ph = got["physics"][0]
        for k in ("raw2", "batched"):
            res[k] = {**ph[k], "peak_mb": ph["peak_mb"], "windows": ph["windows"], "window_s": ph["window_s"]}
    if "train" in got:
        runs = got["train"]
        res["train"] = {"steps_per_s": sum(r["steps_per_s"] for r in runs) / len(runs),
                        "runs_steps_per_s": [r["steps_per_s"] for r in runs],
                        "peak_mb": max(r["peak_mb"] for r in runs)}
    for k in ("sb3", "env"):
        if k in got:
            res[k] = got[k][0]
    return res


def format_table(res: dict[str, dict]) -> str:
    """The figures as a table (ratios to the raw limit, SB3 and the seed) and notes on how they were paired."""
    raw = res.get("raw2", {}).get("steps_per_s")
    base = res.get("sb3", {}).get("steps_per_s")
    lines = [f"{'stage':<42}{'control steps/s':>16}{'vs limit':>10}{'vs SB3':>9}{'vs seed':>9}{'peak MB':>9}"]
    for k in STAGES:
        if k not in res or k == "env":  # the single env is not one of the population's figures: a line below
            continue
        v = res[k]
        sps = v["steps_per_s"]
        lim = v.get("vs_raw_median", sps / raw if raw else None)  # batched: the median per-pair ratio
        r_lim = f"{lim:.2f}" if lim is not None else "-"
        r_b = f"{sps / base:.2f}" if base else "-"
        peak = f"{v['peak_mb']:.0f}" + ("*" if k in ("raw2", "batched") else " ")
        lines.append(f"{LABELS[k]:<42}{sps:>16,.0f}{r_lim:>10}{r_b:>9}{sps / SEED_STEPS_PER_S:>9.1f}{peak:>9}")
    if "raw2" in res:
        v = res["raw2"]
        lines.append(f"* raw and batched share one process (one peak); medians of {v['windows']} alternating pairs "
                     f"of ~{v['window_s']:g} s windows")
        lines.append(f"(raw limit in physics steps/s: {v['physics_steps_per_s']:,.0f}; "
                     f"control step = 4 physics steps; seed: {SEED_STEPS_PER_S:.0f} steps/s)")
    if "batched" in res:
        v = res["batched"]
        lines.append(f"batched/raw per pair: median {v['vs_raw_median']:.3f}, "
                     f"min-max {v['vs_raw_min']:.3f}-{v['vs_raw_max']:.3f}")
    if "train" in res:
        runs = res["train"]["runs_steps_per_s"]
        how = "before and after sb3, mean" if len(runs) > 1 else "one run"
        lines.append(f"train runs ({how}): " + ", ".join(f"{r:,.0f}" for r in runs) + " steps/s")
    if "env" in res:
        v = res["env"]
        lines.append(f"{LABELS['env']}: {v['steps_per_s']:,.0f} control steps/s, {v['vs_raw']:.2f} of a raw "
                     f"mj_step loop on its model ({v['raw_steps_per_s']:,.0f}); {v['python_us']:.0f} us of Python "
                     f"and numpy per step (episodes of {v['episode_steps']} steps under random actions)")
    return "\n".join(lines)


def _whole(least: int):
    """An argparse type: a whole number of at least ``least``, else a one-line argparse error."""
    def parse(s: str) -> int:
        try:
            n = int(s)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {s!r}") from None
        if n < least:
            raise argparse.ArgumentTypeError(f"must be at least {least}, got {n}")
        return n
    return parse


def _torque(s: str) -> float:
    """``--torque``: a finite number above 0 (N·m per 0.05 m² of cross-section), else a one-line error."""
    try:
        t = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {s!r}") from None
    if not (math.isfinite(t) and t > 0):
        raise argparse.ArgumentTypeError(f"must be a finite number above 0, got {s}")
    return t


def _add_args(ap: argparse.ArgumentParser) -> None:
    """The bench options, shared by ``python -m gaitforge.bench`` and ``gaitforge bench``."""
    ap.add_argument("--stage", choices=["physics", "train", "sb3", "env"], help=argparse.SUPPRESS)
    ap.add_argument("--population", type=_whole(2), default=10,
                    help="bodies stepped together, as in a run's population (at least 2; default 10)")
    ap.add_argument("--steps", type=_whole(1000), default=50_000,
                    help="control steps measured per train and sb3 run (default 50,000)")
    ap.add_argument("--torque", type=_torque, default=None,
                    help="the strength T of the bodies, as in a run's body.torque_multiplier (default: a default "
                         "run's, 250)")
    ap.add_argument("--windows", type=_whole(1), default=6, metavar="N",
                    help="raw/batched pairs of ~1 s timed windows (default 6)")
    ap.add_argument("--only", nargs="+", choices=STAGES,
                    help="run only these stages (raw2 or batched runs both: they are measured together)")
    ap.add_argument("--json", help="also write the figures (per-window ones included) to this JSON file")


def _execute(args: argparse.Namespace) -> int:
    """One stage's figures as JSON (``--stage``, in a subprocess), or the whole bench and its table."""
    if args.torque is None:  # the bodies of a default run (``gaitforge train`` with no options)
        from .run.config import resolve

        args.torque = float(resolve(None).body.torque_multiplier)
    if args.stage:
        if args.stage == "physics":
            r = stage_physics(args.population, args.torque, args.windows)
        elif args.stage == "env":
            r = stage_env(args.torque)
        else:
            r = {"train": stage_train, "sb3": stage_sb3}[args.stage](args.population, args.steps, args.torque)
        r["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(json.dumps(r))
        return 0
    try:
        res = run_all(args.population, args.steps, args.torque, args.only or STAGES, args.windows)
    except RuntimeError as e:  # a stage's process failed: _run_stage's one line, not a traceback
        print(f"gaitforge bench: {e}", file=sys.stderr)
        return 1
    print(format_table(res))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(res, f, indent=2)
    return 0


def main(argv: list[str] | None = None) -> int:
    from .errors import OneLineParser

    ap = OneLineParser(prog="gaitforge bench", description=__doc__.splitlines()[0])
    _add_args(ap)
    return _execute(ap.parse_args(argv))


def add_bench_commands(sub) -> None:
    """Add ``gaitforge bench`` to the CLI's subcommands."""
    b = sub.add_parser("bench", help="throughput: physics limit, batched env, training, SB3 baseline, one env",
                       description=__doc__.splitlines()[0])
    _add_args(b)
    b.set_defaults(func=_execute)


if __name__ == "__main__":
    sys.exit(main())
