"""The walking task: observation layout, reward terms, health rules, and exploits that must not pay."""

import math
from pathlib import Path

import numpy as np
import pytest

from gaitforge.body.builder import BodyConfig
from gaitforge.body.genome import Genome, repair
from gaitforge.run.config import resolve
from gaitforge.sim.batch import GoalReachBatch
from gaitforge.task import walk
from gaitforge.task.common import EnvArrays, StepOut
from gaitforge.body.plan import get_plan
from gaitforge.world.arena import enclosing

QUADRUPED = get_plan("quadruped")

CFG = resolve("default")
BODY = CFG.body_config()
LESSON0 = CFG.task_config(0)


def _batch(genomes, task=LESSON0, seed=0, arena=None):
    return GoalReachBatch(genomes, BODY, task, nthread=0, seed=seed, arena=arena)


def test_observation_structure_tiles_the_vector():
    spans = sorted((s.start, s.stop) for s in walk.observation_structure(QUADRUPED).values())
    assert spans[0][0] == 0 and spans[-1][1] == walk.observation_size(QUADRUPED) == 140
    assert all(a[1] == b[0] for a, b in zip(spans, spans[1:]))


def test_reset_observation_is_egocentric():
    from dataclasses import replace

    task = replace(LESSON0, max_goal_angle=90.0, reset_noise=0.0)
    b = _batch([Genome.default()], task, seed=4)
    obs = b.reset_env(0)
    S = walk.observation_structure(QUADRUPED)
    assert obs.shape == (140,) and obs.dtype == np.float32
    assert obs[S["height"]][0] == pytest.approx(1.0)
    np.testing.assert_allclose(obs[S["gravity"]], [0, 0, -1], atol=1e-6)
    np.testing.assert_allclose(obs[S["velocity"]], 0, atol=1e-9)
    assert obs[S["goal_distance"]][0] == pytest.approx(15.0, rel=1e-6)
    bearing = math.atan2(b.goal[0, 1], b.goal[0, 0])  # the body faces +x at reset
    np.testing.assert_allclose(obs[S["goal_bearing"]], [math.sin(bearing), math.cos(bearing)], atol=1e-6)
    np.testing.assert_allclose(obs[S["last_action"]], 0)
    np.testing.assert_allclose(obs[S["genome"]], 1 / 3, atol=1e-6)  # scale 1 on [1/9, 3] in log scale
    # world x and y appear nowhere: the same pose shifted gives the same observation
    b.state[0, 1:3] += [7.0, -3.0]
    b.goal[0] += [7.0, -3.0]
    np.testing.assert_allclose(b.observe()[0], obs, atol=1e-5)


def test_genome_features_span_the_bounds():
    lo, hi = np.full((8, 3), 1 / 9), np.full((8, 3), 3.0)
    np.testing.assert_allclose(walk.genome_features(Genome(lo)), -1)
    np.testing.assert_allclose(walk.genome_features(Genome(hi)), 1)


def test_reward_is_the_sum_of_its_weighted_terms_and_the_walk_term_is_crawlers():
    """Every term by its formula (module docstring), under random actions."""
    rng = np.random.default_rng(0)
    b = _batch([Genome.default()] * 3)
    for i in range(3):
        b.reset_env(i)
    weights = dict(LESSON0.rewards)
    dt = LESSON0.frame_skip * 0.01
    for _ in range(60):
        xy0 = b.state[:, 1:3].copy()
        a = rng.uniform(-1, 1, (3, 33))
        r = b.step(a)
        np.testing.assert_allclose(r.reward, sum(r.terms.values()), rtol=1e-12, atol=1e-12)
        assert set(r.terms) == set(walk.reward_terms())
        for i in range(3):
            if r.unstable[i]:
                continue
            xy = b.state[i, 1:3]
            v = (xy - xy0[i]) / dt
            g = b.goal[i] - xy
            u = g / np.linalg.norm(g)
            err = min(np.linalg.norm(v - LESSON0.target_speed * u), LESSON0.target_speed) / LESSON0.target_speed
            w, x, y, z = b.state[i, 4:8]
            fwd = np.array([1 - 2 * (y * y + z * z), 2 * (x * y + w * z)])
            facing = (fwd @ u / np.linalg.norm(fwd) + 1) / 2
            assert r.terms["walk"][i] == pytest.approx(weights["walk"] * (1 - err ** 2) ** 2 * facing, abs=1e-9)
            away = max(0.0, -float(v @ u)) / LESSON0.target_speed
            assert r.terms["retreat"][i] == pytest.approx(-weights["retreat"] * away, abs=1e-9)
            assert r.terms["action"][i] == pytest.approx(-weights["action"] * np.mean(np.clip(a[i], -1, 1) ** 2))
            assert r.terms["fall"][i] == (-weights["fall"] if r.fell[i] else 0.0)
            assert 0.0 <= r.terms["walk"][i] <= weights["walk"]
        for i in np.flatnonzero(r.terminated | r.truncated):
            b.reset_env(i)


