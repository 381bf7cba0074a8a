"""``body.actuation: muscle``: an antagonist pair of pulling MuJoCo muscles per hinge, driven by the same actions."""

from __future__ import annotations

import dataclasses
import json
import re

import mujoco
import numpy as np
import pytest

from gaitforge.body.builder import (MUSCLE_GEARS, BodyConfig, actuator_names, muscle_controls, muscle_lengthrange,
                                    peak_torques, reflex_drive)
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.body.plans import quadruped
from gaitforge.run.config import RunConfig
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.task.seed_goal import SeedGoalConfig
from gaitforge.world.scene import build_model, export_mjcf

MUSCLE = BodyConfig(actuation="muscle")
PLAN = quadruped.PLAN
JOINTS = [j for p in PLAN.actuated_parts for j in PLAN.joint_names(p)]


def test_two_muscles_per_hinge_pulling_with_control_in_0_1_and_size_scaled_strength():
    g = sample_mutated_default(np.random.default_rng(5))
    cfg = dataclasses.replace(MUSCLE, torque_multiplier=125.0)
    m = build_model(g, cfg)
    assert m.nu == 2 * 33 and m.na == 2 * 33  # one activation state per muscle
    assert [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(m.nu)] == actuator_names(PLAN, "muscle")
    peaks = peak_torques(g, cfg)
    assert len(set(peaks.values())) > 3  # the mutated body's parts differ in size
    for part in PLAN.actuated_parts:
        for jn, rng in zip(PLAN.joint_names(part), np.radians(PLAN.joint_range_deg[part])):
            j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, jn)
            for side, gear in zip(("agonist", "antagonist"), MUSCLE_GEARS):
                a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{jn}_{side}")
                assert a == 2 * JOINTS.index(jn) + (side == "antagonist")  # action k drives actuators 2k, 2k + 1
                assert m.actuator_dyntype[a] == mujoco.mjtDyn.mjDYN_MUSCLE
                assert m.actuator_gaintype[a] == mujoco.mjtGain.mjGAIN_MUSCLE
                assert m.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_MUSCLE
                assert m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT and m.actuator_trnid[a, 0] == j
                np.testing.assert_array_equal(m.actuator_gear[a], [gear, 0, 0, 0, 0, 0])
                assert m.actuator_ctrllimited[a]
                np.testing.assert_array_equal(m.actuator_ctrlrange[a], [0, 1])
                # length = gear * angle: the length range is the hinge's range times the gear
                np.testing.assert_allclose(m.actuator_lengthrange[a], sorted(gear * rng), rtol=1e-12)
                np.testing.assert_allclose(m.actuator_lengthrange[a], muscle_lengthrange(rng, gear), rtol=1e-12)
                # peak active force F0 = the part's peak torque (T * A / ref_area), in gain and bias alike
                assert m.actuator_gainprm[a, 2] == pytest.approx(peaks[part], rel=1e-12)
                assert m.actuator_biasprm[a, 2] == pytest.approx(peaks[part], rel=1e-12)
    assert sorted(MUSCLE_GEARS) == [-1.0, 1.0]


def test_an_exported_muscle_body_loads_with_the_same_muscles(tmp_path):
    g = sample_mutated_default(np.random.default_rng(11))
    export_mjcf(g, tmp_path / "b.xml", MUSCLE)
    m1, m2 = build_model(g, MUSCLE), mujoco.MjModel.from_xml_path(str(tmp_path / "b.xml"))
    assert m2.nu == m1.nu == 66
    np.testing.assert_array_equal(m2.actuator_dyntype, m1.actuator_dyntype)
    np.testing.assert_allclose(m2.actuator_lengthrange, m1.actuator_lengthrange, rtol=1e-5)
    np.testing.assert_allclose(m2.actuator_gainprm, m1.actuator_gainprm, rtol=1e-5)
    np.testing.assert_allclose(m2.actuator_gear, m1.actuator_gear)


def test_muscle_controls_split_each_action_into_its_pair():
    a = np.array([[0.5, -0.25, 0.0, 1.0, -1.0]])
    np.testing.assert_array_equal(muscle_controls(a), [[0.5, 0, 0, 0.25, 0, 0, 1, 0, 0, 1]])


