"""Every world: the body stands on its terrain at reset, steps stably, draws differently from flat; rough
terrain is seeded and fresh per episode; the walking task's height rule follows the terrain; bad world
config is refused with one line and exit 2."""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.run.config import resolve
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.world.base import PAD_RADIUS
from gaitforge.world.kinds import WORLD_KINDS
from body_checks import check_random_steps, check_standing_at_reset
from gaitforge.world.water import WET_BELOW

GENOMES = [Genome.default(), sample_mutated_default(np.random.default_rng(1))]


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def make_batch(kind: str, seed: int = 0, textures: bool = False, sets: tuple[str, ...] = (), lesson: int = 0,
               relief: float = 1.0, relief_spread: float = 0.0):
    """A batch in world `kind` on lesson `lesson`'s goals, at `relief` less a draw of up to `relief_spread`
    (default: the world as configured)."""
    cfg = resolve(sets=[f"world.kind={kind}", *sets])
    task = replace(cfg.task_config(lesson), relief=relief, relief_spread=relief_spread)
    return GoalReachBatch(GENOMES, cfg.body_config(), task, nthread=0, seed=seed, textures=textures,
                          world=cfg.world_model())


def test_every_world_module_is_found():
    assert set(WORLD_KINDS) == {"flat", "rough", "slope", "steps", "water", "amphibious"}
    assert WORLD_KINDS[0] == "flat"


@pytest.mark.parametrize("kind", WORLD_KINDS)
def test_feet_on_the_terrain_and_no_interpenetration_at_reset(kind):
    b = make_batch(kind)
    check_standing_at_reset(b)
    b.close()


@pytest.mark.parametrize("kind", WORLD_KINDS)
def test_1000_random_steps_stay_finite(kind):
    b = make_batch(kind, seed=2)
    check_random_steps(b, min_ends=2)  # random actions fall over: episodes end and restart on fresh terrain
    b.close()


def test_rough_terrain_is_seeded_and_fresh_per_episode():
    def terrain(seed, episodes):
        b = make_batch("rough", seed=seed)
        out = []
        for _ in range(episodes):
            b.reset_env(0)
            out.append(b.models[0].hfield_data.copy())
        b.close()
        return out

    a, a2 = terrain(5, 2), terrain(5, 1)
    assert np.array_equal(a[0], a2[0])  # same seed, same first terrain
    assert not np.array_equal(a[0], a[1])  # the next episode draws new terrain
    assert not np.array_equal(a[0], terrain(6, 1)[0])
    span = resolve(sets=["world.kind=rough"]).world.rough.amplitude * 2
    heights = a[0] * span - span / 2
    assert 0.6 * span / 2 < np.abs(heights).max() <= span / 2 + 1e-6  # reaches near +-amplitude
    assert heights.std() > 0.1 * span / 2


def test_two_bodies_with_one_genome_get_their_own_terrain():
    cfg = resolve(sets=["world.kind=rough"])
    b = GoalReachBatch([Genome.default()] * 2, cfg.body_config(), cfg.task_config(0), seed=0, textures=False,
                       world=cfg.world_model())
    assert b.models[0] is not b.models[1]
    b.reset_env(0)
    b.reset_env(1)
    assert not np.array_equal(b.models[0].hfield_data, b.models[1].hfield_data)
    b.close()


def _ground_heights(kind: str, sets: tuple[str, ...], relief: float, seed: int = 4,
                    relief_spread: float = 0.0) -> np.ndarray:
    """Heights (m) of env 0's first episode on a 2 m grid around the start, in a lesson of this relief."""
    b = make_batch(kind, seed=seed, sets=sets, lesson=1, relief=relief, relief_spread=relief_spread)
    b.reset_env(0)
    g = np.linspace(-12.0, 12.0, 13)
    out = np.array([[b.world.height(b.models[0], x, y) for x in g] for y in g])
    b.close()
    return out


