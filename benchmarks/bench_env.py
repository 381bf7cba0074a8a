"""Throughput of the simulator stack against raw MuJoCo, on this machine, in one run.

Single body (the default genome):
  (a) raw ``mujoco.mj_step`` calls/s, plain Python loop, random ctrl;
  (b) ``GoalReachEnv.step`` calls/s x frame_skip, i.e. physics steps/s through the env;
  (c) their ratio (target >= 0.8).

Population (10 mutated default bodies):
  (d) ``PopulationVecEnv.step`` (2 physics threads, one mujoco.batch call): env-steps/s x frame_skip x 10 bodies;
  (e) a raw single-thread Python loop of ``mj_step`` over the same 10 models;
  (f) ``mujoco.rollout`` with 2 threads over the 10 models, many steps per call
      (the "raw 2-thread limit": no Python between physics steps);
  and the ratios (d)/(e) and (d)/(f).

Every figure is in physics steps (mj_step) per second.  Each is measured for a fixed
number of steps after a warm-up, three times, interleaved (a b a b a b ...), and the
median is reported, because shared machines swing ~20% from run to run.

Fairness: random actions make the env's episodes end in falls after a few dozen
control steps, and a body that has fallen (more contacts) steps slower than one that
stands.  So the raw loops reset their data as often as the env resets its episodes
(every ``frame_skip x`` the env's mean episode length, measured in its warm-up), and
the rollout limit restarts from the rest pose every chunk of the same length.

Usage: python benchmarks/bench_env.py [--steps N] [--repeats R]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ.setdefault(_v, "1")  # numpy's BLAS plays no part here; keep it off the cores

import argparse  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import gaitforge  # noqa: E402,F401  (before mujoco: picks the headless GL backend)
import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from mujoco import rollout  # noqa: E402

from gaitforge.world.arena import ArenaConfig  # noqa: E402
from gaitforge.world.scene import build_model  # noqa: E402
from gaitforge.body.genome import Genome, sample_mutated_default  # noqa: E402
from gaitforge.sim.gym_env import GoalReachEnv  # noqa: E402
from gaitforge.sim.vec_env import PopulationVecEnv  # noqa: E402
from gaitforge.task.goal_reach import TaskConfig  # noqa: E402

_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


# --------------------------------------------------------------------------- single body

def raw_single(model, data, ctrl, reset_every):
    """mj_step/s of a plain Python loop with precomputed random ctrl (one row per step)."""
    mujoco.mj_resetData(model, data)
    t = time.perf_counter()
    for k in range(ctrl.shape[0]):
        if k % reset_every == 0:
            mujoco.mj_resetData(model, data)
        data.ctrl[:] = ctrl[k]
        mujoco.mj_step(model, data)
    return ctrl.shape[0] / (time.perf_counter() - t)


def env_single(env, actions):
    """Physics steps/s through GoalReachEnv.step (auto-reset on episode end, as a trainer would)."""
    t = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return actions.shape[0] * env.task_cfg.frame_skip / (time.perf_counter() - t)


def env_breakdown(env, actions):
    """(us per env.step in all, us of it in the physics call ``GoalReachBatch._advance``), from one extra
    run with that call clocked."""
    batch = env.backend
    real = batch._advance
    clock = {"s": 0.0, "n": 0}

    def timed(ctrl):
        t = time.perf_counter()
        out = real(ctrl)
        clock["s"] += time.perf_counter() - t
        clock["n"] += 1
        return out

    batch._advance = timed  # an instance attribute shadows the method for this run only
    try:
        env.reset(seed=0)
        t = time.perf_counter()
        for a in actions:
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()
        total = time.perf_counter() - t
    finally:
        del batch._advance
    return 1e6 * total / len(actions), 1e6 * clock["s"] / max(1, clock["n"])


def mean_episode_length(env, actions):
    lengths, n = [], 0
    env.reset(seed=0)
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        n += 1
        if term or trunc:
            lengths.append(n)
            n = 0
            env.reset()
    return float(np.mean(lengths)) if lengths else float(n)


# --------------------------------------------------------------------------- population

def raw_population(models, datas, ctrl, reset_every):
    """mj_step/s of a single-thread Python loop over all models, one step of each in turn."""
    for m, d in zip(models, datas):
        mujoco.mj_resetData(m, d)
    nstep = ctrl.shape[1]
    t = time.perf_counter()
    for k in range(nstep):
        reset = k % reset_every == 0
        for i, (m, d) in enumerate(zip(models, datas)):
            if reset:
                mujoco.mj_resetData(m, d)
            d.ctrl[:] = ctrl[i, k]
            mujoco.mj_step(m, d)
    return len(models) * nstep / (time.perf_counter() - t)


def rollout_population(pool, models, datas, init, chunks):
    """mj_step/s of mujoco.rollout over all models, one call per chunk of controls, each call from the rest pose."""
    n, chunk, _ = chunks[0].shape
    out = np.empty((n, chunk, init.shape[1]))
    t = time.perf_counter()
    for c in chunks:
        pool.rollout(models, datas, init, c, nstep=chunk, state=out, skip_checks=True)
    return n * chunk * len(chunks) / (time.perf_counter() - t)


def vec_population(venv, actions, frame_skip):
    """Physics steps/s through PopulationVecEnv.step, all bodies together (auto-resets inside)."""
    t = time.perf_counter()
    for a in actions:
        venv.step_async(a)
        venv.step_wait()
    return actions.shape[0] * actions.shape[1] * frame_skip / (time.perf_counter() - t)


# --------------------------------------------------------------------------- main

def _row(label: str, rate: float, runs: list[float], extra: str = "") -> None:
    print(f"  {label:<36}{rate:>10,.0f} mj_step/s   runs: {', '.join(f'{x:,.0f}' for x in runs)}{extra}")


def _ratio(label: str, x: float, extra: str = "") -> None:
    print(f"  {label:<36}{x:>10.2f}{extra}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=12000,
                    help="physics steps per measurement of the single body; the population measures "
                         "2x this many in total over its 10 bodies (default 12000)")
    ap.add_argument("--repeats", type=int, default=3, help="interleaved repeats; the median is reported")
    ap.add_argument("--population", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2, help="physics threads of the VecEnv and of the rollout limit")
    args = ap.parse_args(argv)

    task = TaskConfig()
    fs = task.frame_skip
    rng = np.random.default_rng(0)
    print(f"gaitforge bench_env: mujoco {mujoco.__version__}, numpy {np.__version__}, python "
          f"{platform.python_version()}, {os.cpu_count()} cpus, frame_skip {fs}, dt {ArenaConfig().timestep}")

    # ---------------- single body
    genome = Genome.default()
    model = build_model(genome)
    data = mujoco.MjData(model)
    env = GoalReachEnv(genome=genome, task=task, seed=0)
    nctl = max(1, args.steps // fs)
    actions = rng.uniform(-1, 1, (nctl, 33)).astype(np.float32)
    ep_len = mean_episode_length(env, actions[: min(nctl, 1000)])
    reset_every = max(1, int(round(ep_len * fs)))
    ctrl = np.repeat(actions.astype(np.float64), fs, axis=0)  # the same controls, held for frame_skip steps
    # warm-up
    raw_single(model, data, ctrl[: min(len(ctrl), 1000)], reset_every)
    env.reset(seed=0)
    env_single(env, actions[: min(nctl, 250)])
    raws, envs = [], []
    for _ in range(args.repeats):
        raws.append(raw_single(model, data, ctrl, reset_every))
        env.reset(seed=0)
        envs.append(env_single(env, actions))
    per_step, in_rollout = env_breakdown(env, actions)
    env.close()
    raw, envr = statistics.median(raws), statistics.median(envs)
    print(f"\nsingle default body ({len(ctrl)} physics steps per measurement, median of {args.repeats}; "
          f"random actions end an episode every {ep_len:.1f} control steps, raw loop resets every "
          f"{reset_every} steps)")
    _row("(a) raw mj_step loop", raw, raws)
    _row(f"(b) GoalReachEnv.step x {fs}", envr, envs, f"   (= {envr / fs:,.0f} env steps/s)")
    _ratio("(c) env / raw", envr / raw, "              (target >= 0.80)")
    print(f"  where an env step goes (one more run): {per_step:.0f} us = {in_rollout:.0f} us in the physics call "
          f"({fs} mj_steps; a raw mj_step takes {1e6 / raw:.0f} us) + {per_step - in_rollout:.0f} us of Python/numpy")

    # ---------------- population
    P = args.population
    genomes = [genome] + [sample_mutated_default(np.random.default_rng(s)) for s in range(1, P)]
    models = [build_model(g) for g in genomes]
    datas = [mujoco.MjData(m) for m in models]
    total = 2 * args.steps
    nvec = max(1, total // (P * fs))  # VecEnv step calls
    vact = rng.uniform(-1, 1, (nvec, P, 33)).astype(np.float32)
    pctrl = np.ascontiguousarray(np.repeat(vact.transpose(1, 0, 2).astype(np.float64), fs, axis=1))  # (P, nstep, nu)
    venv = PopulationVecEnv(genomes, task=task, nthread=args.threads, seed=0)
    pool = rollout.Rollout(nthread=args.threads)
    tdatas = [mujoco.MjData(models[0]) for _ in range(args.threads)]
    init = np.zeros((P, mujoco.mj_stateSize(models[0], _FULL)))
    for i, (m, d) in enumerate(zip(models, datas)):
        mujoco.mj_resetData(m, d)
        mujoco.mj_forward(m, d)
        mujoco.mj_getState(m, d, init[i], _FULL)
    chunk = min(reset_every, pctrl.shape[1])
    # contiguous (P, chunk, nu) blocks: rollout reads raw buffers when skip_checks is on
    chunks = [np.ascontiguousarray(pctrl[:, k:k + chunk]) for k in range(0, pctrl.shape[1] - chunk + 1, chunk)]
    # warm-up
    venv.reset()
    vec_population(venv, vact[: min(nvec, 50)], fs)
    raw_population(models, datas, pctrl[:, : min(pctrl.shape[1], 200)], reset_every)
    rollout_population(pool, models, tdatas, init, chunks[:3])
    vecs, raws1, rolls = [], [], []
    for _ in range(args.repeats):
        venv.reset()
        vecs.append(vec_population(venv, vact, fs))
        raws1.append(raw_population(models, datas, pctrl, reset_every))
        rolls.append(rollout_population(pool, models, tdatas, init, chunks))
    venv.close()
    pool.close()
    v, r1, r2 = statistics.median(vecs), statistics.median(raws1), statistics.median(rolls)
    print(f"\npopulation of {P} bodies ({P * pctrl.shape[1]} physics steps per measurement, "
          f"median of {args.repeats}, {args.threads} physics threads)")
    _row(f"(d) PopulationVecEnv.step x {fs}", v, vecs, f"   (= {v / fs:,.0f} env steps/s, all bodies)")
    _row("(e) raw mj_step loop, 1 thread", r1, raws1)
    _row(f"(f) mujoco.rollout, {args.threads} threads", r2, rolls, f"   ({chunk} steps x {P} models per call)")
    _ratio("(d)/(e) vec env / raw 1 thread", v / r1)
    _ratio(f"(d)/(f) vec env / raw {args.threads}-thread limit", v / r2)
    _ratio(f"(f)/(e) gain of {args.threads} threads, raw", r2 / r1)


if __name__ == "__main__":
    main()
