"""``gaitforge bench``: throughput against the physics limit and against SB3's defaults, in one run.

Each stage runs in its own subprocess (so each gets its own peak memory figure and no
stage warms another's caches), in this order, and the table prints ratios between them:

- ``raw2``: the raw 2-thread MuJoCo limit on our bodies: ``mujoco.rollout`` over the P
  models, 150 physics steps of random control per call from the rest pose (control steps =
  physics steps / frame skip);
- ``batched``: our PopulationVecEnv stepping random actions (collection without a policy);
- ``train``: end-to-end co-evolution training (``Trainer``, PPO updates, GA, checkpoints);
- ``sb3``: SB3's default PPO (n_steps 2048, batch 64, 10 epochs, 64x64) on a plain
  ``DummyVecEnv`` of P ``GoalReachEnv`` copies of the same bodies.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

SEED_STEPS_PER_S = 600.0


def _bodies(p: int, seed: int = 0):
    import numpy as np

    from .body.genome import sample_mutated_default

    rng = np.random.default_rng(seed)
    return [sample_mutated_default(rng) for _ in range(p)]


def stage_raw2(p: int, steps: int, torque: float) -> dict:
    import mujoco
    import numpy as np
    from mujoco import rollout

    from .body.builder import BodyConfig, build_model
    from .task.goal_reach import TaskConfig

    models = [build_model(g, BodyConfig(torque_multiplier=torque)) for g in _bodies(p)]
    datas = [mujoco.MjData(models[0]) for _ in range(2)]
    full = mujoco.mjtState.mjSTATE_FULLPHYSICS
    s0 = np.zeros((p, mujoco.mj_stateSize(models[0], full)))
    for i, m in enumerate(models):
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        mujoco.mj_getState(m, d, s0[i], full)
    fs = TaskConfig().frame_skip
    # Random controls from the rest pose, restarted every 150 physics steps: what the env does
    # under random actions (episodes end in falls after ~40 control steps), so the comparison is fair.
    nstep = 150
    ctrl = np.random.default_rng(0).uniform(-1, 1, (p, nstep, models[0].nu))
    with rollout.Rollout(nthread=2) as r:
        r.rollout(models, datas, s0, ctrl, nstep=nstep)  # warm-up
        n = max(1, steps * fs // (p * nstep))
        t = time.perf_counter()
        for _ in range(n):
            st, _ = r.rollout(models, datas, s0, ctrl, nstep=nstep)
        dt = time.perf_counter() - t
    return {"physics_steps_per_s": n * p * nstep / dt, "steps_per_s": n * p * nstep / dt / fs}


def stage_batched(p: int, steps: int, torque: float) -> dict:
    import numpy as np

    from .body.builder import BodyConfig
    from .sim.vec_env import PopulationVecEnv

    env = PopulationVecEnv(_bodies(p), BodyConfig(torque_multiplier=torque), nthread=2, seed=0)
    env.reset()
    rng = np.random.default_rng(0)
    acts = rng.uniform(-1, 1, (64, p, 33)).astype(np.float32)
    for k in range(20):
        env.step(acts[k % 64])
    n = max(1, steps // p)
    t = time.perf_counter()
    for k in range(n):
        env.step(acts[k % 64])
    dt = time.perf_counter() - t
    env.close()
    return {"steps_per_s": n * p / dt}


def stage_train(p: int, steps: int, torque: float) -> dict:
    from .run.config import resolve
    from .run.store import RunDir
    from .run.trainer import Trainer

    rounds = max(2, steps // (p * 500))
    cfg = resolve(None, overrides={"population": p, "round_steps": p * 500, "total_steps": p * 500 * (rounds + 1),
                                   "body": {"torque_multiplier": torque}})
    with tempfile.TemporaryDirectory() as d:
        tr = Trainer(cfg, RunDir.create(os.path.join(d, "run"), cfg.to_dict(), "bench"))
        cfg.total_steps = p * 500  # one warm-up generation
        tr.train(progress=False)
        cfg.total_steps = p * 500 * (rounds + 1)
        t = time.perf_counter()
        tr.train(progress=False)
        dt = time.perf_counter() - t
        tr.close()
    return {"steps_per_s": p * 500 * rounds / dt}


def stage_sb3(p: int, steps: int, torque: float) -> dict:
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from .sim.gym_env import GoalReachEnv

    torch.set_num_threads(1)
    bodies = _bodies(p)
    env = DummyVecEnv([lambda g=g: GoalReachEnv(genome=g, torque_multiplier=torque, seed=0) for g in bodies])
    model = PPO("MlpPolicy", env, seed=0, device="cpu", verbose=0)
    model.learn(2048 * p)  # warm-up: one default rollout + update
    n = max(2048 * p, (steps // (2048 * p)) * 2048 * p)
    t = time.perf_counter()
    model.learn(n, reset_num_timesteps=False)
    dt = time.perf_counter() - t
    return {"steps_per_s": n / dt}


STAGES = {"raw2": stage_raw2, "batched": stage_batched, "train": stage_train, "sb3": stage_sb3}


def _run_stage(name: str, p: int, steps: int, torque: float) -> dict:
    cmd = [sys.executable, "-m", "gaitforge.bench", "--stage", name, "--population", str(p),
           "--steps", str(steps), "--torque", str(torque)]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"bench stage {name} failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def run_all(p: int, steps: int, torque: float, stages: list[str]) -> dict[str, dict]:
    res = {}
    for s in stages:
        print(f"  running {s} ...", file=sys.stderr, flush=True)
        res[s] = _run_stage(s, p, steps, torque)
    return res


def format_table(res: dict[str, dict]) -> str:
    raw = res.get("raw2", {}).get("steps_per_s")
    base = res.get("sb3", {}).get("steps_per_s")
    label = {"raw2": "raw MuJoCo, 2 threads (limit)", "batched": "batched collection (no policy)",
             "train": "end-to-end training (ours)", "sb3": "SB3 default PPO + DummyVecEnv (baseline)"}
    lines = [f"{'stage':<42}{'control steps/s':>16}{'vs limit':>10}{'vs SB3':>9}{'vs seed':>9}{'peak MB':>9}"]
    for k, v in res.items():
        sps = v["steps_per_s"]
        r_lim = f"{sps / raw:.2f}" if raw else "-"
        r_b = f"{sps / base:.2f}" if base else "-"
        lines.append(f"{label[k]:<42}{sps:>16,.0f}{r_lim:>10}{r_b:>9}{sps / SEED_STEPS_PER_S:>9.1f}{v['peak_mb']:>9.0f}")
    if "raw2" in res:
        lines.append(f"(raw limit in physics steps/s: {res['raw2']['physics_steps_per_s']:,.0f}; "
                     f"control step = 4 physics steps; seed: {SEED_STEPS_PER_S:.0f} steps/s)")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="gaitforge bench", description=__doc__.splitlines()[0])
    ap.add_argument("--stage", choices=list(STAGES), help=argparse.SUPPRESS)
    ap.add_argument("--population", type=int, default=10)
    ap.add_argument("--steps", type=int, default=50_000, help="control steps measured per stage (default 50,000)")
    ap.add_argument("--torque", type=float, default=500.0)
    ap.add_argument("--only", nargs="+", choices=list(STAGES), help="run only these stages")
    ap.add_argument("--json", help="also write the figures to this JSON file")
    args = ap.parse_args(argv)
    if args.stage:
        r = STAGES[args.stage](args.population, args.steps, args.torque)
        r["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(json.dumps(r))
        return 0
    res = run_all(args.population, args.steps, args.torque, args.only or list(STAGES))
    print(format_table(res))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(res, f, indent=2)
    return 0


def add_bench_commands(sub) -> None:
    b = sub.add_parser("bench", help="throughput: physics limit, batched env, training, SB3 baseline",
                       description=__doc__.splitlines()[0])
    b.add_argument("--population", type=int, default=10)
    b.add_argument("--steps", type=int, default=50_000, help="control steps measured per stage (default 50,000)")
    b.add_argument("--torque", type=float, default=500.0)
    b.add_argument("--only", nargs="+", choices=list(STAGES))
    b.add_argument("--json")
    b.set_defaults(func=lambda a: main(
        ["--population", str(a.population), "--steps", str(a.steps), "--torque", str(a.torque)]
        + (["--only", *a.only] if a.only else []) + (["--json", a.json] if a.json else [])))


if __name__ == "__main__":
    sys.exit(main())