@pytest.mark.parametrize("kind, sets", [("rough", ()), ("slope", ("world.slope.grade=0.2",)),
                                        ("steps", ("world.steps.height=0.1",)), ("amphibious", ())])
def test_a_lessons_relief_scales_a_graded_world(kind, sets):
    full = _ground_heights(kind, sets, 1.0)
    assert np.abs(full).max() > 0.05
    for relief in (0.0, 0.25, 0.5):  # the same draws, so the same terrain, lower
        assert _ground_heights(kind, sets, relief) == pytest.approx(relief * full, abs=2e-3)


@pytest.mark.parametrize("kind, sets", [("rough", ()), ("steps", ("world.steps.height=0.1",))])
def test_a_relief_spread_draws_each_episodes_relief_in_its_range(kind, sets):
    """relief 0.8, spread 0.6: every episode is its fixed-relief terrain (the same draws) at a share in [0.2, 0.8],
    a different share by seed."""
    shares = []
    for seed in range(6):
        fixed = _ground_heights(kind, sets, 1.0, seed=seed)
        spread = _ground_heights(kind, sets, 0.8, seed=seed, relief_spread=0.6)
        peak = int(np.argmax(np.abs(fixed)))
        share = spread.flat[peak] / fixed.flat[peak]
        assert spread == pytest.approx(share * fixed, abs=2e-3)
        shares.append(share)
    assert 0.2 - 1e-3 <= min(shares) and max(shares) <= 0.8 + 1e-3
    assert max(shares) - min(shares) > 0.15


def test_a_lessons_relief_leaves_the_water_worlds_pool_as_it_is():
    """The pool's depth is the water world itself; the amphibious crossing's far bank is its difficulty (graded)."""
    assert np.array_equal(_ground_heights("water", (), 0.25), _ground_heights("water", (), 1.0))
    assert np.array_equal(_ground_heights("water", (), 1.0, relief_spread=1.0), _ground_heights("water", (), 1.0))
    assert _ground_heights("water", (), 1.0).min() < -0.2


@pytest.mark.parametrize("kind, sets, rise", [("slope", ("world.slope.grade=0.2",), lambda s: 0.2 * (s - PAD_RADIUS)),
                                              ("steps", ("world.steps.height=0.1", "world.steps.tread=2.0"),
                                               lambda s: 0.1 * np.floor((s - PAD_RADIUS) / 2.0))])
def test_the_goal_is_uphill_on_the_terrain(kind, sets, rise):
    b = make_batch(kind, sets=sets, lesson=1)  # lesson 1: goals at up to +-30 deg
    for i in range(b.n):
        b.reset_env(i)
        m, d = b.models[i], b.data(i)
        s = float(np.hypot(*b.goal[i]))
        assert b.world.height(m, *b.goal[i]) == pytest.approx(rise(s), abs=0.02)
        assert d.mocap_pos[0, 2] == pytest.approx(b.world.height(m, *b.goal[i]), abs=1e-9)  # the marker stands on it
        # behind the start the ground is level
        assert b.world.height(m, *(-0.3 * b.goal[i])) == pytest.approx(0.0, abs=1e-6)
    b.close()


def test_height_rule_and_observation_follow_the_terrain_on_a_slope():
    """A body set down 8 m up a 0.2 slope, at its standing height over the ground there, is healthy
    and observes its height as 1, though 1.3 m above its height at reset."""
    b = make_batch("slope", sets=("world.slope.grade=0.2",))
    b.reset_env(0)
    b.reset_env(1)
    m = b.models[0]
    ux, uy = b.goal[0] / np.hypot(*b.goal[0])
    x, y = 8.0 * ux, 8.0 * uy
    g = b.world.height(m, x, y)
    assert g == pytest.approx(0.2 * (8.0 - PAD_RADIUS), abs=0.01)
    b.state[0, b._iq:b._iq + 3] = [x, y, b.start_z[0] + g + 0.05]  # 5 cm up: the body drops onto the slope
    r = b.step(np.zeros((b.n, b.nu)))
    assert not r.fell[0]
    assert r.obs[0, 0] == pytest.approx((b.state[0, b._iq + 2] - b.ground[0]) / b.start_z[0], rel=1e-6)
    assert 0.9 < r.obs[0, 0] < 1.1
    assert b.ground[0] == pytest.approx(g, abs=0.05)
    b.close()


