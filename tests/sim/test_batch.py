"""GoalReachBatch: its stepping is exactly a plain MuJoCo loop, whatever the thread count."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitforge.body.builder import BodyConfig
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.task import seed_goal
from gaitforge.task.common import EnvArrays, StepOut
from gaitforge.task.seed_goal import SeedGoalConfig
from gaitforge.body.plan import get_plan

QUADRUPED = get_plan("quadruped")

GENOMES = [Genome.default()] + [sample_mutated_default(np.random.default_rng(s)) for s in range(4)]
FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


@pytest.mark.parametrize("nthread", [0, 2])
def test_batched_steps_are_bitwise_a_plain_mj_step_loop(nthread):
    """Each env's states, sensors and solver warm starts equal those of a plain
    ``mj_setState; ctrl; frame_skip x mj_step`` loop on a fresh MjData of the same model,
    over 60 control steps of strong random actions (T = 500) with episodes restarted."""
    task = SeedGoalConfig(max_episode_steps=1000)
    batch = GoalReachBatch(GENOMES, BodyConfig(torque_multiplier=500.0), task, nthread=nthread, seed=3)
    for i in range(batch.n):
        batch.reset_env(i)
    refs = [mujoco.MjData(m) for m in batch.models]
    for d, m, s in zip(refs, batch.models, batch.state):
        mujoco.mj_setState(m, d, s, FULL)
    rng = np.random.default_rng(0)
    moved = 0.0
    for k in range(60):
        a = rng.uniform(-1, 1, (batch.n, batch.nu))
        before = batch.state.copy()
        res = batch.step(a)
        for i, (m, d) in enumerate(zip(batch.models, refs)):
            mujoco.mj_setState(m, d, before[i], FULL)
            d.ctrl[:] = a[i]
            for _ in range(task.frame_skip):
                mujoco.mj_step(m, d)
            ref = np.zeros(batch.nstate)
            mujoco.mj_getState(m, d, ref, FULL)
            assert np.array_equal(batch.state[i], ref), (k, i)
            assert np.array_equal(batch._sens[i], d.sensordata), (k, i)
            assert np.array_equal(batch._warm[i], d.qacc_warmstart), (k, i)
        moved += float(np.abs(batch.state - before).sum())
        assert not res.unstable.any()
        if k == 30:  # restart two episodes mid-way: the reference follows from the new states
            for i in (1, 3):
                batch.reset_env(i)
                mujoco.mj_setState(batch.models[i], refs[i], batch.state[i], FULL)
                mujoco.mj_forward(batch.models[i], refs[i])
    assert moved > 1.0  # the bodies really moved
    batch.close()


def test_reset_observation_is_the_batch_observation_of_that_env():
    batch = GoalReachBatch(GENOMES, task=SeedGoalConfig(), nthread=0, seed=5)
    for i in range(batch.n):
        batch.reset_env(i)
    batch.step(np.zeros((batch.n, batch.nu)))
    o2 = batch.reset_env(2)
    assert o2.shape == (seed_goal.observation_size(QUADRUPED),) and o2.dtype == np.float32
    assert np.array_equal(o2, batch.observe()[2])


def test_render_data_draws_the_goal_marker_at_the_goal_after_steps():
    """data(i) is what renderers draw: the goal disc's pose must be the goal's, step after step."""
    from gaitforge.world.arena import GOAL_DISC

    task = SeedGoalConfig(goal_distance=30.0, max_goal_angle=30.0, goal_radius=4.0)
    batch = GoalReachBatch(GENOMES[:2], task=task, nthread=0, seed=1)
    for i in range(batch.n):
        batch.reset_env(i)
    disc = mujoco.mj_name2id(batch.models[0], mujoco.mjtObj.mjOBJ_GEOM, GOAL_DISC)
    for _ in range(3):
        batch.step(np.zeros((batch.n, batch.nu)))
        for i in range(batch.n):
            d = batch.data(i)
            assert np.allclose(d.geom_xpos[disc, 0:2], batch.goal[i]), (i, d.geom_xpos[disc], batch.goal[i])
            assert np.linalg.norm(batch.goal[i] - d.qpos[0:2]) > 25.0  # 30 m away, not the model's default
            assert batch.models[i].geom_size[disc, 0] == 4.0


def _pitched_state(batch: GoalReachBatch, deg: float) -> None:
    """Env 0 lifted 3 m (nothing touches the floor) and pitched deg about its y axis, at rest."""
    st = batch.state[0]
    h = np.radians(deg) / 2
    st[batch._iq + 2] = 3.0
    st[batch._iq + 3:batch._iq + 7] = [np.cos(h), 0.0, np.sin(h), 0.0]
    st[batch._iv:batch._iv + batch.nv] = 0.0


@pytest.mark.parametrize("max_tilt, pitch, falls", [(180.0, 100.0, False), (60.0, 70.0, True), (60.0, 45.0, False)])
def test_a_torso_tilted_past_max_tilt_is_a_fall(max_tilt, pitch, falls):
    """Off by default (180: only head or torso contact is a fall); below 180 a torso tilted past it has fallen,
    with the fall penalty and the episode's end, even in mid-air."""
    task = SeedGoalConfig(max_tilt_deg=max_tilt)
    batch = GoalReachBatch([Genome.default()], task=task, nthread=0, seed=0)
    batch.reset_env(0)
    _pitched_state(batch, pitch)
    res = batch.step(np.zeros((1, batch.nu)))
    assert bool(res.fell[0]) is falls and bool(res.terminated[0]) is falls
    assert res.terms["fall"][0] == (-task.fall_penalty if falls else 0.0)
    batch.close()


