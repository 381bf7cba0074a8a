"""Tapered limbs (``body.tapered``): a capsule's two ends scale apart (near end r0 sx, far end r0 sz), built as the
convex hull of its two end spheres (a mesh geom).  Its shape and mass, repair, feet on the floor and stability at
reset, that it is not the plain body's model, that it renders differently, and a tiny run that trains and evaluates."""

from __future__ import annotations

import json
import pickle

import mujoco
import numpy as np
import pytest

from gaitforge.body import genome as genome_mod
from gaitforge.body.builder import BodyConfig, geom_name
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.body.plan import get_plan
from gaitforge.run.config import resolve
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.world.scene import build_model
from body_checks import check_random_steps, check_standing_at_reset

PLANS = ["quadruped", "hexapod", "biped"]


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def tapered(name: str):
    return get_plan(name).variant(True)


def skewed(name: str, sx: float = 1.3, sz: float = 0.8) -> Genome:
    """A valid tapered genome whose every section has x scale sx and z scale sz (repaired)."""
    plan = tapered(name)
    s = np.ones(plan.genome_shape)
    s[:, 0], s[:, 2] = sx, sz
    return genome_mod.repair(Genome(s, plan))


def cfg_for(name: str, on: bool = True) -> BodyConfig:
    return BodyConfig(plan=name, tapered=on)


def body_vertices(m: mujoco.MjModel, g: int) -> np.ndarray:
    """A mesh geom's compiled vertices in its body's frame."""
    k = m.geom_dataid[g]
    v = m.mesh_vert[m.mesh_vertadr[k]:m.mesh_vertadr[k] + m.mesh_vertnum[k]].astype(np.float64)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, m.geom_quat[g])
    return v @ rot.reshape(3, 3).T + m.geom_pos[g]


def mesh_volume(m: mujoco.MjModel, g: int) -> float:
    """Volume (m^3) of a mesh geom's compiled (convex hull) surface, by the divergence theorem."""
    k = m.geom_dataid[g]
    v = m.mesh_vert[m.mesh_vertadr[k]:m.mesh_vertadr[k] + m.mesh_vertnum[k]].astype(np.float64)
    f = m.mesh_face[m.mesh_faceadr[k]:m.mesh_faceadr[k] + m.mesh_facenum[k]]
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(abs(np.einsum("ij,ij->i", a, np.cross(b, c)).sum()) / 6.0)


# --------------------------------------------------------------------------- the plan


@pytest.mark.parametrize("name", PLANS)
def test_variant_is_one_object_that_pickles_and_says_so_in_its_file(name):
    base, tp = get_plan(name), tapered(name)
    assert tp is not base and tp.tapered and not base.tapered
    assert tp is base.variant(True) is tp.variant(True) and tp.variant(False) is base
    assert pickle.loads(pickle.dumps(tp)) is tp and pickle.loads(pickle.dumps(base)) is base
    g = skewed(name)
    assert g.to_dict()["tapered"] is True and "tapered" not in Genome.default(base).to_dict()
    back = Genome.from_dict(json.loads(g.to_json()))
    assert back.plan is tp and back == g
    with pytest.raises(genome_mod.GenomeError, match="tapered"):
        Genome.from_dict({**g.to_dict(), "tapered": "yes"})
    assert genome_mod.as_plan(Genome.default(base), tp).plan is tp


@pytest.mark.parametrize("name", PLANS)
def test_equal_x_and_z_scales_are_the_plain_body(name):
    base, tp = get_plan(name), tapered(name)
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = base.repair(np.exp(rng.uniform(-0.4, 0.4, base.genome_shape)))
        s[:, 2] = s[:, 0]
        s = base.repair(s)
        s[:, 2] = s[:, 0]
        assert tp.capsules(s) == base.capsules(s)
        a, b = tp.placement(s), base.placement(s)
        assert a.torso_height == b.torso_height and a.radius == b.radius == a.far_radius
        assert all(np.array_equal(a.fromto[p][i], b.fromto[p][i]) for p in base.parts for i in (0, 1))
        assert tp.violations(s) == base.violations(s)


