"""The segmented plan: its segment-count gene read by rounding, one model layout at every count, folded segments that
neither touch nor move anything, the shared body checks at each count, and the GA and CMA-ES on its genomes."""

from __future__ import annotations

import json
import math

import mujoco
import numpy as np
import pytest

from gaitforge.body import genome as genome_mod
from gaitforge.body.builder import FOLDED_CONAFFINITY, FOLDED_MASS, BodyConfig, geom_name, total_mass
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.body.plan import get_plan, known_plans
from gaitforge.body.plans import segmented
from gaitforge.config import ConfigError
from gaitforge.evolve.cmaes import CMAES, CMAESConfig
from gaitforge.evolve.ga import GA, GAConfig
from gaitforge.run.config import resolve
from gaitforge.run.body_search import genome_problem
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.world.base import FOOT_TOL
from gaitforge.world.scene import build_model
from body_checks import check_evaluates_and_refuses, check_random_steps, check_standing_at_reset

PLAN = get_plan("segmented")
COUNT_ROW = segmented.SECTION_INDEX[segmented.COUNT_SECTION]
ACTUATIONS = ("joint_motor", "limb_torque", "pd_target", "muscle")


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def with_count(n: int, scales: np.ndarray | None = None) -> Genome:
    """A genome of n segments: the default body (or ``scales``) with the count gene at its range's centre 2^(n-2)."""
    s = np.ones(PLAN.genome_shape) if scales is None else np.array(scales)
    s[COUNT_ROW, 0] = 2.0 ** (n - 2)
    return Genome(s, PLAN)


def population() -> list[Genome]:
    """The default body at 1, 2 and 3 segments and a mutant of each (repaired)."""
    out = [with_count(n) for n in (1, 2, 3)]
    for n, seed in zip((1, 2, 3), (11, 12, 13)):
        mutant = sample_mutated_default(np.random.default_rng(seed), plan=PLAN)
        out.append(genome_mod.repair(with_count(n, mutant.scales)))
    assert [segmented.segment_count(g.scales) for g in out] == [1, 2, 3, 1, 2, 3]
    return out


def make_batch(genomes: list[Genome], seed: int = 0, sets: tuple[str, ...] = ()) -> GoalReachBatch:
    cfg = resolve(sets=["body.plan=segmented", *sets])
    return GoalReachBatch(genomes, cfg.body_config(), cfg.task_config(0), nthread=0, seed=seed, textures=False,
                          world=cfg.world_model())


def folded_geoms(model: mujoco.MjModel, genome: Genome) -> list[int]:
    return [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, geom_name(p))
            for p in PLAN.placement(genome.scales).folded]


def test_the_plan_is_known_and_sized():
    assert "segmented" in known_plans()
    assert PLAN.genome_shape == (6, 3) and len(PLAN.parts) == 17 and PLAN.action_size == 48
    assert len(PLAN.feet) == 6 and set(PLAN.fall_parts) == {"segment1", "segment2", "segment3", "head"}
    assert all(PLAN.parent[p] in PLAN.parts[:PLAN.parts.index(p)] for p in PLAN.parts[1:])  # parents first
    assert genome_mod.violations(Genome.default(PLAN)) == []
    assert segmented.segment_count(Genome.default(PLAN).scales) == 2


@pytest.mark.parametrize("sx, n", [(1 / 9, 1), (0.5, 1), (0.707, 1), (2 ** -0.5, 2), (0.708, 2), (1.0, 2),
                                   (1.414, 2), (2 ** 0.5, 3), (2.0, 3), (3.0, 3)])
def test_the_count_gene_is_read_by_rounding_its_log(sx, n):
    s = np.ones(PLAN.genome_shape)
    s[COUNT_ROW, 0] = sx
    assert segmented.segment_count(s) == n
    placed = PLAN.placement(s)
    assert len(placed.folded) == 5 * (3 - n)
    assert placed.folded == {p for k in segmented.SEGMENTS[n:] for p in (k,) + segmented.legs_of(k)}


