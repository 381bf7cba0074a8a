"""N bodies (same topology, any proportions) stepped as one batch, with the task around them.

``GoalReachBatch`` is the one runtime behind both the single Gymnasium env (N = 1,
stepped in the calling thread) and the population's SB3 VecEnv (N = P, over ``nthread``
threads).  One ``step`` call advances every body ``frame_skip`` physics steps.

The physics is MuJoCo's own batch (``mujoco.batch.Batch``): one call steps all N
simulations on its C++ thread pool (the caller's thread included, no GIL, no Python per
env), each on its own model (``set_models``), from its own ``mjSTATE_INTEGRATION`` row:
time, qpos, qvel, solver warm start, controls.  Results are bit-identical to a plain
``mj_step`` loop on one MjData per body, at any thread count (tested); faster than the
Python thread pool it replaced (docs/DECISIONS.md).  The batch keeps one MjData per body
(``persistent=True``), so no simulation ever runs on a data another one left behind.
``state`` is a view of the rows' ``mjSTATE_FULLPHYSICS`` part (time, qpos, qvel), so
writing it is what the next step starts from.
Observations come from the physics state (exact, end of the control step) and from
contact sensors, which MuJoCo evaluates at the start of the last physics step, 10 ms earlier.

It is the MuJoCo implementation of ``sim.base.Backend``; callers use only that interface.  The task (``task.kinds``)
turns the physics into observations, rewards and episode ends with its own kernels on ``task.common.EnvArrays``.
The body plan (feet, fall parts, sizes) comes from the genomes: every body of a batch shares one plan.
"""

from __future__ import annotations

import copy
import math
from typing import NamedTuple

import mujoco
import numpy as np
from mujoco.batch import Batch, SimulationError
from numba import njit

from ..body.builder import BodyConfig, geom_name
from ..body.genome import Genome
from ..task.base import TaskConfig
from ..task.common import EnvArrays, StepOut, sample_goal
from ..task.kinds import DEFAULT, get_task, task_of
from ..task.walk import scan_heights
from ..world.arena import FLOOR, GOAL_BODY, GOAL_DISC, WALL_MARGIN, ArenaConfig, enclosing
from ..world.base import FOOT_TOL, World, foot_clearance
from ..world.scene import FLAT, build_model
from .base import Backend, StepResult
from .push import PushConfig, push

#: A foot sunk deeper than this (m) into the ground at reset lifts the body out (legs that hang straight never
#: sink: their hinge noise raises the feet; a horizontal foot at the end of a chain of noisy hinges can).
SINK_TOL = 1e-3

_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
_MAX_QVEL = 1e3  # rad/s or m/s: beyond this the simulation has blown up
_CLOCK0 = 1.0  # s, physics time at the start of an episode


@njit(cache=True)
def _prepare_step(action, ctrl, state, before) -> None:
    """ctrl (N, nu) float64 = action clipped to [-1, 1] (+-inf -> +-1), NaN -> 0; before[:] = state."""
    for i in range(action.shape[0]):
        for k in range(action.shape[1]):
            x = np.float64(action[i, k])
            ctrl[i, k] = 0.0 if x != x else min(max(x, -1.0), 1.0)
    before[:] = state


@njit(cache=True)
def _set_pair(ctrl, i: int, k: int, x: float, tone: float) -> None:
    """Env i's muscle pair of action k driven by x in [-1, 1], agonist then antagonist: tone + (1 - tone)
    (max(x, 0), max(-x, 0)) (``body.builder.muscle_controls``)."""
    rest = 1.0 - tone
    ctrl[i, 2 * k] = tone + rest * (x if x > 0.0 else 0.0)
    ctrl[i, 2 * k + 1] = tone + rest * (-x if x < 0.0 else 0.0)


@njit(cache=True)
def _prepare_muscle_step(action, clipped, ctrl, state, before, tone) -> None:
    """``_prepare_step`` for muscle bodies: clipped (N, nu) = the action clipped as there, and ctrl (N, 2 nu) = per
    action its hinge's muscle pair, driven by that clipped action (``_set_pair``)."""
    _prepare_step(action, clipped, state, before)
    for i in range(clipped.shape[0]):
        for k in range(clipped.shape[1]):
            _set_pair(ctrl, i, k, clipped[i, k], tone)


