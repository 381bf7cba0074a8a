"""GoalReachEnv: API checkers, observation layout, reward bookkeeping, episode ends, physics sanity (the seed's task,
whose rules are the simplest to check by hand, unless a test says otherwise)."""

from __future__ import annotations

import warnings

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import gaitforge
from gaitforge.body.builder import BodyConfig, peak_torques
from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.sim.gym_env import GoalReachEnv
from gaitforge.task import seed_goal
from gaitforge.task.seed_goal import SeedGoalConfig
from gaitforge.body.plan import get_plan

QUADRUPED = get_plan("quadruped")

IQ = 1  # full-physics state layout: time, qpos, qvel, ...
MUTANT = sample_mutated_default(np.random.default_rng(42))
_LESSON = ("goal_distance", "max_goal_angle", "goal_radius", "max_episode_steps", "frame_skip")


def seed_env(genome=None, actuation="joint_motor", torque_multiplier=250.0, task=None, body=None, **kw):
    """A GoalReachEnv of the seed's task (its defaults, or ``task``) and body (``actuation``, T, or ``body``); the
    lesson's and episode's settings (``_LESSON``) as keywords, the env's own (seed, render_mode, ...) too."""
    task = task or SeedGoalConfig(**{k: kw.pop(k) for k in _LESSON if k in kw})
    body = body or BodyConfig(actuation=actuation, torque_multiplier=torque_multiplier)
    return GoalReachEnv(task=task, body=body, genome=genome, **kw)


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def _qpos(env):
    b = env.backend
    return b.state[0, IQ:IQ + b.nq]


def _qvel(env):
    b = env.backend
    return b.state[0, IQ + b.nq:IQ + b.nq + b.nv]


def _flip(env, height: float) -> None:
    """Put the body on its back (rolled 180 deg about x), torso at `height`, at rest."""
    q = _qpos(env)
    q[2] = height
    q[3:7] = [0.0, 1.0, 0.0, 0.0]
    _qvel(env)[:] = 0.0


# --------------------------------------------------------------------------- API checkers

def test_gymnasium_check_env_passes():
    from gymnasium.utils.env_checker import check_env

    env = gym.make(gaitforge.ENV_ID).unwrapped
    assert isinstance(env, GoalReachEnv)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)  # includes a render check in rgb_array mode (headless GL)
    # the only complaints allowed: the observation Box is unbounded, by design
    others = [str(w.message) for w in caught if "infinity" not in str(w.message)]
    assert others == []
    env.close()


def test_sb3_check_env_passes():
    from stable_baselines3.common.env_checker import check_env

    env = gym.make(gaitforge.ENV_ID).unwrapped
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env, warn=True)
    assert [str(w.message) for w in caught] == []
    env.close()