def test_repair_makes_any_genome_valid_and_keeps_the_count_gene():
    rng = np.random.default_rng(0)
    low, high = PLAN.scale_bounds
    counts = set()
    for _ in range(300):
        wild = np.exp(rng.uniform(np.log(low / 3), np.log(high * 3), PLAN.genome_shape))
        fixed = genome_mod.repair(Genome(wild, PLAN))
        assert genome_mod.violations(fixed) == [], wild
        assert np.allclose(genome_mod.repair(fixed).scales, fixed.scales, rtol=0, atol=1e-9)
        # the count gene is only clipped into the bounds (any value is valid); its row's y and z go to 1
        assert fixed.scales[COUNT_ROW, 0] == np.clip(wild[COUNT_ROW, 0], low, high)
        assert fixed.scales[COUNT_ROW, 1] == fixed.scales[COUNT_ROW, 2] == 1.0
        counts.add(segmented.segment_count(fixed.scales))
    assert counts == {1, 2, 3}
    # every named constraint can be broken, each alone
    breaks = {"matching_leg_cross_section": ("upper_leg", 0, 1.5), "head_neck_within_segment_width": ("head", 0, 2.5),
              "segment_holds_legs": ("upper_leg", 1, 1 / 9), "segment_count_row_at_one": ("segment_count", 2, 2.0)}
    for name, (section, axis, value) in breaks.items():
        s = np.ones(PLAN.genome_shape)
        s[segmented.SECTION_INDEX[section], axis] = value
        if section == "upper_leg" and axis == 1:  # short legs under a wide segment: the segment nears the floor
            s[segmented.SECTION_INDEX["lower_leg"], 1] = 1 / 9
            s[segmented.SECTION_INDEX["segment"], [0, 2]] = 3.0
        assert genome_mod.violations(Genome(s, PLAN)) == [name], name
    s = np.ones(PLAN.genome_shape)
    s[COUNT_ROW, 0] = 3.5
    assert genome_mod.violations(Genome(s, PLAN)) == ["bounds"]


def test_one_model_layout_at_every_count_and_mass_of_the_unfolded_parts():
    """Every count, mutant and actuation compiles to the same sizes (the batch steps them together); the mass is the
    unfolded parts' (density x volume) plus FOLDED_MASS per folded part."""
    genomes = population()
    sizes = set()
    for actuation in ACTUATIONS:
        cfg = BodyConfig(plan="segmented", actuation=actuation)
        layouts = set()
        for g in genomes:
            m = build_model(g, cfg, textures=False)
            layouts.add((m.nq, m.nv, m.nu, m.na, m.nbody, m.njnt, m.ngeom, m.nsite, m.nsensor, m.nsensordata,
                         m.nmesh, m.nbvh, m.nbuffer, mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_INTEGRATION)))
            placed = PLAN.placement(g.scales)
            caps = PLAN.capsules(g.scales)
            unfolded = sum(caps[PLAN.part_section[p]].volume for p in PLAN.parts if p not in placed.folded)
            assert math.isclose(total_mass(m, PLAN), 1000.0 * unfolded + FOLDED_MASS * len(placed.folded),
                                rel_tol=1e-9)
            # folded: no contacts, invisible, hinges locked, no actuator reaches them
            ids = folded_geoms(m, g)
            assert np.all(m.geom_contype[ids] == 0) and np.all(m.geom_conaffinity[ids] == FOLDED_CONAFFINITY)
            assert not np.any(m.geom_contype & FOLDED_CONAFFINITY)  # no geom has the bit a folded one answers to
            assert np.all(m.geom_rgba[ids, 3] == 0.0) and np.all(m.geom_size[ids, 0] <= 1e-3)
            unfolded = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, geom_name(p)) for p in PLAN.parts
                        if p not in placed.folded]
            assert np.all(m.geom_contype[unfolded] == 1) and np.all(m.geom_rgba[unfolded, 3] == 1.0)
            folded_bodies = {m.geom_bodyid[i] for i in ids}
            folded_joints = [j for j in range(m.njnt) if m.jnt_bodyid[j] in folded_bodies]
            assert len(folded_joints) == 3 * len(ids)
            assert np.all(np.abs(m.jnt_range[folded_joints]) <= 1e-6)
            folded_dofs = set(m.jnt_dofadr[folded_joints])
            moving = [a for a in range(m.nu) if m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_JOINT
                      and m.jnt_dofadr[m.actuator_trnid[a, 0]] in folded_dofs]
            assert np.all(m.actuator_gear[moving] == 0.0)
        assert len(layouts) == 1, (actuation, layouts)
        sizes |= layouts
    n1, n2, n3 = (total_mass(build_model(with_count(n), textures=False, body=BodyConfig(plan="segmented")), PLAN)
                  for n in (1, 2, 3))
    assert 95 < n1 < 97 and 174 < n2 < 176 and 253 < n3 < 255  # kg: each segment and its legs ~79 kg
    assert math.isclose(n3 - n2, n2 - n1, rel_tol=1e-9)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_feet_on_the_floor_and_no_interpenetration_at_reset_at_every_count(n):
    """The reset noise on the spine's pitch hinges (+-0.02 rad) tips the segments behind them: the deepest foot sets
    the body's height and the others stand up to noise x spacing x (n - 1)^2 / 2 above the floor (the levers from each
    spine hinge to the rearmost feet, 1.5 and 0.5 spacings for three segments), plus FOOT_TOL for the leg hinges."""
    genomes = [g for g in population() if segmented.segment_count(g.scales) == n]
    b = make_batch(genomes)
    up_to = max(b.task.reset_noise * segmented.segment_spacing(PLAN.capsules(g.scales)) * (n - 1) ** 2 / 2
                for g in genomes) + FOOT_TOL
    check_standing_at_reset(b, feet_up_to=up_to)
    for i in range(b.n):  # the folded feet are observed off the floor
        assert not b.feet[i, 2 * n:].any()
    b.close()