class Reflex(NamedTuple):
    """A muscle body's stretch reflex, as its compiled step reads it (``body.builder.reflex_drive``)."""

    qpos: np.ndarray  #: (nu,) int64: each action's hinge angle, a column of the physics state
    qvel: np.ndarray  #: (nu,) int64: its angular velocity's column
    limit: np.ndarray  #: (N, nu) rad: its upper limit in each env's model (the target is action * limit)
    kp: float  #: drive per rad of error
    kv: float  #: drive per rad/s


@njit(cache=True)
def _prepare_reflex_step(action, clipped, ctrl, state, before, tone, reflex) -> None:
    """``_prepare_muscle_step`` for a stretch reflex: each pair takes the drive clip(kp (a limit - angle) - kv
    velocity, -1, 1) of its hinge in place of the clipped action a (``body.builder.reflex_drive``)."""
    _prepare_step(action, clipped, state, before)
    kp, kv = reflex.kp, reflex.kv
    for i in range(clipped.shape[0]):
        for k in range(clipped.shape[1]):
            u = kp * (clipped[i, k] * reflex.limit[i, k] - state[i, reflex.qpos[k]]) - kv * state[i, reflex.qvel[k]]
            _set_pair(ctrl, i, k, min(max(u, -1.0), 1.0), tone)


@njit(cache=True)
def _check_unstable(state, before, iv: int, nv: int, min_dt: float, failed, unstable) -> bool:
    """Flag (unstable, (N,) out) and repair envs whose step went wrong; True if any did.

    Wrong: MuJoCo raised an error (``failed``), a velocity is NaN or beyond _MAX_QVEL, or the
    clock advanced less than ``min_dt`` (MuJoCo resets a diverged simulation itself, clock
    to 0).  Such an env gets its state from before the step back (the last good state, for
    the final observation); any env whose state is not finite is flagged and its NaNs set to
    0 and infinities to +-max float, as np.nan_to_num does.
    """
    big = np.finfo(np.float64).max
    anyu = False
    for i in range(state.shape[0]):
        bad = failed[i] or not (state[i, 0] >= before[i, 0] + min_dt)
        if not bad:
            for k in range(iv, iv + nv):
                if not (abs(state[i, k]) < _MAX_QVEL):
                    bad = True
                    break
        if bad:
            state[i, :] = before[i, :]
        for k in range(state.shape[1]):
            x = state[i, k]
            if not math.isfinite(x):
                bad = True
                state[i, k] = 0.0 if x != x else (big if x > 0 else -big)
        unstable[i] = bad
        anyu = anyu or bad
    return anyu