@pytest.mark.parametrize("kind", ["water", "amphibious"])
def test_water_switches_the_fluid_on_over_the_pool(kind):
    b = make_batch(kind)
    b.reset_env(0)
    b.reset_env(1)
    m = b.models[0]
    body_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] > 1]  # 0: world, 1: the goal marker
    assert len(body_geoms) >= 12 and all(m.geom_fluid[g, 0] == 1.0 for g in body_geoms)  # ellipsoid model on
    assert m.opt.density == 0.0  # on the shore at reset
    u = b.goal[0] / np.hypot(*b.goal[0])
    s_pool = b.world.params.shore + 3.0  # past the 2 m bank: full depth
    x, y = s_pool * u
    assert b.world.height(m, x, y) == pytest.approx(-b.world.params.depth, abs=1e-3)
    b.state[0, b._iq:b._iq + 3] = [x, y, b.start_z[0] + b.world.height(m, x, y)]
    b.step(np.zeros((b.n, b.nu)))
    assert b.ground[0] < WET_BELOW
    assert (m.opt.density, m.opt.viscosity) == (b.world.params.density, b.world.params.viscosity)
    assert b.models[1].opt.density == 0.0  # the other body is still on the shore
    if kind == "amphibious":  # land again beyond the pool, where the goal is
        far = b.world.params.shore + b.world.params.width + 2.5
        assert b.world.height(m, *(far * u)) == pytest.approx(0.0, abs=1e-6)
    b.close()


@pytest.mark.parametrize("bank", [2.0, 4.0])
def test_amphibious_far_bank_rises_over_its_run(bank):
    from gaitforge.world.amphibious import Amphibious, AmphibiousParams

    p = AmphibiousParams(bank=bank)
    world = Amphibious(p)
    edge = p.shore + p.width  # the far water's edge
    s = np.linspace(edge - bank, edge, 41)
    z = -p.depth * world.pool(s)
    assert z[0] == pytest.approx(-p.depth, abs=1e-9) and z[-1] == pytest.approx(0.0, abs=1e-9)
    assert np.all(np.diff(z) >= 0)  # rising all the way out
    assert np.max(np.diff(z) / np.diff(s)) == pytest.approx(1.5 * p.depth / bank, rel=0.01)  # smoothstep's peak


def _frame(kind: str) -> np.ndarray:
    from gaitforge.render import Renderer, View

    b = make_batch(kind, textures=True, lesson=1)
    b.reset_env(0)
    d = b.data(0)
    u = b.goal[0] / np.hypot(*b.goal[0])
    look = (6.0 * u[0], 6.0 * u[1], 0.0)
    with Renderer(b.models[0], 120, 160, camera=View(look, 16.0, azimuth=float(np.degrees(np.arctan2(u[1], u[0]))) + 150,
                                                        elevation=-25.0)) as r:
        img = r.frame(d)
    b.close()
    return img.astype(np.float64)


def test_every_world_renders_and_differs_from_flat():
    flat = _frame("flat")
    assert flat.std() > 5.0  # a real image, not a blank one
    for kind in WORLD_KINDS[1:]:
        img = _frame(kind)
        assert img.std() > 5.0, kind
        assert np.abs(img - flat).mean() > 3.0, kind  # mean absolute difference per channel (0-255)


