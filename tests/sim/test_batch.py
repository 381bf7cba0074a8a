"""GoalReachBatch: its stepping is exactly a plain MuJoCo loop, whatever the thread count."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitforge.body.builder import BodyConfig
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.task import goal_reach as T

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
    task = T.TaskConfig(max_episode_steps=1000)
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
            assert np.array_equal(batch._trajsens[i, -1], d.sensordata), (k, i)
            assert np.array_equal(batch._datas[i].qacc_warmstart, d.qacc_warmstart), (k, i)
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
    batch = GoalReachBatch(GENOMES, nthread=0, seed=5)
    for i in range(batch.n):
        batch.reset_env(i)
    batch.step(np.zeros((batch.n, batch.nu)))
    o2 = batch.reset_env(2)
    assert o2.shape == (T.OBS_SIZE,) and o2.dtype == np.float32
    assert np.array_equal(o2, batch.observe()[2])


def test_render_data_draws_the_goal_marker_at_the_goal_after_steps():
    """data(i) is what renderers draw: the goal disc's pose must be the goal's, step after step."""
    from gaitforge.world.arena import GOAL_DISC

    task = T.TaskConfig(goal_distance=30.0, max_goal_angle=30.0, goal_radius=4.0)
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