class GoalReachBatch(Backend):
    """N goal-reaching episodes, one body each, stepped together (the MuJoCo ``Backend``).

    Args:
        genomes: N valid genomes of one body plan (built into N models).
        body: how genomes become models (actuation, T); 'muscle' bodies have two controls per action.
        task: the task's config (its kind's ``Config``; None: the default task's defaults), shared by all N:
            the lesson, reward weights and limits.
        nthread: physics threads, the calling one included; 0 or 1 steps in the calling thread only.
        seed: base seed; env i draws its resets from its own generator (seed, i).
        textures: build the models with the arena's textures (for drawing); False builds faster,
            with the same physics.
        world: the world the bodies are in (``world.kinds``; None: flat).  Its hooks run at each reset
            (new terrain, the body set on it) and after each step (the terrain height under each torso).
        arena: the arena's size and physics (None: ``enclosing`` the task's goal distance, so that no goal lies
            behind a wall); a later task or goal beyond its walls is refused.
    """

    def __init__(self, genomes: list[Genome], body: BodyConfig = BodyConfig(),
                 task: TaskConfig | None = None,
                 nthread: int = 0, seed: int | None = None, textures: bool = True, world: World | None = None,
                 arena: ArenaConfig | None = None):
        self.body = body
        # Muscle bodies have two actuators (controls) per action: the step maps one to the other.
        self._muscle = body.actuation == "muscle"
        self._tone = float(body.muscle_tone)
        self._reflex = (float(body.muscle_reflex_kp), float(body.muscle_reflex_kv))  # drive per rad, per rad/s
        self.world = FLAT if world is None else world
        task = get_task(DEFAULT).Config() if task is None else task
        self.arena = enclosing(task.goal_distance) if arena is None else arena
        if not task_of(task).allows(self.world):
            raise ValueError(f"world {self.world.kind!r} cannot hold task {task.kind!r}")
        self.textures = textures
        self.task = task
        self.nthread = int(nthread)
        self._sim: Batch | None = None
        self._push: PushConfig | None = None  # random shoves of the torsos (training only): set_push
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
        plan = genomes[0].plan
        if any(g.plan is not plan for g in genomes):
            raise ValueError("all bodies in a batch must share one body plan")
        self.plan = plan
        self.genomes = list(genomes)
        if models is None:
            models = [old[g] if g in old else build_model(g, self.body, self.textures, self.arena, self.world)
                      for g in self.genomes]
        self.models = models = self._own_models(models)
        self.n = len(models)
        m0 = models[0]
        self.nq, self.nv, self.nu = m0.nq, m0.nv, m0.nu
        if self._muscle:  # the action is the plan's; the model has a muscle pair per action
            self.nu = plan.action_size
            if m0.nu != 2 * self.nu:
                raise ValueError(f"a muscle body needs 2 actuators per action, got {m0.nu} for {self.nu}")
        self._dt = float(m0.opt.timestep)
        self.task = self._task  # the walking task's parameters hold the control period
        # The height scan's copy of each model's terrain, one row per env, refreshed at each reset (which rewrites it).
        self._terrain = (np.stack([self.world.terrain_data(m) for m in models])
                         if self._scan_at is not None and self.world.terrain else None)
        self._iq = 1  # state layout: time, qpos, qvel, act, ...
        self._iv = 1 + self.nq
        # One scratch MjData serves every env's reset (the bodies share its layout); env i's for drawing, when asked.
        self._scratch = mujoco.MjData(m0)
        self._render: dict[int, mujoco.MjData] = {}
        self.nstate = mujoco.mj_stateSize(m0, _FULL)
        if self.nstate != 1 + self.nq + self.nv + m0.na:
            raise ValueError("bodies with delays or plugin state are not supported by the batch")
        if self._sim is None or self._sim.nsim != self.n:
            self._sim = Batch(m0, self.n, nthread=max(1, self.nthread), persistent=True)
        self._sim.set_models(models)
        # mjSTATE_INTEGRATION rows begin with the mjSTATE_FULLPHYSICS components (time, qpos, qvel, act).
        self.state = self._sim.state[:, :self.nstate]
        self._ctrl = self._sim.bind("ctrl")  # (N, model nu): the physics' controls
        # muscle bodies: the clipped action (N, nu), what the task sees (action cost, last action) in place of ctrl
        self._action = np.zeros((self.n, self.nu)) if self._muscle else None
        self._warm = self._sim.bind("qacc_warmstart")
        self._sens = self._sim.bind("sensordata")  # read-only, refreshed after every step call
        # What mj_resetData leaves in each env's physics state (clock at _CLOCK0, qpos0, zero velocities and
        # activations), and its hinge limits: a reset starts from a copy of this instead of clearing an MjData.
        self._rest = np.zeros((self.n, self.nstate))
        self._rest[:, 0] = _CLOCK0
        for i, m in enumerate(models):
            self._rest[i, self._iq:self._iv] = m.qpos0
        self._sim.state[:] = 0.0  # zero warm starts, controls, applied forces
        self.state[:] = self._rest  # a valid pose (unit quaternion) before the first reset
        self._before = np.empty_like(self.state)  # each step's starting state (the unstable check's fallback)
        self._action_sq = np.empty(self.n)
        self._jnt_lo = np.array([m.jnt_range[1:, 0] for m in models])
        self._jnt_hi = np.array([m.jnt_range[1:, 1] for m in models])
        self._reflex_arrays = self._reflex_of(models) if self._muscle and self._reflex[0] > 0 else None
        self.goal = np.zeros((self.n, 2))
        self.dist, self.start_dist = np.zeros(self.n), np.zeros(self.n)  # m to the goal: now, and when it was set
        self.feet = np.zeros((self.n, len(plan.feet)))
        self.steps = np.zeros(self.n, dtype=np.int64)
        self.unstable = np.zeros(self.n, dtype=bool)  # its last step diverged
        self.start_z = np.ones(self.n)  # m, each env's torso height over the terrain at its last reset
        self.ground = np.zeros(self.n)  # m, the terrain height under each torso (0 on the flat floor)
        self.last_action = np.zeros((self.n, self.nu))  # walk: the previous control, observed
        self.features = self._task_kind.genome_features(self.genomes)  # (N, k): what the task observes of each body
        # task.history: each env's frames (the history's columns) of its current step, then of the H steps before
        self._hist = (np.zeros((self.n, self._history.steps + 1, len(self._history.columns)), dtype=np.float32)
                      if self._history is not None else None)
        sid = [mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_SENSOR, f"{f}_floor") for f in plan.feet]
        self._feet_idx = np.array([m0.sensor_adr[i] for i in sid], dtype=np.int64)
        self._fall_idx = np.array([m0.sensor_adr[mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_SENSOR, f"{p}_floor")]
                                   for p in plan.fall_parts], dtype=np.int64)
        self._foot_geoms = [mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_GEOM, geom_name(f)) for f in plan.feet]
        self._floor_geom = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_GEOM, FLOOR)

    def _own_models(self, models: list[mujoco.MjModel]) -> list[mujoco.MjModel]:
        """The batch's models: one topology, and in a terrain world one model per env (each rewrites its terrain)."""
        m0 = models[0]
        for m in models:
            if (m.nq, m.nv, m.nu, m.nsensordata) != (m0.nq, m0.nv, m0.nu, m0.nsensordata):
                raise ValueError("all bodies in a batch must share one topology")
        models = list(models)
        if self.world.terrain:
            for k in range(1, len(models)):
                if any(models[k] is m for m in models[:k]):
                    models[k] = copy.copy(models[k])
        return models

    def _reflex_of(self, models) -> Reflex:
        """The stretch reflex of these models: each action's hinge is its agonist's joint."""
        joints = models[0].actuator_trnid[0::2, 0]
        return Reflex((self._iq + models[0].jnt_qposadr[joints]).astype(np.int64),
                      (self._iv + models[0].jnt_dofadr[joints]).astype(np.int64),
                      np.array([m.jnt_range[joints, 1] for m in models]), *self._reflex)

    @property
    def task(self) -> TaskConfig:
        return self._task

    @task.setter
    def task(self, task: TaskConfig) -> None:
        self._task = task
        self._task_kind = kind = task_of(task)
        plan = getattr(self, "plan", None)  # None until set_bodies: it sets the task again
        self._scan_at = self._history = None
        if plan is not None:
            self.obs_size = kind.observation_size(plan, task)
            self._scan_at = kind.scan_at(plan, task)  # the height scan's first column
            self._history = kind.history(plan, task)  # where the observation repeats earlier steps, or None
            # What the kernels take from the task, once per task (the control period needs the model's timestep).
            self._params = kind.params(task, task.frame_skip * self._dt, self.nu)
        self.reward_terms = kind.reward_terms()
        self._plugin_weights = kind.plugin_weights(task)

    def set_task(self, task: TaskConfig) -> None:
        """Change the lesson: goals move at each env's next reset; reward weights, radius and time
        limit apply from the next step (the trainer changes it only between rounds, before resets).
        frame_skip must not change."""
        if task.frame_skip != self.task.frame_skip:
            raise ValueError("frame_skip cannot change on a live batch")
        if type(task) is not type(self.task):
            raise ValueError("the task's kind cannot change on a live batch")
        if self._task_kind.observation_size(self.plan, task) != self.obs_size:
            raise ValueError("the observation's size cannot change on a live batch (e.g. the height scan)")
        if task.goal_distance + WALL_MARGIN > self.arena.half_size:
            raise ValueError(f"goals {task.goal_distance:g} m away lie behind the arena's walls at "
                             f"{self.arena.half_size:g} m: build the batch with arena=enclosing(the farthest goal)")
        self.task = task

    def set_push(self, push: PushConfig | None) -> None:
        self._push = push if push is not None and push.on else None

    # ------------------------------------------------------------------ episodes
    def reset_env(self, i: int) -> np.ndarray:
        """Start a new episode for env i; returns its observation (obs_size,)."""
        m, d, rng = self.models[i], self._scratch, self._rng(i)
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
        # Stepping reads only env i's batch row (this state, the controls, the warm start), so writing the
        # state and mj_resetData's zero warm start replaces a reset; the scratch data gets the state for
        # the foot test below (geom poses; the next step recomputes everything).
        self._warm[i] = 0.0
        mujoco.mj_setState(m, d, st, _FULL)
        mujoco.mj_kinematics(m, d)
        self.start_z[i] = st[self._iq + 2]
        self.goal[i] = sample_goal(self.task, d.qpos[0:2].copy(), rng)
        self.dist[i] = self.start_dist[i] = float(np.linalg.norm(self.goal[i] - d.qpos[0:2]))
        # The rest pose puts the feet exactly on the floor (distance 0, lifted or sunk a fraction of a
        # mm by the reset noise), where MuJoCo makes no contact and the contact sensors read 0:
        # a foot within 5 mm of the floor stands on it.
        if self.world.terrain:
            self._set_on_terrain(i, rng)
        clear = self._foot_clearance(i)
        deepest = min(clear)
        if deepest < -SINK_TOL:  # noise on a chain of hinges tipped a long foot into the ground: lift the body
            st[self._iq + 2] -= deepest
            self.start_z[i] -= deepest
            mujoco.mj_setState(m, d, st, _FULL)
            mujoco.mj_kinematics(m, d)
            clear = self._foot_clearance(i)
        self.feet[i] = [c <= FOOT_TOL for c in clear]
        self.steps[i] = 0
        self.last_action[i] = 0.0
        obs = self.observe(slice(i, i + 1))
        if self._hist is not None:  # a new episode has no past: every step back reads as its first
            self._hist[i] = self._frame(obs)[0]
            self._write_history(self._hist[i:i + 1], obs)
        return obs[0]

    def set_goal(self, i: int, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64)
        if float(np.abs(xy).max()) + WALL_MARGIN > self.arena.half_size:
            raise ValueError(f"a goal at {xy.tolist()} lies behind the arena's walls at {self.arena.half_size:g} m")
        self.goal[i] = xy
        self.dist[i] = self.start_dist[i] = float(np.linalg.norm(self.goal[i] - self.state[i, self._iq:self._iq + 2]))
        self.steps[i] = 0
        return self.observe(slice(i, i + 1))[0]

    def reshape(self, genomes: list[Genome]) -> None:
        """The new bodies' models in place of the old, with each env's physics state copied over: the hinge angles
        and the free joint's pose and velocities are the same numbers of the same joints.  Each env's reference height
        (start_z) scales with its rest height, so the observed and judged height stays a share of the body's own."""
        if len(genomes) != self.n:
            raise ValueError(f"expected {self.n} genomes, got {len(genomes)}")
        keep = {k: getattr(self, k).copy() for k in ("goal", "dist", "start_dist", "feet", "steps", "start_z",
                                                     "ground", "last_action")
                + (("_hist",) if self._hist is not None else ())}
        state, rest_z = self.state.copy(), self._rest[:, self._iq + 2].copy()
        self.set_bodies(genomes)
        for k, v in keep.items():
            getattr(self, k)[:] = v
        self.start_z *= self._rest[:, self._iq + 2] / rest_z
        self.state[:] = state

    def _set_on_terrain(self, i: int, rng: np.random.Generator) -> None:
        """Env i's episode terrain from its generator, and its body lifted by the terrain height under the torso
        (its feet then stand on the terrain as they stood on the flat floor); start_z stays the height over it."""
        m, d, st = self.models[i], self._scratch, self.state[i]
        self.world.new_episode(m, rng, st[self._iq:self._iq + 2].copy(), self.goal[i], self.task.relief,
                               self.task.relief_spread)
        if self._terrain is not None:
            self._terrain[i] = self.world.terrain_data(m)
        self.ground[i] = self.world.height(m, st[self._iq], st[self._iq + 1])
        st[self._iq + 2] += self.ground[i]
        mujoco.mj_setState(m, d, st, _FULL)
        mujoco.mj_kinematics(m, d)

    def _foot_clearance(self, i: int) -> list[float]:
        """Each foot's distance (m) to the ground in the scratch data (env i's state); < 0: sunk into it."""
        m, d = self.models[i], self._scratch
        if self.world.terrain:
            return [foot_clearance(m, d, self.world, g) for g in self._foot_geoms]
        return [mujoco.mj_geomDistance(m, d, g, self._floor_geom, 1e-2, None) for g in self._foot_geoms]

    def _after_physics(self) -> None:
        """The terrain height under each torso, and the world's per-env changes for the next step."""
        for i, m in enumerate(self.models):
            self.ground[i] = self.world.height(m, self.state[i, self._iq], self.state[i, self._iq + 1])
        self.world.after_step(self.models, self.ground)

    def _env_arrays(self, envs: slice, ctrl: np.ndarray) -> EnvArrays:
        """The task kernels' view of the envs in ``envs``; ctrl (N, nu): the clipped action the task sees."""
        st = self.state[envs]
        return EnvArrays(st[:, self._iq:self._iv], st[:, self._iv:self._iv + self.nv],
                         self._before[envs, self._iq:self._iq + 2], self._sens[envs], self._feet_idx, self._fall_idx,
                         self.goal[envs], self.dist[envs], ctrl[envs], self._action_sq[envs], self.unstable[envs],
                         self.steps[envs], self.start_z[envs], self.ground[envs], self.last_action[envs],
                         self.features[envs], self.feet[envs])

    def observe(self, envs: slice = slice(None)) -> np.ndarray:
        """Observations (n, obs_size) of the envs in ``envs`` (default all N), a fresh array."""
        env = self._env_arrays(envs, self.last_action)
        out = np.empty((env.qpos.shape[0], self.obs_size), dtype=np.float32)
        self._task_kind.observe(env, self._params, out)
        if self._scan_at is not None:
            self._scan(envs, out)
        if self._hist is not None:
            self._write_history(self._hist[envs], out)
        return out

    def _frame(self, obs: np.ndarray) -> np.ndarray:
        """The history's columns of observations obs (n, obs_size): (n, frame size)."""
        return obs[:, self._history.columns]

    def _write_history(self, hist: np.ndarray, obs: np.ndarray) -> None:
        """The H steps before each env's current one (``hist`` rows, (n, H + 1, frame)) into obs's history."""
        obs[:, self._history.at:] = hist[:, 1:].reshape(len(obs), -1)

    def _scan(self, envs: slice, obs: np.ndarray) -> None:
        """The height scans of the envs in ``envs`` into obs (n, obs_size), after the kernel's columns."""
        scan_heights(self.world, None if self._terrain is None else self._terrain[envs],
                     self.state[envs, self._iq:self._iq + 7], self.ground[envs], obs[:, self._scan_at:])

    def _advance(self) -> np.ndarray:
        """Step every env frame_skip physics steps from self.state under the controls in self._ctrl, in one call.

        Returns the mask of envs MuJoCo raised an error in (those kept their state).
        """
        failed = np.zeros(self.n, dtype=bool)
        try:
            self._sim.step(nstep=self.task.frame_skip)
        except SimulationError as e:
            failed[e.ids] = True
        return failed

    def step(self, action: np.ndarray) -> StepResult:
        """Advance all N envs one control step with actions (N, nu), clipped to [-1, 1] (NaN -> 0); a muscle
        body's controls are each action's muscle pair, (max(a, 0), max(-a, 0)).

        Envs that end here are not reset: call ``reset_env`` for them.
        """
        n = self.n  # the same control on each of the frame_skip physics steps
        if self._push is not None:  # before the step's starting state is kept (the unstable check's fallback)
            push(self.state[:, self._iv:self._iv + 2], self.steps, self._push.every(self.control_dt),
                 self._push.speed, self._rng)
        if self._reflex_arrays is not None:  # a muscle body's reflex drives its pairs
            a = self._action
            _prepare_reflex_step(np.asarray(action).reshape(n, self.nu), a, self._ctrl, self.state, self._before,
                                 self._tone, self._reflex_arrays)
        elif self._muscle:  # a: the clipped action; the muscle pairs' controls go to self._ctrl
            a = self._action
            _prepare_muscle_step(np.asarray(action).reshape(n, self.nu), a, self._ctrl, self.state, self._before,
                                 self._tone)
        else:
            a = self._ctrl
            _prepare_step(np.asarray(action).reshape(n, self.nu), a, self.state, self._before)
        # The torque term's sum of squares, before the physics call (numpy's einsum: its sum order is its own).
        np.einsum("ij,ij->i", a, a, out=self._action_sq)
        failed = self._advance()
        if self.world.terrain:
            self._after_physics()
        obs = np.empty((n, self.obs_size), dtype=np.float32)
        values = np.empty((n, 1 + len(self.reward_terms)))
        flags = np.empty((n, 5), dtype=bool)
        sens = self._sens
        if _check_unstable(self.state, self._before, self._iv, self.nv, 0.5 * self.task.frame_skip * self._dt, failed,
                           self.unstable):
            sens = sens.copy()
            sens[self.unstable] = 0.0  # an unstable env's contacts are void
        flags[:, 4] = self.unstable
        env = self._env_arrays(slice(None), a)._replace(sens=sens)
        self._task_kind.outcome(env, self._params, StepOut(obs, values, flags[:, :4]))
        if self._scan_at is not None:
            self._scan(slice(None), obs)
        if self._hist is not None:  # this step's frame becomes the latest; the oldest drops out
            self._hist[:, 1:] = self._hist[:, :-1]
            self._hist[:, 0] = self._frame(obs)
            self._write_history(self._hist, obs)
        if self._plugin_weights.size:
            self._task_kind.add_plugin_terms(env, flags, self.control_dt, self._plugin_weights, values)
        return StepResult(obs, values, flags, self.reward_terms)

    # ------------------------------------------------------------------ views
    @property
    def control_dt(self) -> float:
        return self.task.frame_skip * self._dt

    def root_pose(self, i: int) -> np.ndarray:
        return self.state[i, self._iq:self._iq + 7].copy()

    def ground_height(self, i: int) -> float:
        return float(self.ground[i])

    def foot_contacts(self, i: int) -> np.ndarray:
        return self.feet[i].copy()

    def goal_position(self, i: int) -> np.ndarray:
        return self.goal[i].copy()

    def goal_distance(self, i: int) -> float:
        return float(self.dist[i])

    def goal_progress(self, i: int) -> float:
        return float(self.start_dist[i] - self.dist[i])

    def terrain_height(self, i: int, x: float, y: float) -> float:
        return float(self.world.height(self.models[i], x, y))

    def model(self, i: int) -> mujoco.MjModel:
        return self.models[i]

    def data(self, i: int) -> mujoco.MjData:
        """MjData of env i at its current state (forward kinematics done, goal marker placed), for rendering."""
        m = self.models[i]
        d = self._render.get(i)
        if d is None:
            d = self._render[i] = mujoco.MjData(m)
        mujoco.mj_setState(m, d, self.state[i], _FULL)
        # The marker goes in before mj_forward, which computes the poses a renderer draws.  (The mocap
        # position is not part of mjSTATE_FULLPHYSICS, which is all this scratch data is given.)
        mid = m.body_mocapid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, GOAL_BODY)]
        d.mocap_pos[mid, 0:2] = self.goal[i]
        if self.world.terrain:  # the goal stands on the terrain
            d.mocap_pos[mid, 2] = self.world.height(m, self.goal[i, 0], self.goal[i, 1])
        m.geom_size[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, GOAL_DISC), 0] = self.task.goal_radius
        mujoco.mj_forward(m, d)
        return d

    def close(self) -> None:
        """Free the physics batch and its threads (the batch cannot step afterwards)."""
        self._sim = None
