"""Genome -> MuJoCo model: rest pose (no interpenetration, feet on the floor), mass, actuators, MJCF."""

from __future__ import annotations

import itertools
import math

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from gaitforge.body.plans import quadruped
from gaitforge.body.builder import (
    BodyConfig,
    geom_name,
    peak_torques,
    total_mass,
)
from gaitforge.body.genome import Genome, GenomeError, repair, sample_mutated_default
from gaitforge.world.arena import FLOOR
from gaitforge.world.scene import build_model, build_spec, export_mjcf

S = quadruped.SECTION_INDEX
LO, HI = quadruped.SCALE_MIN, quadruped.SCALE_MAX


def _extreme(kind: str) -> Genome:
    a = np.ones((8, 3))
    legs = [S[s] for s in quadruped.SECTIONS if s.endswith("leg")]
    if kind == "all_min":
        a[:] = LO
    elif kind == "all_max":
        a[:] = HI
    elif kind == "legs_max_torso_min":
        a[legs] = HI
        a[S["torso"]] = LO
    elif kind == "legs_min_torso_max":
        a[legs] = LO
        a[S["torso"]] = HI
    elif kind == "checker":
        a = np.fromfunction(lambda i, j: np.where((i + j) % 2 == 0, LO, HI), (8, 3))
    elif kind == "anti_checker":
        a = np.fromfunction(lambda i, j: np.where((i + j) % 2 == 1, LO, HI), (8, 3))
    elif kind == "big_head_neck_tail":
        a[[S["head"], S["neck"], S["tail"]]] = HI
    elif kind == "front_long_back_short":
        a[[S["front_upper_leg"], S["front_lower_leg"]], 1] = HI
        a[[S["back_upper_leg"], S["back_lower_leg"]], 1] = LO
    return repair(Genome(a))


EXTREMES = ["all_min", "all_max", "legs_max_torso_min", "legs_min_torso_max", "checker", "anti_checker",
            "big_head_neck_tail", "front_long_back_short"]
BODIES = {"default": Genome.default()}
BODIES.update({f"x_{k}": _extreme(k) for k in EXTREMES})
BODIES.update({f"seed{s}": sample_mutated_default(np.random.default_rng(1000 + s)) for s in range(30)})


@pytest.fixture(scope="module")
def models():
    return {k: build_model(g) for k, g in BODIES.items()}


def _ids(m, kind, names):
    return {n: mujoco.mj_name2id(m, kind, n) for n in names}


def _check_rest_pose(m):
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    gid = _ids(m, mujoco.mjtObj.mjOBJ_GEOM, [geom_name(p) for p in quadruped.PARTS])
    bid = _ids(m, mujoco.mjtObj.mjOBJ_BODY, quadruped.PARTS)
    floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, FLOOR)
    assert floor >= 0 and min(gid.values()) >= 0

    def dist(g1, g2):
        ft = np.zeros(6)
        return mujoco.mj_geomDistance(m, d, g1, g2, 10.0, ft), ft

    closest = math.inf
    for a, b in itertools.combinations(quadruped.PARTS, 2):
        dd, ft = dist(gid[geom_name(a)], gid[geom_name(b)])
        if quadruped.PARENT.get(a) == b or quadruped.PARENT.get(b) == a:
            # jointed pair: may touch or overlap, but only around their joint
            child = a if quadruped.PARENT.get(a) == b else b
            joint = d.xpos[bid[child]]
            reach = max(m.geom_size[gid[geom_name(a)], 0], m.geom_size[gid[geom_name(b)], 0]) + 1e-6
            assert np.linalg.norm(ft[:3] - joint) <= reach, (a, b)
            assert np.linalg.norm(ft[3:] - joint) <= reach, (a, b)
            assert dd <= 1e-6, (a, b, dd)  # and they do touch: nothing floats apart from its parent
        else:
            assert dd > 0, (a, b, dd)
            if quadruped.PARENT.get(quadruped.PARENT.get(a)) != b and quadruped.PARENT.get(quadruped.PARENT.get(b)) != a:
                closest = min(closest, dd)
    # the constraints keep CLEARANCE between parts that are not jointed together (a lower leg
    # and the torso are only kept apart by the upper leg between them: > 0 above)
    assert closest >= quadruped.CLEARANCE - 1e-6

    for p in quadruped.PARTS:
        dd, _ = dist(gid[geom_name(p)], floor)
        if p in quadruped.FEET:
            assert -1e-3 <= dd <= 0.01, (p, dd)
        else:
            assert dd > 0.01, (p, dd)

    # and no creature-creature contact is generated at rest
    creature = set(gid.values())
    for c in d.contact[:d.ncon]:
        assert not (c.geom1 in creature and c.geom2 in creature)