def test_a_muscle_tone_raises_both_controls_of_a_pair_and_keeps_them_in_0_1():
    a = np.array([[0.5, -0.25, 0.0, 1.0, -1.0]])
    np.testing.assert_allclose(muscle_controls(a, 0.2), [[0.6, 0.2, 0.2, 0.4, 0.2, 0.2, 1, 0.2, 0.2, 1]], rtol=1e-12)
    np.testing.assert_array_equal(muscle_controls(a, 0.0), muscle_controls(a))


@pytest.mark.parametrize("tone", [1.0, -0.1, True, float("nan")])
def test_a_muscle_tone_outside_0_1_is_refused(tone):
    with pytest.raises(ValueError, match="body.muscle_tone="):
        BodyConfig(actuation="muscle", muscle_tone=tone)


def test_a_toned_pair_resists_its_hinge_swinging():
    """Each of 33 bodies in the air starts with one hinge swinging at 3 rad/s; 0.12 s later (zero action) it has
    swung less than half as far under a tone of 0.3 (the pair's force-velocity curves damp it) as slack."""
    swing = {}
    for tone in (0.0, 0.3):
        b = _in_the_air(33, dataclasses.replace(MUSCLE, muscle_tone=tone))
        for i in range(33):
            b.state[i, b._iv + 6 + i] = 3.0
        for _ in range(3):
            assert not b.step(np.zeros((33, 33))).unstable.any()
        swing[tone] = np.median([b.state[i, 1 + 7 + i] for i in range(33)])
        b.close()
    assert swing[0.0] > 0.15 and swing[0.3] < 0.5 * swing[0.0], swing


def test_the_batch_drives_each_pair_and_the_task_sees_the_action():
    """The batch's compiled step gives the muscles muscle_controls(clipped action); the task (action cost, last action
    observed) sees the clipped action itself, as in the other modes."""
    g = [Genome.default(), sample_mutated_default(np.random.default_rng(0))]
    task = RunConfig().task_config(0)
    b = GoalReachBatch(g, MUSCLE, task, seed=0, textures=False)
    assert b.nu == 33 and b.models[0].nu == 66
    for i in range(2):
        b.reset_env(i)
    act = np.random.default_rng(1).uniform(-1.5, 1.5, (2, 33))
    act[0, 3], act[1, 7] = np.nan, np.inf
    r = b.step(act)
    clipped = np.clip(np.nan_to_num(act, nan=0.0), -1, 1)
    np.testing.assert_array_equal(b._ctrl, muscle_controls(clipped))
    np.testing.assert_array_equal(b.last_action, clipped)
    toned = GoalReachBatch(g, dataclasses.replace(MUSCLE, muscle_tone=0.25), task, seed=0, textures=False)
    for i in range(2):
        toned.reset_env(i)
    toned.step(act)
    np.testing.assert_allclose(toned._ctrl, muscle_controls(clipped, 0.25), rtol=1e-15, atol=1e-15)
    toned.close()
    w = dict(task.rewards)["action"]
    np.testing.assert_allclose(r.terms["action"], -w * (clipped**2).sum(1) / 33, rtol=1e-12)
    b.close()


@pytest.mark.parametrize("field", ["muscle_reflex_kp", "muscle_reflex_kv"])
@pytest.mark.parametrize("gain", [-0.5, float("nan"), float("inf"), True, "1"])
def test_a_muscle_reflex_gain_that_is_not_a_finite_number_at_least_0_is_refused(field, gain):
    with pytest.raises(ValueError, match=f"body.{field}="):
        BodyConfig(actuation="muscle", **{"muscle_reflex_kp": 1.0, field: gain})


@pytest.mark.parametrize("field, value", [("muscle_tone", 0.3), ("muscle_reflex_kp", 8.0)])
def test_a_muscle_setting_for_a_body_without_muscles_is_refused(field, value):
    why = f"body.{field}={value}: muscle bodies only (body.actuation is 'pd_target')"
    with pytest.raises(ValueError, match=re.escape(why)):
        BodyConfig(actuation="pd_target", **{field: value})