def _outcome(qpos, task, sens=None, action=None, unstable=None, dist=None, goal=None):
    """seed_goal.step_outcome on synthetic inputs (no physics): N envs of the default topology."""
    n, nu = len(qpos), QUADRUPED.action_size
    action = np.zeros((n, nu)) if action is None else action
    dist = np.full(n, 20.0) if dist is None else dist
    env = EnvArrays(qpos, np.zeros((n, qpos.shape[1] - 1)), qpos[:, :2].copy(), np.zeros((n, 6)) if sens is None else sens,
                    np.arange(4), np.array([4, 5]), np.full((n, 2), 100.0) if goal is None else goal, dist, action,
                    np.square(action).sum(axis=1), np.zeros(n, bool) if unstable is None else unstable,
                    np.zeros(n, np.int64), np.ones(n), np.zeros(n), np.zeros((n, nu)), np.zeros((n, 0)), np.zeros((n, 4)))
    obs, values = np.zeros((n, seed_goal.observation_size(QUADRUPED)), np.float32), np.zeros((n, 5))
    flags = np.zeros((n, 4), bool)
    seed_goal.step_outcome(env, seed_goal.TASK.params(task, 0.04, nu), StepOut(obs, values, flags))
    return dict(feet=env.feet, obs=obs, reward=values[:, 0], terms=values[:, 1:], flags=flags), dist


def test_tilt_is_the_angle_between_up_axes():
    angles = np.array([0.0, 30.0, 59.0, 61.0, 120.0, 180.0])
    axis = np.array([0.6, 0.8, 0.0])  # any horizontal axis
    h = np.radians(angles)[:, None] / 2
    qpos = np.zeros((len(angles), 7 + QUADRUPED.n_joints))
    qpos[:, 2] = 1.0
    qpos[:, 3:7] = np.hstack([np.cos(h), np.sin(h) * axis])
    out, _ = _outcome(qpos, SeedGoalConfig(max_tilt_deg=60.0))
    assert out["flags"][:, 1].tolist() == [False, False, False, True, True, True]
    # the observation's up vector (indices 15-17) is the rotated z axis: its z is cos(angle)
    np.testing.assert_allclose(out["obs"][:, 17], np.cos(np.radians(angles)), atol=1e-6)
    out, _ = _outcome(qpos, SeedGoalConfig())  # 180: tilt never ends an episode
    assert not out["flags"][:, 1].any()