@pytest.mark.parametrize("name", list(BODIES))
def test_rest_pose_no_interpenetration_and_feet_on_floor(models, name):
    _check_rest_pose(models[name])


@settings(max_examples=40, deadline=None)
@given(hnp.arrays(np.float64, (8, 3), elements=st.one_of(st.floats(LO, HI), st.sampled_from([LO, HI]),
                                                        st.floats(-5.0, 10.0))))
def test_rest_pose_of_any_repaired_genome(a):
    _check_rest_pose(build_model(repair(Genome(a))))


@pytest.mark.parametrize("name", list(BODIES))
def test_mass_is_density_times_capsule_volume(models, name):
    m = models[name]
    caps = quadruped.capsules(BODIES[name].scales)
    vols = {p: caps[quadruped.PART_SECTION[p]].volume for p in quadruped.PARTS}
    assert total_mass(m) == pytest.approx(quadruped.DENSITY * sum(vols.values()), rel=1e-6)
    for p in quadruped.PARTS:
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, p)
        assert m.body_mass[b] == pytest.approx(quadruped.DENSITY * vols[p], rel=1e-6), p
    # geoms are the capsules of quadruped.capsules
    for p in quadruped.PARTS:
        g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, geom_name(p))
        c = caps[quadruped.PART_SECTION[p]]
        assert m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE
        assert m.geom_size[g, 0] == pytest.approx(c.r, rel=1e-9)
        assert m.geom_size[g, 1] == pytest.approx(c.h, rel=1e-9)


def test_default_body_figures():
    m = build_model(Genome.default())
    assert total_mass(m) == pytest.approx(172.19, abs=0.01)  # quadruped.py: "about 170 kg"
    pl = quadruped.placement(np.ones((8, 3)))
    nose = pl.fromto["head"][1][0] + pl.radius["head"]
    tail = pl.fromto["tail"][1][0] - pl.radius["tail"]
    assert 2.0 < nose - tail < 2.6
    assert 0.8 < pl.torso_height < 1.0


def test_mass_grows_by_density_times_added_volume():
    base = Genome.default()
    m0 = total_mass(build_model(base))
    # lengthen both upper-leg pairs alike (legs stay equal): 4 legs gain pi r^2 * 2 h0 * dsy each
    for dsy in (0.5, 1.0, -0.5):
        s = base.scales.copy()
        s[[S["front_upper_leg"], S["back_upper_leg"]], 1] += dsy
        m1 = total_mass(build_model(Genome(s)))
        r = quadruped.DEFAULT_RADIUS["front_upper_leg"]
        dv = 4 * math.pi * r**2 * 2 * quadruped.DEFAULT_HALF_LENGTH["front_upper_leg"] * dsy
        assert m1 - m0 == pytest.approx(quadruped.DENSITY * dv, rel=1e-6)
    # a longer torso
    s = base.scales.copy()
    s[S["torso"], 1] = 2.0
    dv = math.pi * 0.15**2 * 2 * 0.45 * 1.0
    assert total_mass(build_model(Genome(s))) - m0 == pytest.approx(quadruped.DENSITY * dv, rel=1e-6)
    # double every length and width: mass x 8
    assert total_mass(build_model(Genome(np.full((8, 3), 2.0)))) == pytest.approx(8 * m0, rel=1e-6)
    # density is a parameter
    assert total_mass(build_model(base, BodyConfig(density=500.0))) == pytest.approx(m0 / 2, rel=1e-9)