def test_a_reflex_damping_without_a_reflex_stiffness_is_refused():
    with pytest.raises(ValueError, match="body.muscle_reflex_kv=0.4: needs muscle_reflex_kp > 0"):
        BodyConfig(actuation="muscle", muscle_reflex_kv=0.4)


def test_the_reflex_drive_is_a_clipped_pd_law_on_the_target_angle():
    a, q, v, lim = np.array([0.5, -1.0, 0.0]), np.array([0.1, 0.0, 0.2]), np.array([1.0, -2.0, 0.0]), np.ones(3)
    np.testing.assert_allclose(reflex_drive(a, q, v, lim, 2.0, 0.1), [0.7, -1.0, -0.4], rtol=1e-12)
    assert reflex_drive(np.zeros(3), np.zeros(3), np.zeros(3), lim, 4.0, 0.4).tolist() == [0.0, 0.0, 0.0]


def test_the_batch_drives_each_pair_from_the_reflex_of_its_hinge():
    """With a reflex, the compiled step's controls are muscle_controls(reflex_drive(clipped action, hinge angle and
    velocity before the step, hinge limit, kp, kv)); the task still sees the action."""
    body = dataclasses.replace(RunConfig().body, actuation="muscle", muscle_reflex_kp=4.0, muscle_reflex_kv=0.4,
                               muscle_tone=0.1)
    g = [Genome.default(), sample_mutated_default(np.random.default_rng(0))]
    b = GoalReachBatch(g, body, RunConfig().task_config(0), seed=0, textures=False)
    for i in range(2):
        b.reset_env(i)
    rng = np.random.default_rng(2)
    for _ in range(3):
        act = rng.uniform(-1.2, 1.2, (2, 33))
        q, v = b.state[:, 1 + 7:1 + b.nq].copy(), b.state[:, b._iv + 6:b._iv + b.nv].copy()
        r = b.step(act)
        assert not r.unstable.any()
        clipped = np.clip(act, -1, 1)
        drive = reflex_drive(clipped, q, v, b._jnt_hi[:, :33], 4.0, 0.4)
        np.testing.assert_allclose(b._ctrl, muscle_controls(drive, 0.1), rtol=1e-12, atol=1e-14)
        np.testing.assert_array_equal(b.last_action, clipped)
    b.close()


def test_a_reflex_holds_a_hinge_at_its_target_where_a_slack_pair_does_not():
    """Bodies in the air, each with one hinge's target at +0.4 of its limit (the rest at 0), for 2 s.  Under the
    reflex (kp 4, kv 0.4) each such hinge ends within 0.1 of its limit of the target and rings by less than 0.05 over
    the last 0.8 s; with kv 0.08 some ring by more than 0.15; driven directly by the same action, a pair pulls its
    hinge to the end of its range, past the target."""
    hinges = {}
    for kp, kv in ((0.0, 0.0), (4.0, 0.4), (4.0, 0.08)):
        b = _in_the_air(33, dataclasses.replace(MUSCLE, muscle_reflex_kp=kp, muscle_reflex_kv=kv))
        a = np.zeros((33, 33))
        a[np.arange(33), np.arange(33)] = 0.4
        h = []
        for _ in range(50):
            assert not b.step(a).unstable.any()
            h.append(b.state[np.arange(33), 1 + 7 + np.arange(33)] / b._jnt_hi[0, :33])
        hinges[kp, kv] = np.array(h)
        b.close()
    held, ringing, slack = hinges[4.0, 0.4], hinges[4.0, 0.08], hinges[0.0, 0.0]
    assert np.abs(held[-1] - 0.4).max() < 0.1, held[-1]
    assert held[30:].std(0).max() < 0.05 and ringing[30:].std(0).max() > 0.15
    assert np.median(slack[-1]) > 0.9, slack[-1]


def _in_the_air(n: int, body: BodyConfig = MUSCLE) -> GoalReachBatch:
    """n default bodies 100 m up, at rest (free fall: gravity turns no hinge)."""
    b = GoalReachBatch([Genome.default()] * n, body, SeedGoalConfig(reset_noise=0.0), seed=0, textures=False)
    for i in range(n):
        b.reset_env(i)
        b.state[i, 1 + 2] = 100.0
    return b