def test_a_tilted_or_sunken_torso_is_unhealthy():
    b = _batch([Genome.default()] * 3)
    for i in range(3):
        b.reset_env(i)
    tilt = math.radians(LESSON0.max_tilt_deg + 5)
    b.state[1, 4:8] = [math.cos(tilt / 2), math.sin(tilt / 2), 0, 0]  # rolled past the limit
    b.start_z[2] /= LESSON0.min_height_frac - 0.1  # its reset height, as if it had stood that much higher
    r = b.step(np.zeros((3, 33)))
    assert list(r.fell) == [False, True, True] and list(r.terminated) == [False, True, True]
    assert r.terms["fall"][1] == -dict(LESSON0.rewards)["fall"]


def test_a_diverged_simulation_costs_a_fall_and_pays_nothing_else():
    """Breaking the physics must not beat trying: the step that diverges (truncating the episode) costs the fall
    weight, every other term 0 (a segmented population once bred bodies that diverged at once, scoring 0)."""
    b = GoalReachBatch([Genome.default()], BodyConfig(actuation="joint_motor", torque_multiplier=1e7), LESSON0,
                       nthread=0, seed=0)
    b.reset_env(0)
    rng = np.random.default_rng(0)
    for _ in range(50):
        r = b.step(rng.uniform(-1, 1, (1, 33)))
        if r.unstable[0]:
            break
    assert r.unstable[0] and r.truncated[0] and not r.terminated[0] and not r.fell[0]
    assert r.terms["fall"][0] == -dict(LESSON0.rewards)["fall"] == r.reward[0]
    assert all(v[0] == 0.0 for k, v in r.terms.items() if k != "fall")


def test_zero_action_stands():
    """PD servos and springs hold every body of these up for a whole lesson-0 episode at zero action."""
    rng = np.random.default_rng(2)
    genomes = [Genome.default(), repair(Genome(np.exp(rng.normal(0, 0.35, (8, 3)))))]
    b = _batch(genomes)
    for i in range(2):
        b.reset_env(i)
    low = np.ones(2)
    for _ in range(LESSON0.max_episode_steps - 1):
        r = b.step(np.zeros((2, 33)))
        assert not r.terminated.any() and not r.truncated.any()
        low = np.minimum(low, b.state[:, 3] / b.start_z)
    assert low.min() > 0.9


# --------------------------------------------------------------------------- exploits

def _kernel_values(path, task=LESSON0, goal=(15.0, 0.0), yaw=0.0, roll=None):
    """The compiled kernel's values (T, 1 + terms) of a torso moved along ``path`` ((T + 1, 2) m, one point per
    control step), upright, or rolled about its forward axis by ``roll`` (T,) rad."""
    n = len(path) - 1
    qpos = np.zeros((n, 7))
    qpos[:, :2], qpos[:, 2] = path[1:], 0.5
    if roll is None:
        qpos[:, 3], qpos[:, 6] = math.cos(yaw / 2), math.sin(yaw / 2)
    else:
        qpos[:, 3], qpos[:, 4] = np.cos(roll / 2), np.sin(roll / 2)
    values, flags = np.zeros((n, 1 + len(walk.REWARD_TERMS))), np.zeros((n, 4), bool)
    none = np.zeros(0, dtype=np.int64)
    env = EnvArrays(qpos, np.zeros((n, 6)), np.ascontiguousarray(path[:-1]), np.zeros((n, 1)), none, none,
                    np.tile(np.asarray(goal, float), (n, 1)), np.zeros(n), np.zeros((n, 1)), np.zeros(n),
                    np.zeros(n, bool), np.zeros(n, np.int64), np.full(n, 0.5), np.zeros(n), np.zeros((n, 1)),
                    np.zeros((n, 0)), np.zeros((n, 0)))
    walk.step_outcome(env, walk.make_params(task, task.frame_skip * 0.01),
                      StepOut(np.zeros((n, 13), np.float32), values, flags))
    return values


