"""N bodies (same topology, any proportions) stepped as one batch, with the task around them.

``GoalReachBatch`` is the one runtime behind both the single Gymnasium env (N = 1,
stepped in the calling thread) and the population's SB3 VecEnv (N = P, split over a
persistent pool of threads; MuJoCo releases the GIL while it steps, so they use every core).
One ``step`` call advances every body ``frame_skip`` physics steps.

Why threads over persistent MjData rather than one ``mujoco.rollout`` call over the whole
batch: rollout starts every trajectory from a cold solver and its pool's set-up, so called
once per control step it ran 30 k physics steps/s against 42 k this way (measured).  Each
thread does use rollout's C entry point on one env at a time (``nthread=0``, the env's own
MjData and warm start passed in), so that the frame_skip physics steps of an env cost one
release of the GIL instead of frame_skip + 3 Python calls: ~7% faster, and bit-identical
to a plain ``mj_step`` loop (tested).
Observations come from the physics state (exact, end of the control step) and from
contact sensors, which MuJoCo evaluates at the start of the last physics step, 10 ms earlier.

A future distributed backend (e.g. Ray actors, each holding one GoalReachBatch) only
has to offer the same ``reset_env`` / ``step`` / ``set_bodies`` methods.
"""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import _rollout

from ..body import parts as P
from ..body.builder import BodyConfig, build_model, geom_name
from ..body.genome import Genome
from ..task import goal_reach as T
from ..world.arena import FLOOR, GOAL_BODY, GOAL_DISC

_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
_CTRL = int(mujoco.mjtState.mjSTATE_CTRL)
_MAX_QVEL = 1e3  # rad/s or m/s: beyond this the simulation has blown up
_CLOCK0 = 1.0  # s, physics time at the start of an episode


@dataclass
class StepResult:
    """Outcome of one batched step; every array has leading axis N."""

    obs: np.ndarray  # (N, OBS_SIZE) float32
    reward: np.ndarray  # (N,)
    terminated: np.ndarray  # (N,) bool: goal reached or fell
    truncated: np.ndarray  # (N,) bool: time limit or unstable simulation
    terms: dict[str, np.ndarray]  # reward terms, each (N,)
    reached: np.ndarray  # (N,) bool
    fell: np.ndarray  # (N,) bool
    unstable: np.ndarray  # (N,) bool