def test_render_rgb_array_frame():
    env = seed_env(render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # not a blank image
    env.close()
    assert seed_env().render() is None
    with pytest.raises(ValueError):
        seed_env(render_mode="human")


# --------------------------------------------------------------------------- observation layout

def test_observation_structure_tiles_the_observation():
    assert seed_goal.observation_size(QUADRUPED) == 92 and QUADRUPED.action_size == 33
    env = seed_env()
    assert env.observation_space.shape == (92,) and env.action_space.shape == (33,)
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    covered = np.zeros(92, dtype=int)
    stop = 0
    for name, sl in seed_goal.observation_structure(QUADRUPED).items():
        assert sl.start == stop, name  # contiguous, in order
        covered[sl] += 1
        stop = sl.stop
    assert stop == 92 and np.all(covered == 1)
    assert seed_goal.observation_structure(QUADRUPED)["joint_pos"].stop - seed_goal.observation_structure(QUADRUPED)["joint_pos"].start == 33
    env.close()


def test_observation_contents_match_the_physics_state():
    env = seed_env(genome=MUTANT, seed=3, max_goal_angle=30.0)
    obs, info = env.reset()
    rng = np.random.default_rng(0)
    O = seed_goal.observation_structure(QUADRUPED)
    for _ in range(30):
        obs, _, term, trunc, info = env.step(rng.uniform(-1, 1, 33).astype(np.float32))
        if term or trunc:
            obs, info = env.reset()
        d = env.backend.data(0)
        torso = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        np.testing.assert_allclose(obs[O["torso_pos"]], d.qpos[0:3], rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(obs[O["torso_pos"]], d.xpos[torso], rtol=1e-5, atol=1e-5)
        R = d.xmat[torso].reshape(3, 3)
        np.testing.assert_allclose(obs[O["forward"]], R[:, 0], atol=1e-5)
        np.testing.assert_allclose(obs[O["up"]], R[:, 2], atol=1e-5)
        np.testing.assert_allclose(obs[O["torso_angvel"]], d.qvel[3:6], rtol=1e-5, atol=1e-5)
        np.testing.assert_allclose(obs[O["joint_pos"]], d.qpos[7:], rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(obs[O["joint_vel"]], d.qvel[6:], rtol=1e-5, atol=1e-5)
        goal = env.backend.goal[0]
        np.testing.assert_allclose(obs[O["goal_pos"]], [goal[0], goal[1], 0.0], rtol=1e-6)
        delta = goal - d.qpos[0:2]
        assert obs[O["goal_dist"]][0] == pytest.approx(np.linalg.norm(delta), rel=1e-5)
        assert obs[O["goal_dist"]][0] == pytest.approx(info["distance"], rel=1e-5)
        np.testing.assert_allclose(obs[O["goal_dir"]][:2], delta / np.linalg.norm(delta), atol=1e-5)
        assert obs[O["goal_dir"]][2] == 0.0
        assert set(np.unique(obs[O["foot_contact"]])) <= {0.0, 1.0}
    env.close()


def test_goal_is_placed_at_the_lesson_distance_and_angle():
    env = seed_env(goal_distance=25.0, max_goal_angle=10.0)
    angles = []
    for s in range(40):
        obs, info = env.reset(seed=s)
        start = _qpos(env)[0:2]
        assert info["distance"] == pytest.approx(25.0, abs=1e-9)
        assert np.linalg.norm(info["goal"] - start) == pytest.approx(25.0, abs=1e-9)
        angles.append(np.degrees(np.arctan2(*(info["goal"] - start)[::-1])))
    assert max(np.abs(angles)) <= 10.0 and np.ptp(angles) > 5.0
    env.close()


@pytest.mark.parametrize("genome", [Genome.default(), MUTANT], ids=["default", "mutant"])
def test_first_observation_reports_the_feet_on_the_floor(genome):
    """At reset the body stands on its four feet (they touch the floor, distance 0): the first
    observation must say so, like every later one."""
    env = seed_env(genome=genome, seed=0)
    obs, _ = env.reset()
    np.testing.assert_array_equal(obs[seed_goal.observation_structure(QUADRUPED)["foot_contact"]], [1, 1, 1, 1])
    env.close()


def test_feet_touch_the_floor_when_standing():
    env = seed_env(seed=0)
    env.reset()
    obs, *_ = env.step(np.zeros(33))
    np.testing.assert_array_equal(obs[seed_goal.observation_structure(QUADRUPED)["foot_contact"]], [1, 1, 1, 1])
    # on its back, high in the air: no foot touches
    _flip(env, 5.0)
    obs, *_ = env.step(np.zeros(33))
    np.testing.assert_array_equal(obs[seed_goal.observation_structure(QUADRUPED)["foot_contact"]], [0, 0, 0, 0])
    env.close()


# --------------------------------------------------------------------------- reward bookkeeping

@pytest.mark.parametrize("actuation", ["joint_motor", "limb_torque"])
@pytest.mark.parametrize("genome", [Genome.default(), MUTANT], ids=["default", "mutant"])
def test_reward_is_the_sum_of_its_terms_and_finite(actuation, genome):
    env = seed_env(genome=genome, actuation=actuation, seed=1, max_episode_steps=120)
    cfg = env.task_cfg
    assert cfg.progress_scale > 0 and cfg.torque_cost > 0 and cfg.fall_penalty > 0
    obs, info = env.reset()
    prev = info["distance"]
    rng = np.random.default_rng(7)
    ends = 0
    ret = 0.0
    for _ in range(300):
        a = rng.uniform(-1.3, 1.3, 33)  # partly out of range: clipped
        obs, r, term, trunc, info = env.step(a)
        assert obs.shape == (92,) and obs.dtype == np.float32
        assert np.all(np.isfinite(obs)) and np.isfinite(r)
        terms = info["reward_terms"]
        assert set(terms) == set(seed_goal.REWARD_TERMS)
        assert r == pytest.approx(sum(terms.values()), abs=1e-9)
        ret += r
        assert info["episode_return"] == pytest.approx(ret, abs=1e-6)
        assert terms["torque"] == pytest.approx(-cfg.torque_cost * np.mean(np.clip(a, -1, 1) ** 2), rel=1e-9)
        if not info["unstable"]:
            assert terms["progress"] == pytest.approx(cfg.progress_scale * (prev - info["distance"]), abs=1e-9)
        assert terms["fall"] in (0.0, -cfg.fall_penalty) and terms["goal"] in (0.0, cfg.goal_bonus)
        assert (terms["fall"] == -cfg.fall_penalty) == info["fell"]
        assert term == (info["fell"] or info["reached_goal"])
        prev = info["distance"]
        if term or trunc:
            ends += 1
            obs, info = env.reset()
            prev = info["distance"]
            ret = 0.0
    assert ends >= 2  # random flailing ends episodes (falls, or the 120-step limit)
    env.close()


# --------------------------------------------------------------------------- determinism

def _trajectory(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append(obs)
        if term or trunc:
            out.append(env.reset()[0])
    return np.stack(out)


def test_same_seed_same_trajectory_bitwise():
    actions = np.random.default_rng(0).uniform(-1, 1, (200, 33)).astype(np.float32)
    e1, e2 = seed_env(genome=MUTANT), seed_env(genome=MUTANT)
    t1 = _trajectory(e1, 123, actions)
    t2 = _trajectory(e2, 123, actions)
    assert t1.shape[0] >= 201
    assert np.array_equal(t1, t2)
    # the same env, reseeded, replays it too
    assert np.array_equal(_trajectory(e1, 123, actions), t1)
    # a different seed: different reset noise, a different trajectory
    t3 = _trajectory(e2, 124, actions)
    assert not np.array_equal(t3[0], t1[0])
    assert not np.array_equal(t3[:50], t1[:50])
    # seed in the constructor equals seed at reset
    e3 = seed_env(genome=MUTANT, seed=123)
    assert np.array_equal(e3.reset()[0], t1[0])
    for e in (e1, e2, e3):
        e.close()


def test_reset_noise_is_what_makes_seeds_differ():
    task = SeedGoalConfig(reset_noise=0.0)
    e = seed_env(task=task)
    o1, _ = e.reset(seed=1)
    o2, _ = e.reset(seed=2)
    assert np.array_equal(o1, o2)
    np.testing.assert_array_equal(o1[seed_goal.observation_structure(QUADRUPED)["joint_pos"]], 0.0)
    e.close()
    e = seed_env()  # reset_noise 0.02 by default
    o1, _ = e.reset(seed=1)
    q = o1[seed_goal.observation_structure(QUADRUPED)["joint_pos"]]
    assert 0 < np.abs(q).max() <= 0.02 + 1e-7
    e.close()


# --------------------------------------------------------------------------- episode ends

def test_goal_inside_the_radius_ends_the_first_step_with_the_bonus():
    env = seed_env(goal_distance=2.0, goal_radius=6.0, seed=0)
    obs, info = env.reset()
    obs, r, term, trunc, info = env.step(np.zeros(33))
    assert term and not trunc
    assert info["reached_goal"] and not info["fell"]
    bonus = env.task_cfg.goal_bonus
    assert bonus > 0 and info["reward_terms"]["goal"] == bonus
    assert r == pytest.approx(bonus + info["reward_terms"]["progress"] + info["reward_terms"]["torque"], abs=1e-9)
    env.close()
    # custom bonus
    env = seed_env(task=SeedGoalConfig(goal_distance=1.0, goal_radius=3.0, goal_bonus=7.5))
    env.reset(seed=0)
    _, _, term, _, info = env.step(np.zeros(33))
    assert term and info["reward_terms"]["goal"] == 7.5
    env.close()
    # a goal outside the radius: no bonus
    env = seed_env(goal_distance=6.5, goal_radius=6.0)
    env.reset(seed=0)
    _, _, term, _, info = env.step(np.zeros(33))
    assert not term and info["reward_terms"]["goal"] == 0.0
    env.close()


@pytest.mark.parametrize("actuation", ["joint_motor", "limb_torque"])
def test_body_dropped_on_its_back_falls_with_the_penalty(actuation):
    env = seed_env(actuation=actuation, seed=0)
    env.reset()
    _flip(env, 1.2)
    for k in range(50):
        obs, r, term, trunc, info = env.step(np.zeros(33))
        if term or trunc:
            break
    assert term and not trunc, k
    assert info["fell"] and not info["reached_goal"] and not info["unstable"]
    assert env.task_cfg.fall_penalty > 0 and info["reward_terms"]["fall"] == -env.task_cfg.fall_penalty
    assert r == pytest.approx(sum(info["reward_terms"].values()), abs=1e-9)
    assert 5 <= k < 50  # it had to drop first: no fall before it reached the floor
    env.close()


def test_a_fall_on_arrival_counts_as_a_fall_without_the_bonus():
    env = seed_env(goal_distance=1.0, goal_radius=6.0, seed=0)
    env.reset()
    _flip(env, 0.5)  # on its back, torso touching the floor, inside the goal radius
    _, r, term, _, info = env.step(np.zeros(33))
    assert term and info["fell"] and not info["reached_goal"]
    assert info["reward_terms"]["goal"] == 0.0 and info["reward_terms"]["fall"] == -env.task_cfg.fall_penalty
    env.close()


def test_time_limit_truncates():
    env = seed_env(max_episode_steps=5, seed=0)
    env.reset()
    for k in range(5):
        _, _, term, trunc, info = env.step(np.zeros(33))
        assert not term
        assert trunc == (k == 4)
    assert not info["unstable"]
    env.close()


# --------------------------------------------------------------------------- physics sanity

@pytest.mark.parametrize("actuation", ["joint_motor", "limb_torque"])
def test_actions_move_the_joints(actuation):
    def run(action):
        env = seed_env(actuation=actuation, seed=5, task=SeedGoalConfig(reset_noise=0.0))
        env.reset()
        for _ in range(10):
            obs, *_ = env.step(action)
        env.close()
        return obs[seed_goal.observation_structure(QUADRUPED)["joint_pos"]]

    still = run(np.zeros(33))
    pushed = run(np.full(33, 0.3))
    rand = run(np.random.default_rng(0).uniform(-1, 1, 33))
    assert np.abs(pushed - still).max() > 0.3  # rad, after 0.4 s
    assert np.abs(rand - still).max() > 0.3
    assert np.median(np.abs(pushed - still)) > 0.02  # most joints moved, not just one


def _angular_momentum(env):
    d = env.backend.data(0)
    mujoco.mj_subtreeVel(env.model, d)
    return d.subtree_angmom[mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_BODY, "torso")].copy()


def test_limb_torque_is_external_and_joint_motors_are_internal():
    """High in the air, joint motors cannot change the body's angular momentum; limb torques do.

    RK4 so that the integrator conserves momentum well enough to tell the two apart.
    """
    a = np.full(33, 0.2)
    L = {}
    for act in ("joint_motor", "limb_torque"):
        env = seed_env(actuation=act, task=SeedGoalConfig(reset_noise=0.0))
        env.reset(seed=0)
        env.model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
        _qpos(env)[2] = 100.0
        assert np.linalg.norm(_angular_momentum(env)) < 1e-9
        hist = []
        for _ in range(10):
            _, _, term, trunc, info = env.step(a)
            assert not (term or trunc)
            hist.append(_angular_momentum(env))
        L[act] = np.array(hist)
        if act == "limb_torque":
            # at rest every part's frame is world-aligned: the net torque is 0.2 * sum of peaks per axis,
            # and after one control step (0.04 s) the body holds that impulse
            tau = 0.2 * sum(peak_torques(Genome.default(), env.body_cfg).values())
            # (the parts turn a little during those 0.04 s, which tilts the torque)
            np.testing.assert_allclose(L[act][0], np.full(3, tau * env.dt), rtol=0.1)
            assert np.linalg.norm(L[act][0]) == pytest.approx(np.sqrt(3) * tau * env.dt, rel=0.02)
        env.close()
    jm = np.linalg.norm(L["joint_motor"], axis=1)
    lt = np.linalg.norm(L["limb_torque"], axis=1)
    assert jm.max() < 1.0  # kg m^2/s: conserved up to integration error
    assert lt[-1] > 50 * jm.max()
    assert np.all(np.diff(lt) > 0)  # a constant external torque keeps adding spin


# --------------------------------------------------------------------------- robustness

def test_nan_and_inf_actions_are_cleaned():
    def first_obs(action):
        env = seed_env(seed=9)
        env.reset()
        obs, r, term, trunc, info = env.step(action)
        env.close()
        return obs, r, info

    o0, r0, i0 = first_obs(np.zeros(33))
    on, rn, inn = first_obs(np.full(33, np.nan))
    assert np.array_equal(on, o0) and rn == r0  # NaN acts as 0
    assert inn["reward_terms"]["torque"] == 0.0
    o1, r1, _ = first_obs(np.ones(33))
    oi, ri, ii = first_obs(np.full(33, np.inf))
    assert np.array_equal(oi, o1) and ri == r1  # +inf clips to 1
    assert ii["reward_terms"]["torque"] == pytest.approx(-SeedGoalConfig().torque_cost)
    mixed = np.zeros(33)
    mixed[::3] = np.nan
    om, rm, im = first_obs(mixed)
    assert np.all(np.isfinite(om)) and np.isfinite(rm)
    assert not im["unstable"]


def test_an_action_of_the_wrong_size_is_refused_by_name():
    env = seed_env(seed=9)
    env.reset()
    for bad in (np.zeros(32), np.zeros((2, 33)), 0.5):
        with pytest.raises(ValueError, match=r"action must hold 33 numbers \(shape \(33,\)\), got shape"):
            env.step(bad)
    o, *_ = env.step(np.zeros((1, 33)))  # 33 numbers in another shape are the action
    assert o.shape == (seed_goal.observation_size(QUADRUPED),)
    env.close()


def test_huge_torque_goes_unstable_without_nan_or_crash():
    env = seed_env(body=BodyConfig(torque_multiplier=1e7), seed=0)
    env.reset()
    rng = np.random.default_rng(0)
    seen = False
    for _ in range(20):
        obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, 33))
        assert np.all(np.isfinite(obs)) and np.isfinite(r)
        if info["unstable"]:
            seen = True
            assert trunc and not term
            assert r == 0.0 and all(v == 0.0 for v in info["reward_terms"].values())
            assert np.abs(obs).max() < 1e4
            break
    assert seen
    obs, _ = env.reset()  # and the env carries on after a reset
    assert np.all(np.isfinite(obs))
    np.testing.assert_allclose(obs[0:2], 0.0, atol=1e-9)
    env.close()


def test_absurd_velocity_is_caught_and_the_last_good_state_held():
    env = seed_env(seed=0)
    env.reset()
    _qvel(env)[:] = 1e6
    before = env.backend.observe()[0].copy()
    obs, r, term, trunc, info = env.step(np.zeros(33))
    assert info["unstable"] and trunc and not term and r == 0.0
    assert np.all(np.isfinite(obs))
    np.testing.assert_array_equal(obs[:88], before[:88])  # held, not integrated
    np.testing.assert_array_equal(obs[88:], 0.0)
    env.reset()
    _qvel(env)[6:] = 5e2  # fast enough to blow up this 10 ms step
    obs, r, term, trunc, info = env.step(np.zeros(33))
    assert np.all(np.isfinite(obs)) and np.isfinite(r)
    assert trunc or info["unstable"] or np.abs(obs[55:88]).max() <= 1e3
    env.close()


def test_dt_and_metadata():
    env = seed_env(frame_skip=5)
    assert env.dt == pytest.approx(0.05)
    assert env.metadata["render_fps"] == 20
    env.close()