def test_step_outcome_terms_flags_and_distance():
    """Progress, arrival bonus, torque cost and the fall penalty as the task module's docstring states them."""
    task = SeedGoalConfig(goal_radius=6.0, max_episode_steps=3)
    qpos = np.zeros((4, 7 + QUADRUPED.n_joints))
    qpos[:, 3] = 1.0
    qpos[:, 0] = [0.0, 95.0, 95.0, 50.0]  # goal at (100, 100): distances sqrt(100^2 + 100^2), then within 6 m
    qpos[:, 1] = [0.0, 99.0, 99.0, 50.0]
    goal = np.full((4, 2), 100.0)
    sens = np.zeros((4, 6))
    sens[2, 4] = 1.0  # env 2's torso touches the floor as it arrives: a fall, no bonus
    sens[0, 0] = sens[0, 3] = 1.0  # env 0's FL and BR feet on the floor
    action = np.zeros((4, QUADRUPED.action_size))
    action[0, :3] = [1.0, -1.0, 0.5]
    action[3] = 0.5
    unstable = np.array([False, False, False, True])
    out, dist = _outcome(qpos, task, sens, action, unstable, dist=np.full(4, 150.0), goal=goal)
    d0 = np.hypot(100.0, 100.0)
    np.testing.assert_allclose(dist, [d0, np.hypot(5, 1), np.hypot(5, 1), np.hypot(50, 50)])
    reached, fell, terminated, truncated = out["flags"].T
    assert reached.tolist() == [False, True, False, False] and fell.tolist() == [False, False, True, False]
    assert terminated.tolist() == [False, True, True, False] and truncated.tolist() == [False, False, False, True]
    np.testing.assert_allclose(out["terms"][:, 0], [25 * (150 - d0), 25 * (150 - np.hypot(5, 1)),
                                                    25 * (150 - np.hypot(5, 1)), 0.0])
    assert out["terms"][:, 1].tolist() == [0.0, 100.0, 0.0, 0.0]
    assert out["terms"][:, 3].tolist() == [0.0, 0.0, -100.0, 0.0]
    assert out["terms"][3, 2] == 0.0  # unstable: earns nothing
    assert out["terms"][0, 2] == pytest.approx(-task.torque_cost * 2.25 / QUADRUPED.action_size)  # -cost x mean(a^2)
    np.testing.assert_allclose(out["reward"], out["terms"].sum(axis=1))
    assert out["feet"][0].tolist() == [1.0, 0.0, 0.0, 1.0]
    np.testing.assert_allclose(out["obs"][:, 21], dist.astype(np.float32))
    np.testing.assert_allclose(out["obs"][0, 18:20], [np.sqrt(0.5)] * 2, rtol=1e-6)


def test_max_tilt_deg_is_validated():
    with pytest.raises(ValueError, match="max_tilt_deg"):
        SeedGoalConfig(max_tilt_deg=0.0)
    with pytest.raises(ValueError, match="max_tilt_deg"):
        SeedGoalConfig(max_tilt_deg=181.0)


@pytest.mark.parametrize("frac, drop, falls", [(0.0, 0.8, False), (0.4, 0.7, True), (0.4, 0.5, False)])
def test_a_torso_below_min_height_frac_of_its_start_height_is_a_fall(frac, drop, falls):
    """Off at 0; above 0, a torso lower than frac x its height at reset has fallen, upright on its feet.
    (The body stands still; its recorded start height is raised so that it stands `drop` below it.)"""
    task = SeedGoalConfig(min_height_frac=frac)
    batch = GoalReachBatch([Genome.default()], task=task, nthread=0, seed=0)
    batch.reset_env(0)
    z0 = batch.start_z[0]
    assert z0 == batch.state[0, batch._iq + 2] > 0
    batch.start_z[0] = z0 / (1.0 - drop)
    res = batch.step(np.zeros((1, batch.nu)))
    assert abs(batch.state[0, batch._iq + 2] - z0) < 0.02 * z0  # it did stand still
    assert bool(res.fell[0]) is falls
    batch.close()


def _walk_batch(genomes, seed=0):
    from gaitforge.run.config import resolve

    cfg = resolve("default")
    return GoalReachBatch(genomes, cfg.body_config(), cfg.task_config(0), nthread=0, seed=seed)


def test_reshape_carries_the_state_over_and_the_torso_moves_on_without_a_jump():
    """A body that grows its legs by 30 % over 50 control steps, reshaped after every step: the pose, velocities,
    goal and step count are those before each change; the torso's height and velocity change per step no more
    than a body of fixed shape's do, up to a few mm and cm/s; and the observed genome is the current one."""
    from gaitforge.analysis.gait import morph_genome
    from gaitforge.task import walk

    a = Genome.default()
    big = np.ones((8, 3))
    for sec in ("front_upper_leg", "front_lower_leg", "back_upper_leg", "back_lower_leg"):
        big[QUADRUPED.section_index[sec], 1] = 1.3
    b = Genome(big)
    still, morph = _walk_batch([a]), _walk_batch([a])
    for sim in (still, morph):
        sim.reset_env(0)
    zero = np.zeros((1, morph.nu))
    jumps = {"still": [], "morph": []}
    for k in range(1, 51):
        for name, sim in (("still", still), ("morph", morph)):
            before = sim.state[0].copy()
            sim.step(zero)
            after = sim.state[0]
            jumps[name].append((abs(after[3] - before[3]), np.abs(after[1 + morph.nq:4 + morph.nq] -
                                                                  before[1 + morph.nq:4 + morph.nq]).max()))
        st, goal, steps = morph.state[0].copy(), morph.goal[0].copy(), int(morph.steps[0])
        g = morph_genome(a, b, k / 50)
        morph.reshape([g])
        np.testing.assert_array_equal(morph.state[0], st)
        np.testing.assert_array_equal(morph.goal[0], goal)
        assert int(morph.steps[0]) == steps
        np.testing.assert_allclose(morph.observe()[0][walk.observation_structure(QUADRUPED)["genome"]],
                                   walk.genome_features(g).astype(np.float32))
    s, m = np.array(jumps["still"]), np.array(jumps["morph"])
    assert m[:, 0].max() <= s[:, 0].max() + 0.005  # m per control step
    assert m[:, 1].max() <= s[:, 1].max() + 0.1  # m/s per control step
    assert morph.models[0].geom_size[:, 1].sum() > still.models[0].geom_size[:, 1].sum()  # it did grow