_COL = {t: 1 + k for k, t in enumerate(walk.REWARD_TERMS)}


def _path_terms(path, task=LESSON0, goal=(15.0, 0.0), yaw=0.0):
    """The walk and retreat terms (weighted, per control step) of an upright torso moved along ``path``."""
    values = _kernel_values(path, task, goal, yaw)
    return values[:, _COL["walk"]], values[:, _COL["retreat"]]


def test_the_upright_term_costs_the_tilt_and_nothing_at_weight_0():
    """upright = -w sin^2(tilt): 0 level, -w/2 at 45 degrees; at its default weight 0 it adds nothing."""
    from dataclasses import replace

    tilt = np.radians([0.0, 20.0, 45.0, 49.0])
    path = np.stack([np.linspace(0, 0.1, 5), np.zeros(5)], axis=1)
    weighted = replace(LESSON0, rewards=LESSON0.rewards + (("upright", 2.0),))
    v = _kernel_values(path, weighted, roll=tilt)
    np.testing.assert_allclose(v[:, _COL["upright"]], -2.0 * np.sin(tilt) ** 2, atol=1e-12)
    assert v[2, _COL["upright"]] == pytest.approx(-1.0)
    off = _kernel_values(path, roll=tilt)
    assert (off[:, _COL["upright"]] == 0).all()
    others = [_COL[t] for t in walk.REWARD_TERMS if t != "upright"]
    np.testing.assert_allclose(off[:, 0], off[:, others].sum(axis=1), rtol=0, atol=1e-12)
    np.testing.assert_allclose(v[:, 0] - off[:, 0], v[:, _COL["upright"]], atol=1e-12)


def test_rocking_on_the_spot_does_not_pay():
    """A torso swinging to and fro at up to 1.9 m/s for 20 s (what a biped learned under the walk term alone):
    with the retreat term at 0 the walk term pays for every forward swing; with the default weights the
    swings cancel."""
    from dataclasses import replace

    t = np.arange(501) * LESSON0.frame_skip * 0.01
    path = np.stack([0.25 * np.sin(2 * np.pi * 1.2 * t), np.zeros_like(t)], axis=1)
    no_retreat = replace(LESSON0, rewards=tuple((k, 0.0 if k == "retreat" else w) for k, w in LESSON0.rewards))
    walked, _ = _path_terms(path, no_retreat)
    assert walked.sum() > 60  # the exploit, without the retreat term
    walked, retreat = _path_terms(path)
    assert walked.sum() + retreat.sum() < 1.0
    assert walked.sum() + retreat.sum() < 0.1 * ideal_walk_return(LESSON0)


@pytest.mark.parametrize("seed", range(6))
def test_walk_and_retreat_never_pay_more_than_the_distance_walked(seed):
    """For any torso path, the walk and retreat terms sum to at most 32/27 of the approach to the goal in units
    of v* dt (walk <= 32/27 v.g / v* per step; retreat costs 1.2 |v.g| / v*; and v.g dt never exceeds the
    step's decrease of the distance, the norm being convex)."""
    rng = np.random.default_rng(seed)
    dt = LESSON0.frame_skip * 0.01
    speed = rng.uniform(0.2, 3.0)
    velocity = rng.normal(0, speed, (400, 2)) + rng.uniform(-1, 1, 2) * speed  # jitter about a drift
    path = np.concatenate([np.zeros((1, 2)), np.cumsum(velocity * dt, axis=0)])
    goal = np.array([rng.uniform(3, 15), rng.uniform(-5, 5)])
    walked, retreat = _path_terms(path, goal=goal, yaw=rng.uniform(-np.pi, np.pi))
    approach = np.linalg.norm(goal - path[0]) - np.linalg.norm(goal - path[-1])
    bound = 32 / 27 * approach / (LESSON0.target_speed * dt)
    assert walked.sum() + retreat.sum() <= bound + 1e-9
    assert (walked >= 0).all() and (retreat <= 0).all()



def ideal_walk_return(task) -> float:
    """The return of walking straight in at the target speed, facing the goal: the task's best."""
    w = dict(task.rewards)
    steps = (task.goal_distance - task.goal_radius) / (task.target_speed * task.frame_skip * 0.01)
    return w["walk"] * steps + w["arrival"]