class GoalReachBatch:
    """N goal-reaching episodes, one body each, stepped together.

    Args:
        genomes: N valid genomes (built into N models).
        body: how genomes become models (actuation, T).
        task: the lesson, reward weights and limits (shared by all N).
        nthread: rollout threads; 0 steps in the calling thread.
        seed: base seed; env i draws its resets from its own generator (seed, i).
        textures: build the models with the arena's textures (for drawing); False builds faster,
            with the same physics.
    """

    def __init__(self, genomes: list[Genome], body: BodyConfig = BodyConfig(), task: T.TaskConfig = T.TaskConfig(),
                 nthread: int = 0, seed: int | None = None, textures: bool = True):
        self.body = body
        self.textures = textures
        self.task = task
        self.nthread = int(nthread)
        self._workers = ThreadPoolExecutor(self.nthread - 1) if self.nthread > 1 else None  # + the caller
        self._local = threading.local()  # each thread's own rollout runner
        self.seed(seed)
        self.set_bodies(genomes)

    # ------------------------------------------------------------------ set-up
    def seed(self, seed: int | None) -> None:
        self._seed = seed
        self._rngs: list[np.random.Generator] = []

    def _rng(self, i: int) -> np.random.Generator:
        while len(self._rngs) <= i:
            k = len(self._rngs)
            ss = np.random.SeedSequence(self._seed, spawn_key=(k,)) if self._seed is not None else None
            self._rngs.append(np.random.default_rng(ss))
        return self._rngs[i]

    def rng_states(self) -> list[dict]:
        """The reset generators' states (for checkpoints)."""
        return [r.bit_generator.state for r in self._rngs]

    def set_rng_states(self, states: list[dict]) -> None:
        self._rngs = []
        for s in states:
            r = np.random.default_rng()
            r.bit_generator.state = s
            self._rngs.append(r)

    def set_bodies(self, genomes: list[Genome], models: list[mujoco.MjModel] | None = None) -> None:
        """Swap in new bodies (N may change); every episode must be reset afterwards.

        Models for genomes that did not change are kept, not rebuilt.
        """
        old = dict(zip(getattr(self, "genomes", []), getattr(self, "models", [])))
        self.genomes = list(genomes)
        if models is None:
            models = [old[g] if g in old else build_model(g, self.body, self.textures) for g in self.genomes]
        self.models = models
        self.n = len(models)
        m0 = models[0]
        for m in models:
            if (m.nq, m.nv, m.nu, m.nsensordata) != (m0.nq, m0.nv, m0.nu, m0.nsensordata):
                raise ValueError("all bodies in a batch must share one topology")
        self.nq, self.nv, self.nu = m0.nq, m0.nv, m0.nu
        self.nstate = mujoco.mj_stateSize(m0, _FULL)
        self._dt = float(m0.opt.timestep)
        self._iq = 1  # state layout: time, qpos, qvel, act, ...
        self._iv = 1 + self.nq
        self._datas = [mujoco.MjData(m) for m in models]  # env i's own data: stepping, resets, rendering
        # Per-env views and buffers for rollout's C entry point (shapes with a leading batch of 1).
        fs = self.task.frame_skip
        self._m1 = [[m] for m in models]
        self._d1 = [[d] for d in self._datas]
        self._warm_src = [d.qacc_warmstart for d in self._datas]  # views of each env's solver warm start
        self._warm = np.zeros((self.n, self.nv))
        self._ctrl = np.zeros((self.n, fs, m0.nu))
        self._traj = np.zeros((self.n, fs, mujoco.mj_stateSize(m0, _FULL)))
        self._trajsens = np.zeros((self.n, fs, m0.nsensordata))
        self._order = sorted(range(self.n), key=lambda i: -float(models[i].body_mass.sum()))
        self.state = np.zeros((self.n, self.nstate))
        # Env i's rollout arguments, built once as views into the batch arrays, so that stepping an env
        # costs one warm-start copy and one call.
        self._args = [(self._m1[i], self._d1[i], fs, _CTRL, self.state[i:i + 1], self._warm[i:i + 1],
                       self._ctrl[i:i + 1], self._traj[i:i + 1], self._trajsens[i:i + 1], None)
                      for i in range(self.n)]
        # What mj_resetData leaves in each env's physics state (clock at _CLOCK0), and its hinge limits:
        # a reset starts from a copy of this instead of clearing the whole MjData.
        self._rest = np.zeros((self.n, self.nstate))
        for i, (m, d) in enumerate(zip(models, self._datas)):
            d.time = _CLOCK0
            mujoco.mj_getState(m, d, self._rest[i], _FULL)
        self._jnt_lo = np.array([m.jnt_range[1:, 0] for m in models])
        self._jnt_hi = np.array([m.jnt_range[1:, 1] for m in models])
        self.goal = np.zeros((self.n, 2))
        self.dist = np.zeros(self.n)
        self.feet = np.zeros((self.n, len(P.FEET)))
        self.steps = np.zeros(self.n, dtype=np.int64)
        self.start_z = np.ones(self.n)  # m, each env's torso height at its last reset
        sid = [mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_SENSOR, f"{f}_floor") for f in P.FEET]
        self._feet_adr = np.array([m0.sensor_adr[i] for i in sid])
        self._fall_adr = np.array([m0.sensor_adr[mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_SENSOR, f"{p}_floor")]
                                   for p in ("torso", "head")])
        self._foot_geoms = [mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_GEOM, geom_name(f)) for f in P.FEET]
        self._floor_geom = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_GEOM, FLOOR)

    def set_task(self, task: T.TaskConfig) -> None:
        """Change the lesson: goals move at each env's next reset; reward weights, radius and time
        limit apply from the next step (the trainer changes it only between rounds, before resets).
        frame_skip must not change."""
        if task.frame_skip != self.task.frame_skip:
            raise ValueError("frame_skip cannot change on a live batch")
        self.task = task

    # ------------------------------------------------------------------ episodes
    def reset_env(self, i: int) -> np.ndarray:
        """Start a new episode for env i; returns its observation (OBS_SIZE,)."""
        m, d, rng = self.models[i], self._datas[i], self._rng(i)
        # The state mj_resetData gives, with noise on the hinges.  The physics clock starts at 1 s
        # (nothing depends on time): MuJoCo's own divergence reset sets it to 0, so a reset inside a
        # step always shows as time going back.
        st = self.state[i]
        st[:] = self._rest[i]
        noise = self.task.reset_noise
        nj = self.nq - 7
        hinge_q = st[self._iq + 7:self._iq + self.nq]
        hinge_q += rng.uniform(-noise, noise, nj)
        st[self._iv + 6:self._iv + self.nv] += rng.uniform(-noise, noise, nj)
        np.clip(hinge_q, self._jnt_lo[i], self._jnt_hi[i], out=hinge_q)
        # Stepping reads only this state, the controls and the warm start (mj_resetData's zero) from the
        # data, so setting them replaces clearing all of it.
        mujoco.mj_setState(m, d, st, _FULL)
        d.qacc_warmstart[:] = 0.0
        mujoco.mj_kinematics(m, d)  # geom poses for the foot test below; the next step recomputes everything
        self.start_z[i] = st[self._iq + 2]
        self.goal[i] = T.sample_goal(self.task, d.qpos[0:2].copy(), rng)
        self.dist[i] = float(np.linalg.norm(self.goal[i] - d.qpos[0:2]))
        # The rest pose puts the feet exactly on the floor (distance 0, lifted or sunk a fraction of a
        # mm by the reset noise), where MuJoCo makes no contact and the contact sensors read 0:
        # a foot within 5 mm of the floor stands on it.
        self.feet[i] = [mujoco.mj_geomDistance(m, d, g, self._floor_geom, 1e-2, None) <= 5e-3
                        for g in self._foot_geoms]
        self.steps[i] = 0
        return self.observe(slice(i, i + 1))[0]

    def observe(self, envs: slice = slice(None)) -> np.ndarray:
        """Observations (n, OBS_SIZE) of the envs in ``envs`` (default all N), a fresh array."""
        st = self.state[envs]
        return T.observe(st[:, self._iq:self._iv], st[:, self._iv:self._iv + self.nv], self.feet[envs], self.goal[envs])

    def _advance(self, ctrl: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Step every env frame_skip physics steps from self.state under ctrl (N, nu).

        Returns the new states (N, nstate) and the sensor values of the last physics step
        (N, nsensordata).  Env i always steps on its own MjData (its solver warm start carries
        over from step to step, as in a plain MuJoCo loop); with nthread > 1 the envs are split
        over that many threads (the calling one included), which MuJoCo runs without the GIL.
        The split never changes a result: each env's arithmetic is the same on any thread.
        """
        self._ctrl[:] = ctrl[:, None, :]  # the same control on each of the frame_skip physics steps
        if self._workers is None:
            self._step_envs(range(self.n))
        else:
            # Dynamic split: every thread takes the next env from one shared iterator (next() is atomic
            # under the GIL), heaviest bodies first, so a slow body does not leave a thread idle.
            # Static halves measured 31 k physics steps/s here, this 38 k (one thread: 18.6 k).
            shared = iter(self._order)
            futures = [self._workers.submit(self._step_envs, shared) for _ in range(self.nthread - 1)]
            self._step_envs(shared)
            for f in futures:
                f.result()
        return self._traj[:, -1], self._trajsens[:, -1]  # views: valid until the next call

    def _step_envs(self, envs) -> None:
        # Same arithmetic as mj_setState(state[i]); ctrl = ctrl[i]; frame_skip x mj_step; mj_getState,
        # done by rollout in C on env i's own MjData, its warm start carried in.  On a divergence
        # rollout stops and repeats MuJoCo's reset state, whose clock (0) marks the step unstable.
        runner = getattr(self._local, "runner", None)
        if runner is None:
            runner = self._local.runner = _rollout.Rollout(nthread=0)
        warm, src, args, roll = self._warm, self._warm_src, self._args, runner.rollout
        for i in envs:
            warm[i] = src[i]  # a copy: rollout writes the data's warm start while reading this
            roll(*args[i])

    def step(self, action: np.ndarray) -> StepResult:
        """Advance all N envs one control step with actions (N, 33), clipped to [-1, 1] (NaN -> 0).

        Envs that end here are not reset: call ``reset_env`` for them.
        """
        a = np.asarray(action, dtype=np.float64).reshape(self.n, self.nu)
        a = np.clip(a, -1.0, 1.0)  # +-inf -> +-1
        if np.isnan(a.sum()):  # one reduction instead of an elementwise test
            a = np.where(np.isnan(a), 0.0, a)
        t_min = self.state[:, 0] + 0.5 * self.task.frame_skip * self._dt
        new, sens = self._advance(a)
        # MuJoCo resets a diverged simulation itself (time goes back to 0); catch that, NaNs
        # (NaN fails every comparison) and runaway speeds.
        unstable = ~(np.abs(new[:, self._iv:self._iv + self.nv]).max(axis=1) < _MAX_QVEL) | ~(new[:, 0] >= t_min)
        if unstable.any():
            new = np.where(unstable[:, None], self.state, new)  # hold the last good state for the final obs
            sens = np.where(unstable[:, None], 0.0, sens)
            unstable |= ~np.isfinite(new).all(axis=1)
            new = np.nan_to_num(new)
        self.state[:] = new
        self.feet[:] = sens[:, self._feet_adr] > 0
        fell = (sens[:, self._fall_adr] > 0).any(axis=1)
        if self.task.max_tilt_deg < 180.0:
            fell |= T.tilted(new[:, self._iq + 3:self._iq + 7], self.task.max_tilt_deg)
        if self.task.min_height_frac > 0.0:
            fell |= new[:, self._iq + 2] < self.task.min_height_frac * self.start_z
        prev = self.dist.copy()
        self.dist[:] = T.goal_distance(new[:, self._iq:self._iv], self.goal)
        terms, reached, fell = T.reward_terms(self.task, prev, self.dist, a, fell, unstable)
        reward = terms["progress"] + terms["goal"] + terms["torque"] + terms["fall"]
        self.steps += 1
        terminated = reached | fell
        truncated = ((self.steps >= self.task.max_episode_steps) | unstable) & ~terminated
        return StepResult(self.observe(), reward, terminated, truncated, terms, reached, fell, unstable)

    # ------------------------------------------------------------------ views
    def data(self, i: int) -> mujoco.MjData:
        """MjData of env i at its current state (forward kinematics done, goal marker placed), for rendering."""
        m, d = self.models[i], self._datas[i]
        mujoco.mj_setState(m, d, self.state[i], _FULL)
        # The marker goes in before mj_forward, which computes the poses a renderer draws.  (The mocap
        # position is not part of the physics state, and rollout resets it on every call.)
        mid = m.body_mocapid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, GOAL_BODY)]
        d.mocap_pos[mid, 0:2] = self.goal[i]
        m.geom_size[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, GOAL_DISC), 0] = self.task.goal_radius
        mujoco.mj_forward(m, d)
        return d

    def close(self) -> None:
        if self._workers is not None:
            self._workers.shutdown()
            self._workers = None