@pytest.mark.parametrize("name", PLANS)
def test_repair_makes_any_tapered_genome_valid(name):
    plan = tapered(name)
    rng = np.random.default_rng(0)
    low, high = plan.scale_bounds
    for _ in range(200):
        wild = Genome(np.exp(rng.uniform(np.log(low / 3), np.log(high * 3), plan.genome_shape)), plan)
        fixed = genome_mod.repair(wild)
        assert fixed.plan is plan and genome_mod.violations(fixed) == [], (name, wild.scales)
        assert np.allclose(genome_mod.repair(fixed).scales, fixed.scales, rtol=0, atol=1e-9)


# --------------------------------------------------------------------------- the model


@pytest.mark.parametrize("name", PLANS)
def test_the_geom_is_a_mesh_with_the_two_radii(name):
    g = skewed(name)
    plan = g.plan
    m = build_model(g, cfg_for(name), textures=False)
    pl = plan.placement(g.scales)
    for part in plan.parts:
        gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, geom_name(part))
        assert m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_MESH
        r_near, r_far = pl.radius[part], pl.far_radius[part]
        assert r_near != pytest.approx(r_far, rel=1e-3), part  # the genes made it tapered
        a, b = (np.asarray(x) - pl.origin[part] for x in pl.fromto[part])
        v = body_vertices(m, gid)
        da, db = np.linalg.norm(v - a, axis=1), np.linalg.norm(v - b, axis=1)
        near = da - r_near < db - r_far  # the vertices on the near end's sphere
        assert near.any() and (~near).any()
        assert da[near].max() == pytest.approx(r_near, rel=1e-4), part
        assert db[~near].max() == pytest.approx(r_far, rel=1e-4), part
        assert np.allclose(da[near], r_near, rtol=1e-4) and np.allclose(db[~near], r_far, rtol=1e-4)
        # distance from the axis near each end: never more than the end's radius; the larger end's reaches it
        # (up to the rings' spacing), the smaller end's reaches r cos(theta), where the tangent cone meets it
        w = (b - a) / np.linalg.norm(b - a)
        radial = np.linalg.norm(np.cross(v - a, w), axis=1)
        cos = np.sqrt(1.0 - ((r_near - r_far) / np.linalg.norm(b - a)) ** 2)
        for sel, r in ((near, r_near), (~near, r_far)):
            reach = r if r == max(r_near, r_far) else r * cos
            assert reach * 0.99 <= radial[sel].max() <= r * (1 + 1e-4), (part, radial[sel].max(), r)


@pytest.mark.parametrize("name", PLANS)
def test_mass_is_the_hull_volume_times_density(name):
    g = skewed(name)
    plan = g.plan
    cfg = cfg_for(name)
    m = build_model(g, cfg, textures=False)
    caps = plan.capsules(g.scales)
    for part in plan.parts:
        gid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, geom_name(part))
        mass = m.body_mass[m.geom_bodyid[gid]]
        assert mass == pytest.approx(mesh_volume(m, gid) * cfg.density, rel=0.01), part
        # the mesh is inscribed in the exact two-sphere hull: a little lighter
        ideal = caps[plan.part_section[part]].volume * cfg.density
        assert 0.98 * ideal <= mass <= ideal, (part, mass / ideal)


@pytest.mark.parametrize("name", PLANS)
def test_equal_scales_weigh_what_the_capsules_do(name):
    s = np.ones(get_plan(name).genome_shape)
    s[:, 0] = s[:, 2] = 1.1
    plain = build_model(Genome(s, get_plan(name)), cfg_for(name, False), textures=False)
    mesh = build_model(Genome(s, tapered(name)), cfg_for(name), textures=False)
    parts = [mujoco.mj_name2id(plain, mujoco.mjtObj.mjOBJ_BODY, p) for p in get_plan(name).parts]
    ratio = mesh.body_mass[parts] / plain.body_mass[parts]
    assert np.all((ratio > 0.98) & (ratio <= 1.0)), ratio
    # the same places: the inertia's centre (a capsule's centre) agrees to the mesh's discretisation
    assert np.allclose(mesh.body_ipos[parts], plain.body_ipos[parts], atol=2e-3)


def test_a_config_and_a_genome_that_disagree_are_refused():
    with pytest.raises(ValueError, match="tapered"):
        build_model(skewed("quadruped"), BodyConfig(), textures=False)
    with pytest.raises(ValueError, match="tapered"):
        build_model(Genome.default(), BodyConfig(tapered=True), textures=False)