def _episodes(genome, policy, n, task=LESSON0, seed=0):
    """Returns and arrivals of n episodes of `policy(step, obs) -> (n, 33)` on n copies of genome."""
    b = _batch([genome] * n, task, seed=seed)
    obs = np.stack([b.reset_env(i) for i in range(n)])
    ret, done, reached = np.zeros(n), np.zeros(n, bool), np.zeros(n, bool)
    for t in range(task.max_episode_steps):
        r = b.step(policy(t, obs))
        obs = r.obs
        ret += np.where(done, 0.0, r.reward)
        reached |= r.reached & ~done
        done |= r.terminated | r.truncated
        if done.all():
            break
    return ret, reached


#: The walking study's best walker, committed with its policy (results/walking, docs/WALKING.md).
WALKER = Path(__file__).resolve().parents[2] / "results" / "walking" / "coevo-s0"


@pytest.fixture(scope="module")
def walking_return():
    """Mean return of the committed walker (its final policy, deterministic, on its best body) on lesson 0;
    it must also arrive."""
    from gaitforge.learn.policy import load_policy

    act = load_policy(WALKER / "best" / "policy.zip", WALKER / "best" / "vecnormalize.pkl")
    genome = Genome.load(WALKER / "best" / "genome.json")
    ret, reached = _episodes(genome, lambda t, o: np.stack([act(x) for x in o]), 4)
    assert reached.sum() >= 3, ret
    assert ret.mean() > 0.5 * ideal_walk_return(LESSON0)
    return float(ret.mean())


TALL = repair(Genome(np.array([[1, 1, 1]] * 4 + [[1, 3, 1]] * 4, dtype=float)))


@pytest.mark.parametrize("name", ["zero", "lunge_forward", "lunge_back", "random"])
def test_scripted_policies_do_not_pay(name, walking_return):
    rng = np.random.default_rng(1)
    push = np.zeros(33)
    push[[3 * k + 1 for k in range(3, 11)]] = 1.0  # every leg part's pitch hinge at its limit
    policies = {
        "zero": lambda t, o: np.zeros((len(o), 33)),
        "lunge_forward": lambda t, o: np.tile(push, (len(o), 1)),
        "lunge_back": lambda t, o: np.tile(-push, (len(o), 1)),
        "random": lambda t, o: rng.uniform(-1, 1, (len(o), 33)),
    }
    for genome in (Genome.default(), TALL):
        ret, reached = _episodes(genome, policies[name], 6)
        assert not reached.any()
        assert ret.max() < 0.1 * walking_return, (name, ret)


def test_an_optimised_stand_up_and_tip_over_does_not_pay(walking_return):
    """Cross-entropy search over constant actions against a tall body (what toppled onto its legs
    and banked the progress under the seed's reward): the best found earns under 10 % of a walk."""
    rng = np.random.default_rng(0)
    mean, std = np.zeros(33), np.full(33, 0.6)
    best = -np.inf
    for _ in range(4):
        cand = np.clip(mean + std * rng.standard_normal((24, 33)), -1, 1)
        ret, reached = _episodes(TALL, lambda t, o: cand, 24)
        assert not reached.any()
        best = max(best, ret.max())
        elite = cand[np.argsort(ret)[-6:]]
        mean, std = elite.mean(0), elite.std(0) + 0.05
    assert best < 0.1 * walking_return