def test_two_and_three_segments_stand_at_zero_action_and_one_falls():
    """PD targets about the rest pose hold the 2- and 3-segment bodies up for 10 s with no action; a body on one pair
    of legs pitches over within ~1 s (a legal genome that selection removes)."""
    genomes = population()
    b = make_batch(genomes)
    for i in range(b.n):
        b.reset_env(i)
    z0 = b.state[:, 1 + 2].copy()
    fell = np.zeros(b.n, dtype=bool)
    for _ in range(250):
        r = b.step(np.zeros((b.n, b.nu)))
        assert not r.unstable.any()
        fell |= r.terminated
    counts = np.array([segmented.segment_count(g.scales) for g in genomes])
    assert fell.tolist() == (counts == 1).tolist()
    assert np.all(b.state[counts > 1, 3] > 0.9 * z0[counts > 1]), b.state[:, 3] / z0
    b.close()


def test_1000_random_steps_stay_finite_at_every_count():
    b = make_batch(population(), seed=2)
    check_random_steps(b)
    b.close()


def test_folded_parts_touch_nothing_and_their_actions_change_nothing():
    """Over a random rollout no contact involves a folded geom, folded hinges stay locked and folded feet read 0; a
    second rollout whose actions differ only on the folded parts' actuators ends in the same state, bit for bit."""
    genomes = population()
    folded_cols = np.zeros((len(genomes), PLAN.action_size), dtype=bool)
    for i, g in enumerate(genomes):
        folded = PLAN.placement(g.scales).folded
        for k, part in enumerate(PLAN.actuated_parts):
            folded_cols[i, 3 * k:3 * k + 3] = part in folded
    runs = []
    for noise_seed in (1, 2):
        b = make_batch(genomes, seed=5)
        for i in range(b.n):
            b.reset_env(i)
        rng, noise = np.random.default_rng(0), np.random.default_rng(noise_seed)
        contacts_seen = 0
        for step in range(300):
            action = rng.uniform(-1, 1, (b.n, b.nu))
            action[folded_cols] = noise.uniform(-1, 1, int(folded_cols.sum()))
            r = b.step(action)
            assert not r.unstable.any()
            for i, g in enumerate(genomes):
                if step % 10:
                    continue
                m, d = b.models[i], b.data(i)
                ids = set(folded_geoms(m, g))
                contacts_seen += d.ncon
                assert not any(c.geom[0] in ids or c.geom[1] in ids for c in d.contact[:d.ncon]), (i, step)
                hinge_q = d.qpos[7:]
                locked = np.abs(m.jnt_range[1:, 1]) <= 1e-6
                # locked within 1 mrad (the soft limit gives a little to the reset's +-0.02 rad/s velocity noise)
                assert locked.sum() == 15 * (3 - segmented.segment_count(g.scales))
                assert np.abs(hinge_q[locked]).max(initial=0.0) < 1e-3, (i, step)
                n = segmented.segment_count(g.scales)
                assert not b.feet[i, 2 * n:].any(), (i, step)
            for i in np.flatnonzero(r.terminated | r.truncated):
                b.reset_env(i)
        assert contacts_seen > 0  # the unfolded feet did touch the floor
        runs.append(b.state.copy())
        b.close()
    assert np.array_equal(runs[0], runs[1])