def test_model_structure_joints_and_actuators():
    g = sample_mutated_default(np.random.default_rng(5))
    for act in ("joint_motor", "limb_torque"):
        cfg = BodyConfig(actuation=act, torque_multiplier=125.0)
        m = build_model(g, cfg)
        assert m.nq == 7 + 33 and m.nv == 6 + 33 and m.nu == 33
        for p in quadruped.PARTS:
            assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, p) >= 0
        assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
        peaks = peak_torques(g, cfg)
        for part in quadruped.ACTUATED_PARTS:
            rng = np.radians(quadruped.JOINT_RANGE_DEG[quadruped.joint_kind(part)])
            for k, jn in enumerate(quadruped.PLAN.joint_names(part)):
                j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, jn)
                assert m.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
                np.testing.assert_allclose(m.jnt_range[j], rng[k], rtol=1e-12)  # radians, not degrees
                assert m.jnt_limited[j]
                np.testing.assert_allclose(m.jnt_axis[j], np.eye(3)[k])
                assert m.dof_armature[m.jnt_dofadr[j]] == pytest.approx(cfg.armature)
                a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{jn}_act")
                assert a == 3 * quadruped.ACTUATED_PARTS.index(part) + k  # action order
                np.testing.assert_allclose(m.actuator_ctrlrange[a], [-1, 1])
                if act == "joint_motor":
                    assert m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
                    assert m.actuator_trnid[a, 0] == j
                    assert m.actuator_gear[a, 0] == pytest.approx(peaks[part])
                else:
                    assert m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_SITE
                    gear = np.zeros(6)
                    gear[3 + k] = peaks[part]
                    np.testing.assert_allclose(m.actuator_gear[a], gear)
    # peak torque = T * A / ref_area: the default leg (r 8 cm) gets 0.40 T
    pk = peak_torques(Genome.default(), BodyConfig(torque_multiplier=250.0))
    assert pk["front_left_lower_leg"] == pytest.approx(250 * math.pi * 0.08**2 / 0.05)
    assert pk["front_left_lower_leg"] == pytest.approx(100.5, abs=0.1)


def test_invalid_genome_or_config_is_refused():
    s = np.ones((8, 3))
    s[S["front_upper_leg"], 1] = 2.0
    with pytest.raises(GenomeError, match="equal_leg_length"):
        build_model(Genome(s))
    with pytest.raises(ValueError):
        BodyConfig(actuation="muscles")
    for kw in ({"torque_multiplier": 0.0}, {"ref_area": -1.0}, {"density": 0.0}):
        with pytest.raises(ValueError):
            BodyConfig(**kw)


@pytest.mark.parametrize("actuation", ["joint_motor", "limb_torque"])
def test_exported_mjcf_loads_and_matches(tmp_path, actuation):
    g = sample_mutated_default(np.random.default_rng(11))
    cfg = BodyConfig(actuation=actuation)
    path = tmp_path / "body.xml"
    xml = export_mjcf(g, path, cfg)
    assert path.read_text() == xml
    m2 = mujoco.MjModel.from_xml_path(str(path))
    m1 = build_model(g, cfg)
    assert (m2.nbody, m2.nq, m2.nv, m2.nu, m2.ngeom, m2.nsensor) == (m1.nbody, m1.nq, m1.nv, m1.nu, m1.ngeom, m1.nsensor)
    # MuJoCo's XML writer keeps 6 significant digits: the file is the model up to ~1e-5 relative
    np.testing.assert_allclose(m2.body_mass, m1.body_mass, rtol=1e-5)
    np.testing.assert_allclose(m2.jnt_range, m1.jnt_range, rtol=1e-5)
    np.testing.assert_allclose(m2.actuator_gear, m1.actuator_gear, rtol=1e-5)
    np.testing.assert_allclose(m2.qpos0, m1.qpos0, atol=1e-5)
    assert m2.opt.timestep == m1.opt.timestep and m2.opt.integrator == m1.opt.integrator
    # the same scene: every geom where the built model has it, and the same size
    d1, d2 = mujoco.MjData(m1), mujoco.MjData(m2)
    mujoco.mj_forward(m1, d1)
    mujoco.mj_forward(m2, d2)
    for p in quadruped.PARTS:
        g1 = mujoco.mj_name2id(m1, mujoco.mjtObj.mjOBJ_GEOM, geom_name(p))
        g2 = mujoco.mj_name2id(m2, mujoco.mjtObj.mjOBJ_GEOM, geom_name(p))
        np.testing.assert_allclose(d2.geom_xpos[g2], d1.geom_xpos[g1], atol=1e-5)
        np.testing.assert_allclose(m2.geom_size[g2], m1.geom_size[g1], rtol=1e-5)
    np.testing.assert_array_equal(m2.actuator_trntype, m1.actuator_trntype)