def test_renderer_shows_each_episodes_terrain():
    """After a reset rewrites the terrain, refresh_hfields draws the new one."""
    from gaitforge.render import Renderer, View

    b = make_batch("rough", textures=True, sets=("world.rough.amplitude=0.3",))
    b.reset_env(0)
    view = View((4.0, 0.0, 0.0), 8.0, azimuth=180.0, elevation=-20.0)
    with Renderer(b.models[0], 120, 160, camera=view) as r:
        first = r.frame(b.data(0)).astype(np.float64)
        b.reset_env(0)
        stale = r.frame(b.data(0)).astype(np.float64)
        r.refresh_hfields()
        fresh = r.frame(b.data(0)).astype(np.float64)
    assert np.abs(stale - first).mean() < 1.0  # the GPU still had the old terrain
    assert np.abs(fresh - first).mean() > 2.0
    b.close()


@pytest.mark.parametrize("setting, message", [
    ("world.kind=lava", "world.kind='lava': must be one of"),
    ("world.rough.amplitude=-0.1", "world.rough.amplitude=-0.1: must be in [0.0, 0.3]"),
    ("world.slope.grade=0.9", "world.slope.grade=0.9: must be in [0.0, 0.5]"),
    ("world.steps.height=1.0", "world.steps.height=1.0: must be in [0.0, 0.3]"),
    ("world.water.depth=-1", "world.water.depth=-1.0: must be in [0.0, 3.0]"),
    ("world.amphibious.bank=5", "world.amphibious.width=6.0: must hold both banks: >= 2.0 + bank (5.0)"),
])
def test_bad_world_config_is_one_line_and_exit_2(run_cli, tmp_path, setting, message):
    out = tmp_path / "run"
    p = run_cli("train", "--preset", "tiny", "--set", setting, "--out", out, "--no-progress", timeout=120)
    assert p.returncode == 2
    assert message in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()


def test_seed_task_refuses_a_terrain_world(run_cli, tmp_path):
    p = run_cli("train", "--preset", "seed", "--set", "world.kind=rough", "--out", tmp_path / "r", timeout=120)
    assert p.returncode == 2 and "cannot hold task.kind 'seed'" in p.stderr


def test_flat_is_the_default_and_adds_nothing_to_the_model():
    """The flat world's model is the one from before worlds: no heightfield, no fluid, the floor a plane first."""
    cfg = resolve()
    assert cfg.world.kind == "flat" and cfg.world_model().terrain is False
    b = GoalReachBatch(GENOMES[:1], cfg.body_config(), cfg.task_config(0), textures=False, world=cfg.world_model())
    m = b.models[0]
    assert m.nhfield == 0 and m.opt.density == 0.0 and not m.geom_fluid[:, 0].any()
    assert mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, 0) == "floor"
    assert m.geom_type[0] == mujoco.mjtGeom.mjGEOM_PLANE
    b.close()


@pytest.mark.slow
def test_a_rough_run_trains_and_evaluates(run_cli, tmp_path, monkeypatch):
    """A run whose lessons ramp the relief (the second drawn in a range), with the height scan, trains, and is
    evaluated in the world as configured (relief 1, no spread) with the scan it trained with."""
    out = tmp_path / "rough"
    ramp = "".join(f"  - {{distance: 15, angle: 0, radius: 6, threshold: 0.8, relief: {r}, relief_spread: {s}}}\n"
                   for r, s in ((0.25, 0), (0.5, 0.5)))
    (tmp_path / "ramp.yaml").write_text("curriculum:\n  lessons:\n" + ramp)
    run_cli("train", "--preset", "tiny", "--config", tmp_path / "ramp.yaml", "--set", "world.kind=rough",
            "--set", "task.height_scan=true", "--out", out, "--no-progress", check=True, timeout=900)
    saved = (out / "config.yaml").read_text()
    assert "kind: rough" in saved and "relief: 0.25" in saved and "height_scan: true" in saved
    from gaitforge.analysis import gait
    from gaitforge.analysis.evaluate import evaluate

    seen = []
    monkeypatch.setattr(gait, "replay", lambda genome, body, task, *a, **k: seen.append(task) or [][0])
    with pytest.raises(IndexError):  # the eval's task, caught on its way into the replay
        evaluate(out, episodes=1)
    assert (seen[0].relief, seen[0].relief_spread, seen[0].height_scan) == (1.0, 0.0, True)
    p = run_cli("eval", out, "--episodes", "2", "--json", tmp_path / "e.json", check=True, timeout=600)
    import json

    doc = json.loads((tmp_path / "e.json").read_text())
    assert doc["world"] == "rough" and doc["episodes"] == 2 and 0.0 <= doc["arrivals"] <= 1.0
    assert "arrivals" in p.stdout