def test_a_first_generation_does_not_diverge():
    """40 bodies as a run's first generation draws them, under random actions for 300 steps: no step diverges.  (A
    folded hinge kept its segment's spring, k up to ~7,000 N m/rad on the armature's 0.1 kg m^2 alone: 6 of these 40
    bodies, those of the widest segments, diverged within two steps, every episode.)"""
    rng = np.random.default_rng(0)
    genomes = [sample_mutated_default(rng, plan=PLAN) for _ in range(40)]
    b = make_batch(genomes, seed=1)
    for i in range(b.n):
        b.reset_env(i)
        m = b.models[i]
        folded = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, p) for p in PLAN.placement(genomes[i].scales).folded]
        assert not m.jnt_stiffness[np.isin(m.jnt_bodyid, folded)].any()
    arng = np.random.default_rng(2)
    for _ in range(300):
        r = b.step(arng.uniform(-1, 1, (b.n, b.nu)))
        assert not r.unstable.any(), np.flatnonzero(r.unstable)
        for i in np.flatnonzero(r.terminated | r.truncated):
            b.reset_env(i)
    b.close()


def test_tapered_segmented_is_refused_in_one_line():
    with pytest.raises(ConfigError, match="body.tapered=True: body plan 'segmented' has no tapered variant"):
        BodyConfig(plan="segmented", tapered=True)


@pytest.mark.parametrize("algorithm", ["ga", "cmaes"])
def test_the_ga_and_cmaes_search_the_count(algorithm):
    """Rewarding more segments, each algorithm's candidates stay valid and it moves from 2 segments to 3."""
    problem = genome_problem(PLAN)
    start = GA.start(GAConfig(), problem, 8, seed=3) if algorithm == "ga" else \
        CMAES.start(CMAESConfig(), problem, 8, seed=3)
    search = start
    best = []
    for _ in range(12):
        pop = search.ask()
        assert all(genome_mod.violations(Genome(c.x, PLAN)) == [] for c in pop)
        counts = np.array([segmented.segment_count(c.x) for c in pop], dtype=float)
        best.append(counts.max())
        # more segments first, then a larger count gene within the count (a slope towards the next one)
        search.tell(counts + 0.1 * np.log([c.x[COUNT_ROW, 0] for c in pop]))
    final = np.array([segmented.segment_count(c.x) for c in search.ask()])
    assert best[-1] == 3 and np.mean(final == 3) >= 0.5, (best, final)


@pytest.mark.slow
def test_a_segmented_run_trains_with_cmaes_evaluates_and_refuses_a_bad_genome(run_cli, one_line_error, tmp_path):
    out = tmp_path / "seg"
    run_cli("train", "--preset", "tiny", "--set", "body.plan=segmented", "--set", "search.algorithm=cmaes",
            "--out", out, "--no-progress", check=True, timeout=900)
    rows = [json.loads(line) for line in (out / "population.jsonl").read_text().splitlines()]
    assert len({r["generation"] for r in rows}) >= 3
    assert all(genome_mod.violations(Genome.from_dict(r["genome"])) == [] for r in rows)
    best = Genome.load(out / "best" / "genome.json")
    assert best.plan is PLAN and genome_mod.violations(best) == []
    bad = Genome.default(PLAN).to_dict()
    bad["sections"]["segment_count"] = [4.0, 1.0, 1.0]  # out of bounds: would be 4 segments
    check_evaluates_and_refuses(run_cli, one_line_error, out, bad, tmp_path)