def test_set_goal_moves_the_goal_mid_episode_and_restarts_the_step_count():
    sim = _walk_batch([Genome.default()])
    sim.reset_env(0)
    for _ in range(5):
        sim.step(np.zeros((1, sim.nu)))
    st = sim.state[0].copy()
    obs = sim.set_goal(0, np.array([-4.0, 3.0]))
    assert int(sim.steps[0]) == 0 and sim.goal_distance(0) == pytest.approx(np.hypot(-4 - st[1], 3 - st[2]))
    np.testing.assert_array_equal(sim.state[0], st)
    np.testing.assert_allclose(obs, sim.observe()[0])


def _walk_batches(history: int):
    from gaitforge.run.config import RunConfig
    cfgs = [RunConfig.from_dict({"task": {"kind": "walk", "history": h}}) for h in (0, history)]
    return [GoalReachBatch(GENOMES[:3], c.body_config(), c.task_config(0), seed=3) for c in cfgs]


def test_the_history_repeats_the_body_columns_of_the_previous_steps_and_changes_nothing_else():
    """task.history 3: the plain observation, then each of the 3 previous steps' body columns (the latest first,
    the reset's own at an episode's start); the physics and the plain columns are bit for bit the plain batch's."""
    from gaitforge.task.walk import history_columns, observation_size
    plain, hist = _walk_batches(3)
    base, cols = observation_size(QUADRUPED), history_columns(QUADRUPED)
    assert len(cols) == 113 and hist.obs_size == base + 3 * 113 and plain.obs_size == base
    assert not set(cols.tolist()) & {10, 11, 12} and max(cols) < 116  # neither the goal nor the genome
    frames = [np.stack([plain.reset_env(i) for i in range(plain.n)])]
    first = np.stack([hist.reset_env(i) for i in range(hist.n)])
    np.testing.assert_array_equal(first[:, :base], frames[0])
    for k in range(3):
        np.testing.assert_array_equal(first[:, base + 113 * k:base + 113 * (k + 1)], frames[0][:, cols])
    rng = np.random.default_rng(0)
    for t in range(12):
        a = rng.uniform(-1, 1, (plain.n, plain.nu))
        p, h = plain.step(a), hist.step(a)
        np.testing.assert_array_equal(h.obs[:, :base], p.obs)
        np.testing.assert_array_equal(h.values, p.values)
        for k in range(3):  # k + 1 steps back, no further than the reset
            np.testing.assert_array_equal(h.obs[:, base + 113 * k:base + 113 * (k + 1)],
                                          frames[max(0, len(frames) - 1 - k)][:, cols])
        frames.append(p.obs)
        np.testing.assert_array_equal(hist.observe(), h.obs)  # observing again does not move the history
    again = hist.reset_env(1)  # a new episode forgets the old one
    for k in range(3):
        np.testing.assert_array_equal(again[base + 113 * k:base + 113 * (k + 1)], again[cols])
    assert not np.array_equal(again[base:base + 113], h.obs[1, base:base + 113])


def test_a_reshaped_body_keeps_its_history():
    _, hist = _walk_batches(2)
    for i in range(hist.n):
        hist.reset_env(i)
    for _ in range(5):
        before = hist.step(np.full((hist.n, hist.nu), 0.3)).obs
    hist.reshape([sample_mutated_default(np.random.default_rng(s + 10)) for s in range(hist.n)])
    at = hist.obs_size - 2 * 113
    np.testing.assert_array_equal(hist.observe()[:, at:], before[:, at:])