# --------------------------------------------------------------------------- the simulation


def make_batch(name: str, seed: int = 0) -> GoalReachBatch:
    cfg = resolve(sets=[f"body.plan={name}", "body.tapered=true"])
    plan = cfg.body.body_plan()
    assert plan is tapered(name)
    genomes = [skewed(name)] + [sample_mutated_default(np.random.default_rng(s), plan=plan) for s in (1, 2)]
    return GoalReachBatch(genomes, cfg.body_config(), cfg.task_config(0), nthread=0, seed=seed, textures=False,
                          world=cfg.world_model())


@pytest.mark.parametrize("name", ["quadruped", "biped"])
def test_feet_on_the_floor_and_no_interpenetration_at_reset(name):
    b = make_batch(name)
    check_standing_at_reset(b, feet_up_to=0.015 if name == "biped" else None)  # see tests/body/test_plans.py
    b.close()


@pytest.mark.parametrize("name", ["quadruped", "biped"])
def test_1000_random_steps_stay_finite(name):
    b = make_batch(name, seed=2)
    check_random_steps(b, min_ends=0)
    b.close()


def _frame(on: bool) -> np.ndarray:
    from gaitforge.render import Renderer, View

    g = skewed("quadruped", 1.6, 0.6)
    plan = g.plan if on else get_plan("quadruped")
    m = build_model(Genome(g.scales, plan), cfg_for("quadruped", on))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    with Renderer(m, 120, 160, camera=View((0.0, 0.0, 0.6), 4.0, azimuth=90.0, elevation=-10.0)) as r:
        img = r.frame(d)
    return img.astype(np.float64)


def test_a_tapered_body_renders_and_looks_tapered():
    plain, tap = _frame(False), _frame(True)
    assert plain.std() > 5.0 and tap.std() > 5.0  # real images
    assert np.abs(tap - plain).mean() > 2.0  # the shapes differ on screen (3.9 measured)


# --------------------------------------------------------------------------- the CLI


@pytest.mark.parametrize("value", ["maybe", "1", "[true]"])
def test_a_non_bool_is_one_line_and_exit_2(run_cli, tmp_path, value):
    p = run_cli("train", "--preset", "tiny", "--set", f"body.tapered={value}", "--out", tmp_path / "x",
                "--no-progress", timeout=120)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "body.tapered" in lines[0] and "Traceback" not in p.stderr, p.stderr


@pytest.mark.slow
def test_a_tapered_run_trains_and_evaluates(run_cli, tmp_path):
    out = tmp_path / "tapered"
    run_cli("train", "--preset", "tiny", "--set", "body.tapered=true", "--out", out, "--no-progress", check=True,
            timeout=900)
    best = Genome.load(out / "best" / "genome.json")
    assert best.plan is tapered("quadruped") and genome_mod.violations(best) == []
    p = run_cli("eval", out, "--episodes", "2", "--json", tmp_path / "e.json", check=True, timeout=600)
    doc = json.loads((tmp_path / "e.json").read_text())
    assert doc["episodes"] == 2 and "arrivals" in p.stdout


@pytest.mark.slow
@pytest.mark.parametrize("name", ["quadruped", "biped"])
def test_a_batch_takes_any_tapered_genomes(name):
    """Every tapered genome compiles to one mjData layout (the meshes' face count is fixed), so a run's batch
    takes any generation's bodies: a torso whose one end sphere swallows the other used to change it."""
    cfg = resolve(sets=["body.tapered=true", f"body.plan={name}"])
    plan = cfg.body_config().body_plan()
    genomes = [sample_mutated_default(np.random.default_rng(s), plan=plan, sigma=0.6) for s in range(40)]
    sizes = {(m.nbvh, m.nmeshvert, m.nmeshface) for m in
             (build_model(g, cfg.body_config(), textures=False, world=cfg.world_model()) for g in genomes[:12])}
    assert len(sizes) == 1, sizes
    b = GoalReachBatch(genomes[:10], cfg.body_config(), cfg.task_config(0), nthread=0, seed=0, textures=False,
                       world=cfg.world_model())
    for k in range(1, 4):
        b.set_bodies(genomes[10 * k:10 * k + 10])
        b.reset_env(0)
        assert np.isfinite(b.step(np.zeros((b.n, b.nu))).obs).all()
    b.close()
