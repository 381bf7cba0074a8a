"""Every body plan passes the quadruped's body checks: valid default and repaired genomes, feet on the floor and
no interpenetration at reset, standing at zero action, 1000 stable random steps, an out-of-bounds genome refused
with exit 2, and a tiny run that trains, evaluates and renders."""

from __future__ import annotations

import re

import numpy as np
import pytest

from gaitforge.body import genome as genome_mod
from gaitforge.body.builder import BodyConfig
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.body.plan import get_plan, known_plans
from gaitforge.run.config import resolve
from gaitforge.sim.batch import GoalReachBatch
from body_checks import check_evaluates_and_refuses, check_random_steps, check_standing_at_reset

PLANS = ["quadruped", "hexapod", "biped"]


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def genomes(plan_name: str) -> list[Genome]:
    plan = get_plan(plan_name)
    return [Genome.default(plan)] + [sample_mutated_default(np.random.default_rng(s), plan=plan) for s in (1, 2)]


def make_batch(plan_name: str, seed: int = 0) -> GoalReachBatch:
    cfg = resolve(sets=[f"body.plan={plan_name}"])
    return GoalReachBatch(genomes(plan_name), cfg.body_config(), cfg.task_config(0), nthread=0, seed=seed,
                          textures=False, world=cfg.world_model())


def test_the_plans_are_found():
    assert set(PLANS) <= set(known_plans())


@pytest.mark.parametrize("name, sections, parts, actions", [
    ("quadruped", 8, 12, 33), ("hexapod", 10, 16, 45), ("biped", 5, 8, 21)])
def test_plan_sizes(name, sections, parts, actions):
    plan = get_plan(name)
    assert plan.genome_shape == (sections, 3) and len(plan.parts) == parts and plan.action_size == actions
    assert set(plan.feet) <= set(plan.parts) and set(plan.fall_parts) <= set(plan.parts)
    assert all(plan.parent[p] in plan.parts[:plan.parts.index(p)] for p in plan.parts[1:])  # parents first


@pytest.mark.parametrize("name", PLANS)
def test_default_is_valid_and_repair_makes_any_genome_valid(name):
    plan = get_plan(name)
    assert genome_mod.violations(Genome.default(plan)) == []
    rng = np.random.default_rng(0)
    low, high = plan.scale_bounds
    for _ in range(200):
        wild = Genome(np.exp(rng.uniform(np.log(low / 3), np.log(high * 3), plan.genome_shape)), plan)
        fixed = genome_mod.repair(wild)
        assert genome_mod.violations(fixed) == [], (name, wild.scales)
        # repair changes a valid genome by rounding at most
        assert np.allclose(genome_mod.repair(fixed).scales, fixed.scales, rtol=0, atol=1e-9)
    # each named constraint can be broken: a genome with a scale out of bounds names 'bounds'
    bad = np.ones(plan.genome_shape)
    bad[0, 0] = high * 2
    assert genome_mod.violations(Genome(bad, plan))[0] == "bounds"


@pytest.mark.parametrize("name", PLANS)
def test_feet_on_the_floor_and_no_interpenetration_at_reset(name):
    b = make_batch(name)
    # the reset noise (+-0.02 rad on every hinge) lifts some feet a few mm: up to ~1.5 cm for the biped's long
    # horizontal feet at the end of three hinges
    check_standing_at_reset(b, feet_up_to=0.015 if name == "biped" else None)
    b.close()


@pytest.mark.parametrize("name", PLANS)
def test_stands_at_zero_action(name):
    """PD targets about the rest pose hold every plan's default body up for 10 s with no action, and the mutants
    of the plans that stand on four legs or more (a biped balances on two feet: some mutants fall)."""
    b = make_batch(name)
    if name == "biped":
        b.close()
        cfg = resolve(sets=[f"body.plan={name}"])
        b = GoalReachBatch(genomes(name)[:1], cfg.body_config(), cfg.task_config(0), nthread=0, seed=0,
                           textures=False, world=cfg.world_model())
    for i in range(b.n):
        b.reset_env(i)
    z0 = np.array([b.data(i).qpos[2] for i in range(b.n)])
    for _ in range(250):
        r = b.step(np.zeros((b.n, b.nu)))
        assert not (r.terminated.any() or r.unstable.any()), name
    z = np.array([b.data(i).qpos[2] for i in range(b.n)])
    assert np.all(z > 0.9 * z0), (name, z / z0)
    b.close()


@pytest.mark.parametrize("name", PLANS)
def test_1000_random_steps_stay_finite(name):
    b = make_batch(name, seed=2)
    check_random_steps(b)
    b.close()


@pytest.mark.parametrize("name", ["hexapod", "biped"])
@pytest.mark.slow
def test_a_plan_trains_evaluates_and_refuses_a_bad_genome(run_cli, one_line_error, tmp_path, name):
    out = tmp_path / name
    run_cli("train", "--preset", "tiny", "--set", f"body.plan={name}", "--out", out, "--no-progress", check=True,
            timeout=900)
    best = Genome.load(out / "best" / "genome.json")
    assert best.plan is get_plan(name) and genome_mod.violations(best) == []
    bad = Genome.default(get_plan(name)).to_dict()
    first = next(iter(bad["sections"]))
    bad["sections"][first] = [10.0, 1.0, 1.0]
    check_evaluates_and_refuses(run_cli, one_line_error, out, bad, tmp_path)
    # a genome of another plan does not fit this run's policy
    (tmp_path / "quad.json").write_text(Genome.default().to_json())
    p = run_cli("eval", out, "--body", tmp_path / "quad.json", "--episodes", "1", timeout=300)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr


@pytest.mark.parametrize("name, why", [
    ("no_such_module:PLAN", "cannot load it: ModuleNotFoundError"),
    ("gaitforge.body.plan:JOINT_AXES", "a tuple, not a BodyPlan"),
])
def test_a_plan_from_outside_the_package_that_is_not_one_is_refused_in_one_line(name, why):
    with pytest.raises(ValueError, match="^" + re.escape(f"body.plan='{name}': body plan '{name}': {why}")):
        BodyConfig(plan=name)


@pytest.mark.parametrize("name", PLANS)
def test_the_left_right_mirror_pairs_sides_and_is_its_own_inverse(name):
    """Hinges and feet swap with their other side's, midline parts keep theirs; a roll or a yaw changes sign,
    a pitch does not; mirroring twice is the identity."""
    from dataclasses import replace

    plan = get_plan(name)
    perm, sign = plan.joint_mirror()
    assert sorted(perm) == list(range(plan.n_joints))
    np.testing.assert_array_equal(perm[perm], np.arange(plan.n_joints))
    np.testing.assert_array_equal(sign * sign[perm], np.ones(plan.n_joints))
    assert list(sign[:3]) == [-1.0, 1.0, -1.0]
    for p in plan.actuated_parts:
        other = plan.mirror_part(p)
        assert (other == p) is ("left" not in p and "right" not in p)
        assert other.replace("right", "left") == p.replace("right", "left")
    feet = plan.feet_mirror()
    assert [plan.feet[k] for k in feet] == [plan.mirror_part(f) for f in plan.feet]
    one_sided = replace(plan, sections=(*plan.sections[:-1], "left_" + plan.sections[-1]))
    with pytest.raises(ValueError, match="no left-right mirror"):
        one_sided.joint_mirror()