def test_a_positive_action_turns_its_hinge_positive_and_a_negative_one_negative():
    """Env k pushes hinge k at +0.5, env 33 + k at -0.5, the last env nothing: 0.3 s of real physics each."""
    b = _in_the_air(67)
    a = np.zeros((67, 33))
    a[np.arange(33), np.arange(33)] = 0.5
    a[33 + np.arange(33), np.arange(33)] = -0.5
    for _ in range(8):
        r = b.step(a)
        assert not r.unstable.any()
    hinge = b.state[:, 1 + 7:1 + b.nq]
    still = hinge[66]
    assert np.abs(still).max() < 1e-6  # no action: the muscles are slack and the body keeps its pose
    up, down = hinge[np.arange(33), np.arange(33)], hinge[33 + np.arange(33), np.arange(33)]
    assert (up > 0.05).all(), up  # rad
    assert (down < -0.05).all(), down
    b.close()


def test_muscles_only_pull():
    """Under random actions on the floor, every muscle's force keeps one sign (MuJoCo's: pulling is negative), so
    the agonist's torque on its hinge is never negative and the antagonist's never positive; activations stay in
    [0, 1]."""
    m = build_model(sample_mutated_default(np.random.default_rng(3)), MUSCLE, textures=False)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    rng = np.random.default_rng(0)
    gear = m.actuator_gear[:, 0]
    pulled = np.zeros(m.nu, bool)
    for k in range(150):
        if k % 4 == 0:
            d.ctrl[:] = muscle_controls(rng.uniform(-1, 1, 33))
        mujoco.mj_step(m, d)
        f = d.actuator_force
        assert (f <= 0).all(), f.max()
        torque = gear * f  # joint transmission: the hinge's torque from this muscle
        assert (torque[gear < 0] >= 0).all() and (torque[gear > 0] <= 0).all()
        assert (d.act >= 0).all() and (d.act <= 1 + 1e-12).all()
        pulled |= f < -1.0
    assert pulled.all()  # every muscle pulled, with more than 1 N m


def test_the_walking_bodies_stand_at_zero_action_on_their_springs():
    """The default run's body (springs of 2000 N m/rad per ref_area) with muscles: 250 control steps (10 s) at zero
    action leave the torso where it was at reset (without springs it sinks and falls)."""
    body = dataclasses.replace(RunConfig().body, actuation="muscle")
    task = dataclasses.replace(RunConfig().task_config(0), max_episode_steps=1000)
    for b_cfg, stands in ((body, True), (dataclasses.replace(body, stiffness=0.0), False)):
        b = GoalReachBatch([Genome.default()], b_cfg, task, seed=0, textures=False)
        b.reset_env(0)
        z0 = b.root_pose(0)[2]
        for _ in range(250):
            r = b.step(np.zeros((1, 33)))
        z = b.root_pose(0)[2]
        if stands:
            assert z > 0.99 * z0 and not r.fell[0], (z, z0)
        else:
            assert z < 0.6 * z0, (z, z0)
        b.close()


@pytest.mark.slow
def test_a_tiny_muscle_run_trains_and_evaluates(tmp_path, run_cli):
    out = tmp_path / "run"
    p = run_cli("train", "--preset", "tiny", "--set", "body.actuation=muscle", "--out", out, "--no-progress",
                check=True, timeout=600)
    assert "done: 2,000 steps, 5 generations" in p.stdout and "muscle" in p.stdout and "diverged" not in p.stderr
    m = mujoco.MjModel.from_xml_path(str(out / "best" / "body.xml"))
    assert m.nu == 66 and (m.actuator_dyntype == mujoco.mjtDyn.mjDYN_MUSCLE).all()
    p = run_cli("eval", out, "--episodes", "2", "--json", tmp_path / "e.json", check=True, timeout=600)
    doc = json.loads((tmp_path / "e.json").read_text())
    assert doc["episodes"] == 2 and "arrivals" in p.stdout
    bad = run_cli("train", "--preset", "tiny", "--set", "body.actuation=muscles", "--out", tmp_path / "x",
                  "--no-progress")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr
    assert "body.actuation='muscles': must be one of" in bad.stderr and "'muscle'" in bad.stderr
    assert not (tmp_path / "x").exists()