def _scan_reference(b, i: int) -> np.ndarray:
    """Env i's height scan from the scalar ``World.height``: SCAN_POINTS turned by the heading, less the ground."""
    from gaitforge.task.walk import SCAN_POINTS

    x, y, w, qx, qy, qz = b.state[i, b._iq], b.state[i, b._iq + 1], *b.state[i, b._iq + 3:b._iq + 7]
    heading = np.arctan2(2 * (qx * qy + w * qz), 1 - 2 * (qy * qy + qz * qz))
    c, s = np.cos(heading), np.sin(heading)
    return np.array([b.world.height(b.models[i], x + c * px - s * py, y + s * px + c * py) - b.ground[i]
                     for px, py in SCAN_POINTS])


@pytest.mark.parametrize("kind", ["rough", "slope", "steps"])
def test_the_height_scan_reads_the_terrain_around_the_torso(kind):
    """Set down 8 m out and turned 60 deg, a body's scan is the terrain's height at the scan points in its heading
    frame, less that under it: relief there, and it turns with the body.  Each episode's own terrain (a rough one
    is fresh per episode)."""
    b = make_batch(kind, sets=("task.height_scan=true",))
    b.reset_env(1)
    at = b._scan_at
    assert b.obs_size == at + 12
    for yaw in (0.0, np.radians(60.0)):
        b.reset_env(0)
        ux, uy = b.goal[0] / np.hypot(*b.goal[0])
        x, y = 8.0 * ux, 8.0 * uy
        b.state[0, b._iq:b._iq + 3] = [x, y, b.start_z[0] + b.world.height(b.models[0], x, y) + 0.02]
        b.state[0, b._iq + 3:b._iq + 7] = [np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)]
        r = b.step(np.zeros((b.n, b.nu)))
        scan = r.obs[0, at:]
        np.testing.assert_allclose(scan, _scan_reference(b, 0), atol=1e-6)
        assert np.abs(scan).max() > 0.005  # 8 m out every one of these worlds has relief
        np.testing.assert_array_equal(b.observe(slice(0, 1))[0, at:], scan)
    b.close()


def test_the_height_scan_only_adds_columns():
    """With the scan, the observation is the one without it plus 12 columns (zeros on flat ground), step for step."""
    plain, scanned = make_batch("flat"), make_batch("flat", sets=("task.height_scan=true",))
    for b in (plain, scanned):
        b.reset_env(0)
        b.reset_env(1)
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = rng.uniform(-1, 1, (plain.n, plain.nu))
        r0, r1 = plain.step(a), scanned.step(a)
        np.testing.assert_array_equal(r1.obs[:, :plain.obs_size], r0.obs)
        np.testing.assert_array_equal(r1.obs[:, plain.obs_size:], 0.0)
        np.testing.assert_array_equal(r1.values, r0.values)
    with pytest.raises(ValueError, match="observation.s size cannot change"):
        plain.set_task(scanned.task)
    plain.close()
    scanned.close()