def test_a_model_without_textures_has_the_same_physics():
    """textures=False drops only the arena's textures and material (visual arrays and name tables);
    every other model array is equal, and 50 steps under random controls match bit for bit."""
    g = sample_mutated_default(np.random.default_rng(1))
    a, b = build_model(g), build_model(g, textures=False)
    assert a.ntex == 2 and b.ntex == 0 and b.nmat == 0
    visual = ("mat_", "tex_", "name_", "names_map", "geom_matid")
    compared = 0
    for name in dir(a):
        x = getattr(a, name) if not name.startswith("_") else None
        if isinstance(x, np.ndarray) and not name.startswith(visual):
            assert np.array_equal(x, getattr(b, name)), name
            compared += 1
    assert compared > 100
    da, db = mujoco.MjData(a), mujoco.MjData(b)
    ctrl = np.random.default_rng(0).uniform(-1, 1, (50, a.nu))
    for c in ctrl:
        da.ctrl[:] = db.ctrl[:] = c
        mujoco.mj_step(a, da)
        mujoco.mj_step(b, db)
    assert np.array_equal(da.qpos, db.qpos) and np.array_equal(da.sensordata, db.sensordata)
    assert np.abs(da.qpos - a.qpos0).max() > 1e-3  # it moved


@pytest.mark.parametrize("kind", ["mutated", "all_min", "all_max"])
def test_islands_and_midphase_off_change_no_number(kind):
    """The arena switches off MuJoCo's constraint islands and collision midphase (speed only): with
    both back on, 400 steps of random control through falls and floor contacts match bit for bit."""
    g = sample_mutated_default(np.random.default_rng(2)) if kind == "mutated" else _extreme(kind)
    a = build_model(g, textures=False)
    off = mujoco.mjtDisableBit.mjDSBL_ISLAND | mujoco.mjtDisableBit.mjDSBL_MIDPHASE
    assert a.opt.disableflags & off == off
    b = build_model(g, textures=False)
    b.opt.disableflags &= ~int(off)
    da, db = mujoco.MjData(a), mujoco.MjData(b)
    ctrl = np.random.default_rng(3).uniform(-1, 1, (400, a.nu))
    contacts = []
    for c in ctrl:
        da.ctrl[:] = db.ctrl[:] = c
        mujoco.mj_step(a, da)
        mujoco.mj_step(b, db)
        contacts.append(da.ncon)
    assert np.array_equal(da.qpos, db.qpos) and np.array_equal(da.qvel, db.qvel)
    assert np.array_equal(da.sensordata, db.sensordata) and np.array_equal(da.efc_force, db.efc_force)
    assert max(contacts) >= 4 and np.mean(contacts) > 1  # the steps did solve contacts


def _model_bytes(m: mujoco.MjModel) -> bytes:
    buf = np.zeros(mujoco.mj_sizeModel(m), np.uint8)
    mujoco.mj_saveModel(m, None, buf)
    return buf.tobytes()


@pytest.mark.parametrize("cfg", [BodyConfig(), BodyConfig(actuation="limb_torque", torque_multiplier=500.0,
                                                          stiffness=3.0),
                                 BodyConfig(actuation="muscle", stiffness=2000.0)])
@pytest.mark.parametrize("textures", [False, True])
def test_build_model_reuses_its_scene_and_gives_the_fresh_spec_model_byte_for_byte(cfg, textures):
    """build_model rewrites one kept spec per (config, textures): every genome, in any order, must
    compile to exactly the model a fresh build_spec gives (nothing of the previous genome left)."""

    rng = np.random.default_rng(11)
    genomes = [Genome.default()] + [sample_mutated_default(rng) for _ in range(5)]
    for g in genomes + genomes[::-1]:
        fresh = build_spec(g, cfg, textures).compile()
        assert _model_bytes(build_model(g, cfg, textures)) == _model_bytes(fresh)
    a, b = build_model(genomes[1], cfg, textures), build_model(genomes[2], cfg, textures)
    assert a.body_mass.sum() != b.body_mass.sum()  # separate models, not views of one