@pytest.mark.parametrize("bearing_deg", [0.0, 75.0, -140.0, 180.0])
def test_a_goal_200_m_away_reads_as_a_training_goal_and_keeps_its_bearing(bearing_deg):
    """The observed distance of a far goal stays within what the training lessons' goals produce (their start
    distance at most, plus the radius a body may back off before it ends), and the bearing is the true one."""
    S = walk.observation_structure(QUADRUPED)
    seen = []  # observed goal distances over training lessons' episodes
    for lesson in range(len(CFG.lesson_list())):
        b = _batch([Genome.default()] * 4, CFG.task_config(lesson), seed=lesson)
        seen += [b.reset_env(i)[S["goal_distance"]][0] for i in range(b.n)]
    b = _batch([Genome.default()], CFG.task_config(4), seed=1, arena=enclosing(200.0))  # walls beyond the goal
    b.reset_env(0)
    a = math.radians(bearing_deg)
    obs = b.set_goal(0, b.state[0, 1:3] + 200.0 * np.array([math.cos(a), math.sin(a)]))
    assert b.goal_distance(0) == pytest.approx(200.0)
    assert min(seen) <= obs[S["goal_distance"]][0] <= max(seen)
    np.testing.assert_allclose(obs[S["goal_bearing"]], [math.sin(a), math.cos(a)], atol=1e-5)
    # walk-v1 (no bound) shows the raw 200 m: the policy never saw such a number
    from dataclasses import replace
    v1 = _batch([Genome.default()], replace(CFG.task_config(4), goal_obs_max=0.0), seed=1, arena=enclosing(200.0))
    v1.reset_env(0)
    assert v1.set_goal(0, v1.state[0, 1:3] + [200.0, 0.0])[S["goal_distance"]][0] == pytest.approx(200.0)


def test_the_walk_v1_preset_is_the_first_walking_task_and_default_bounds_the_goal_distance():
    v1 = resolve("walk-v1")
    assert v1.task.goal_obs_max == 0.0 and v1.drawn_bodies.count == 0
    assert CFG.task.goal_obs_max == max(les.distance for les in CFG.lesson_list())
    # everything else of walk-v1 is walk-v2's, the default before drawn bodies
    a, b = v1.to_dict(), resolve("walk-v2").to_dict()
    for d in (a, b):
        d["task"].pop("goal_obs_max")
        d.pop("drawn_bodies")
    assert a == b


def test_the_sway_and_bob_terms_cost_the_torso_rates_and_nothing_at_weight_0():
    """ang_vel_xy = -w (w_x^2 + w_y^2) and lin_vel_z = -w v_z^2 of the torso after each step; at their default
    weight 0 the reward is the plain task's, bit for bit."""
    from dataclasses import replace

    rng = np.random.default_rng(3)
    actions = rng.uniform(-1, 1, (40, 3, 33))
    weighted = replace(LESSON0, rewards=LESSON0.rewards + (("ang_vel_xy", 0.5), ("lin_vel_z", 2.0)))
    plain, costed = _batch([Genome.default()] * 3), _batch([Genome.default()] * 3, task=weighted)
    for b in (plain, costed):
        for i in range(3):
            b.reset_env(i)
    swayed = 0
    for a in actions:
        p, c = plain.step(a), costed.step(a)
        np.testing.assert_array_equal(c.obs, p.obs)  # the same physics: only the reward differs
        assert (p.terms["ang_vel_xy"] == 0).all() and (p.terms["lin_vel_z"] == 0).all()
        np.testing.assert_array_equal(p.reward, sum(v for k, v in p.terms.items() if k in walk.REWARD_TERMS))
        w = costed.state[:, costed._iv:costed._iv + 6]
        ok = ~c.unstable
        np.testing.assert_allclose(c.terms["ang_vel_xy"][ok], -0.5 * (w[ok, 3] ** 2 + w[ok, 4] ** 2), rtol=1e-12)
        np.testing.assert_allclose(c.terms["lin_vel_z"][ok], -2.0 * w[ok, 2] ** 2, rtol=1e-12)
        np.testing.assert_allclose(c.reward - p.reward, c.terms["ang_vel_xy"] + c.terms["lin_vel_z"], atol=1e-12)
        swayed += int((c.terms["ang_vel_xy"] < -1e-3).sum())
        if (p.terminated | p.truncated).any():
            break
    assert swayed > 10  # random actions rock the torso: the term is not idle


def test_a_run_with_a_history_resumes_bit_for_bit_and_its_policy_is_judged_and_exported_with_it(tmp_path, run_cli):
    """task.history 2: a killed run resumes bit for bit; eval and the ONNX export read the longer observation."""
    import json

    from kill_resume import killed_and_resumed

    from gaitforge.run.store import RunDir

    _, run = killed_and_resumed(tmp_path, "ga", "--set", "task.history=2")
    assert RunDir(run).config()["task"]["history"] == 2
    p = run_cli("eval", run, "--episodes", "2", "--json", tmp_path / "e.json", check=True, timeout=300)
    assert json.loads((tmp_path / "e.json").read_text())["episodes"] == 2, p.stdout
    run_cli("export", run, "--onnx", tmp_path / "p.onnx", check=True, timeout=300)
    table = {e["name"]: (e["start"], e["stop"]) for e in json.loads((tmp_path / "p.json").read_text())["observation"]}
    assert table["history"] == (140, 140 + 2 * 113)