@pytest.mark.parametrize("kind", ["rough", "slope", "steps", "water", "amphibious"])
def test_heights_rows_is_height_at_many_points(kind):
    b = make_batch(kind)
    b.reset_env(0)
    xy = np.random.default_rng(0).uniform(-40.0, 40.0, (200, 2))  # past the edges too
    got = b.world.heights_rows(b.world.terrain_data(b.models[0])[None], xy[None, :, 0], xy[None, :, 1])[0]
    np.testing.assert_allclose(got, [b.world.height(b.models[0], x, y) for x, y in xy], rtol=1e-6, atol=1e-7)
    b.close()


@pytest.mark.parametrize("setting, message", [
    ("task.height_scan=3", "task.height_scan=3: must be a bool"),
])
def test_bad_height_scan_is_one_line_and_exit_2(run_cli, tmp_path, setting, message):
    p = run_cli("train", "--preset", "tiny", "--set", setting, "--out", tmp_path / "r", "--no-progress", timeout=120)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr, p.stderr
    assert "task.height_scan" in p.stderr


def test_the_seed_task_refuses_the_height_scan(run_cli, tmp_path):
    p = run_cli("train", "--preset", "seed", "--set", "task.height_scan=true", "--out", tmp_path / "r", timeout=120)
    assert p.returncode == 2 and "task.height_scan" in p.stderr and "Traceback" not in p.stderr, p.stderr


def test_a_body_standing_still_on_the_slope_is_not_called_fallen_and_stays():
    """The default body set down 6 m up the default slope (grade 0.1), facing the goal uphill and pitched with the
    ground, holds itself on its PD servos at zero action for 10 s: the height and tilt rules, measured from the
    ground under it and world vertical, never call it fallen, and it creeps < 10 cm (MuJoCo's soft friction:
    5.4 cm measured, 8.6 cm after 20 s)."""
    import math

    from gaitforge.sim.batch import _FULL

    cfg = resolve(sets=["world.kind=slope"])
    task = replace(cfg.task_config(0), max_goal_angle=0.0, max_episode_steps=1000)
    b = GoalReachBatch([Genome.default()], cfg.body_config(), task, nthread=0, seed=0, textures=False,
                       world=cfg.world_model())
    b.reset_env(0)
    m, iq = b.models[0], b._iq
    u = b.goal[0] / np.hypot(*b.goal[0])
    x, y = 6.0 * u
    ground = b.world.height(m, x, y)
    assert ground == pytest.approx(0.1 * (6.0 - PAD_RADIUS), abs=0.01)
    yaw, pitch = math.atan2(u[1], u[0]), math.atan(0.1)  # heading uphill, nose up by the grade
    q = np.array([math.cos(yaw / 2) * math.cos(pitch / 2), math.sin(yaw / 2) * math.sin(pitch / 2),
                  -math.cos(yaw / 2) * math.sin(pitch / 2), math.sin(yaw / 2) * math.cos(pitch / 2)])
    b.state[0, iq:iq + 7] = [x, y, b.start_z[0] + ground, *q]
    b.state[0, b._iv:b._iv + b.nv] = 0.0
    mujoco.mj_setState(m, b._scratch, b.state[0], _FULL)
    mujoco.mj_kinematics(m, b._scratch)
    b.state[0, iq + 2] -= min(b._foot_clearance(0))  # the lowest foot on the slope
    start = b.state[0, iq:iq + 3].copy()
    for _ in range(250):
        r = b.step(np.zeros((1, b.nu)))
        assert not (r.fell[0] or r.terminated[0] or r.truncated[0])
        assert 0.95 < r.obs[0, 0] < 1.05  # torso height over the ground under it, a share of that at reset
    moved = b.state[0, iq:iq + 3] - start
    assert np.hypot(*moved[:2]) < 0.10 and abs(moved[2]) < 0.02
    qw, qx, qy, _ = b.state[0, iq + 3:iq + 7]
    assert math.degrees(math.acos(1 - 2 * (qx * qx + qy * qy))) == pytest.approx(5.7, abs=0.5)  # the grade's pitch
    b.close()