def _mirror_env(b: GoalReachBatch, src: int, dst: int) -> None:
    """Env dst becomes env src's left-right mirror image (world y -> -y): the pose, velocities, goal, previous
    action and foot contacts mirrored, everything else copied."""
    jperm, jsign = b.plan.joint_mirror()
    iq, iv = b._iq, b._iv
    st = b.state[src].copy()
    q, v = st[iq:iq + b.nq], st[iv:iv + b.nv]
    q[[1, 4, 6]] *= -1.0  # y; the quaternion's x and z (w, x, y, z): the mirrored rotation
    q[7:] = jsign * b.state[src, iq + 7:iq + b.nq][jperm]
    v[[1, 3, 5]] *= -1.0  # v_y; the angular velocity's x and z (body frame)
    v[6:] = jsign * b.state[src, iv + 6:iv + b.nv][jperm]
    b.state[dst] = st
    b.goal[dst] = b.goal[src] * [1.0, -1.0]
    for k in ("dist", "start_dist", "start_z", "steps", "ground"):
        getattr(b, k)[dst] = getattr(b, k)[src]
    b.last_action[dst] = jsign * b.last_action[src][jperm]
    b.feet[dst] = b.feet[src][b.plan.feet_mirror()]
    if b._hist is not None:
        frame, frame_sign = _frame_mirror(b)
        b._hist[dst] = b._hist[src][:, frame] * frame_sign


def _frame_mirror(b: GoalReachBatch):
    perm, sign = walk.observation_mirror(b.plan)
    cols = walk.history_columns(b.plan)
    where = {int(c): k for k, c in enumerate(cols)}
    return np.array([where[int(perm[c])] for c in cols]), sign[cols]


@pytest.mark.parametrize("plan, history", [("quadruped", 0), ("quadruped", 2), ("hexapod", 0), ("biped", 0)])
def test_a_mirrored_body_observes_the_mirrored_observation_and_stays_mirrored(plan, history):
    """``observation_mirror`` is the physics' own: a random body walked 30 random steps, a second env set to its
    mirror image observes ``sign * obs[perm]``, and after 20 more steps, the second under the mirrored actions, it
    still does (to float rounding), while the unmirrored action moves it apart."""
    from dataclasses import replace

    from gaitforge.body.genome import sample_mutated_default

    p = get_plan(plan)
    cfg = resolve("biped" if plan == "biped" else "default", sets=[f"body.plan={plan}"])
    g = sample_mutated_default(np.random.default_rng(7), plan=p)
    task = replace(cfg.task_config(2), history=history)
    b = GoalReachBatch([g, g, g], cfg.body_config(), task, nthread=0, seed=4)
    for i in range(3):
        b.reset_env(i)
    perm, sign = walk.observation_mirror(p, history=history)
    jperm, jsign = p.joint_mirror()
    assert len(perm) == b.obs_size
    rng = np.random.default_rng(1)
    for _ in range(30):
        b.step(np.stack([rng.uniform(-1, 1, b.nu), np.zeros(b.nu), np.zeros(b.nu)]))
    _mirror_env(b, 0, 1)
    _mirror_env(b, 0, 2)
    o = b.observe()
    np.testing.assert_allclose(o[1], sign * o[0][perm], atol=1e-6)
    for _ in range(20):
        a = rng.uniform(-1, 1, b.nu)
        b.step(np.stack([a, jsign * a[jperm], a]))
    o = b.observe()
    np.testing.assert_allclose(o[1], sign * o[0][perm], atol=1e-4)
    assert np.abs(o[2] - sign * o[0][perm]).max() > 0.1
    assert np.abs(o[1] - o[0]).max() > 0.1  # an image, not a copy
    b.close()


def test_the_height_scans_mirror_swaps_its_points_at_y_and_minus_y():
    perm, sign = walk.observation_mirror(QUADRUPED, height_scan=True)
    at = walk.observation_size(QUADRUPED)
    pts = walk.SCAN_POINTS
    np.testing.assert_array_equal(pts[perm[at:] - at], pts * [1.0, -1.0])
    assert (sign[at:] == 1.0).all() and len(perm) == walk.observation_size(QUADRUPED, True)
