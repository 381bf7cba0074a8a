"""Gait measurement: metrics and labels on synthetic trajectories, and ``gaitforge gait`` on a real tiny run."""

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from gaitforge.cli import main
from gaitforge.errors import UserError
from gaitforge.analysis import gait

DT = 0.04
REST_Z = 0.95


@pytest.fixture(autouse=True)
def _scratch_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the cwd on instability warnings


def _traj(steps=500, *, xy=None, yaw=None, z=None, contacts=None, up=None, outcome="time out", max_steps=500,
          goal=(55.0, 0.0)):
    """A synthetic episode of `steps` control steps (steps + 1 samples); defaults: standing still, level."""
    n = steps + 1
    xy = np.zeros((n, 2)) if xy is None else np.asarray(xy, float)
    yaw = np.zeros(n) if yaw is None else np.asarray(yaw, float)
    z = np.full(n, REST_Z) if z is None else np.asarray(z, float)
    pos = np.column_stack([xy, z])
    fwd = np.column_stack([np.cos(yaw), np.sin(yaw), np.zeros(n)])
    up = np.tile([0.0, 0.0, 1.0], (n, 1)) if up is None else np.asarray(up, float)
    contacts = np.ones((n, 4)) if contacts is None else np.asarray(contacts, float)
    return gait.Trajectory(pos, fwd, up, contacts, np.asarray(goal, float), outcome, DT, max_steps)


def _t(steps=500):
    return np.arange(steps + 1) * DT


def _trot(steps=500, hz=1.5, duty=0.5):
    """Each foot on the ground for `duty` of a `hz` cycle; diagonal pairs in phase (FL+BR, FR+BL)."""
    t = _t(steps)
    phase = np.array([0.0, 0.5, 0.5, 0.0])
    return (((t[:, None] * hz + phase[None, :]) % 1.0) < duty).astype(float)


def _straight(speed, steps=500):
    return np.column_stack([speed * _t(steps), np.zeros(steps + 1)])


def _measure(traj):
    m = gait.episode_metrics(traj)
    return m, gait.classify(m)


def test_turning_in_place_spins():
    """Pivoting about the hind feet, torso centre 0.4 m ahead of them, at 90 deg/s for 20 s: five turns."""
    yaw = np.radians(90.0 * _t())
    xy = 0.4 * np.column_stack([np.cos(yaw), np.sin(yaw)])
    m, label = _measure(_traj(xy=xy, yaw=yaw))
    assert label == "spins"
    assert m["episode_steps"] == 500 and m["duration_s"] == pytest.approx(20.0)
    assert m["yaw_rate_dps"] == pytest.approx(90.0, rel=0.01)
    assert m["net_turn_deg"] == pytest.approx(1800.0, rel=1e-9)  # unwrapped across +-180
    assert m["path_length_m"] == pytest.approx(2 * math.pi * 0.4 * 5, rel=1e-3)
    assert m["net_displacement_m"] == pytest.approx(0.0, abs=1e-9)
    assert m["turns_per_metre"] == pytest.approx(5 / (4 * math.pi), rel=1e-3)
    assert m["speed_mps"] == pytest.approx(0.4 * math.pi / 2, rel=1e-3)
    # the same turn with the feet planted would also be a slither (duty 1, no touchdowns): spinning comes first
    assert m["duty_factor"] == 1.0 and m["touchdown_hz"] == 0.0
    # turning on the spot (torso centre fixed): spins, not still
    m, label = _measure(_traj(yaw=yaw))
    assert label == "spins" and m["speed_mps"] == 0.0 and m["yaw_rate_dps"] == pytest.approx(90.0, rel=0.01)


def test_a_torso_wobbling_side_to_side_while_it_walks_does_not_spin():
    """A trot straight ahead at 1 m/s whose torso yaws +-20 deg at the gait's 1.5 Hz (a segmented body's spine):
    the raw heading turns 120 deg/s, its 1 s mean under a quarter of that, so the walk steps."""
    yaw = np.radians(20.0) * np.sin(2 * np.pi * 1.5 * _t())
    m, label = _measure(_traj(xy=_straight(1.0), yaw=yaw, contacts=_trot()))
    raw = np.degrees(np.abs(np.diff(yaw)).sum()) / 20.0
    assert raw == pytest.approx(120.0, rel=0.02) and raw >= gait.SPIN_YAW_RATE
    assert m["yaw_rate_dps"] < raw / 4 and m["turns_per_metre"] < gait.SPIN_TURNS_PER_METRE
    assert label == "steps"


def test_contact_chatter_is_not_a_landing():
    """One-sample lifts (40 ms chatter) do not count; a lift of 2 samples or more does."""
    c = np.ones((501, 4))
    c[10::20, :] = 0.0  # a one-sample flicker every 0.8 s on every foot
    m, label = _measure(_traj(xy=_straight(0.5), contacts=c))
    assert m["touchdown_hz"] == 0.0 and label == "slithers"  # the feet never really leave the floor
    c[11::20, :] = 0.0  # now 2 samples off: 25 landings in 20 s
    m, label = _measure(_traj(xy=_straight(0.5), contacts=c))
    assert m["touchdown_hz"] == pytest.approx(25 / 20.0)


def test_straight_trot_at_1_mps_steps():
    m, label = _measure(_traj(xy=_straight(1.0), contacts=_trot()))
    assert label == "steps"
    assert m["speed_mps"] == pytest.approx(1.0, rel=1e-9)
    assert m["path_length_m"] == pytest.approx(20.0) and m["net_displacement_m"] == pytest.approx(20.0)
    assert m["progress_m"] == pytest.approx(20.0)  # goal 55 m ahead: 55 -> 35 m
    assert m["yaw_rate_dps"] == 0.0 and m["turns_per_metre"] == 0.0
    assert m["torso_height_rel"] == pytest.approx(1.0) and m["tilt_deg"] == pytest.approx(0.0, abs=1e-6)
    for d, hz in zip(m["duty_factor_feet"], m["touchdown_hz_feet"]):
        assert d == pytest.approx(0.5, abs=0.03)
        assert hz == pytest.approx(1.5, rel=0.1)
    assert m["touchdown_hz"] == pytest.approx(1.5, rel=0.1)
    assert m["fall_rate"] == 0.0 and m["reach_rate"] == 0.0


def test_dragging_feet_slithers_and_a_crouched_trot_steps():
    m, label = _measure(_traj(xy=_straight(0.5)))  # every foot on the floor throughout
    assert label == "slithers"
    assert m["speed_mps"] == pytest.approx(0.5)
    assert m["duty_factor"] == 1.0 and m["touchdown_hz"] == 0.0
    assert m["duty_factor_feet"] == [1.0] * 4

    z = np.full(501, 0.4 * REST_Z)
    z[0] = REST_Z  # rest height at reset, then on its belly
    m, label = _measure(_traj(xy=_straight(0.5), z=z, contacts=_trot()))
    assert label == "steps"  # crouched to 40 % of its rest height, but the feet lift and land
    assert m["torso_height_rel"] == pytest.approx(0.4)


def test_a_diverged_simulation_is_unstable_whatever_it_did():
    """An episode that ended as 'unstable simulation' is labelled so, even when its samples look like a
    trot or standing still (a body too strong for the physics diverged on its first step)."""
    for traj in (_traj(xy=_straight(1.0), contacts=_trot(), outcome="unstable simulation"),
                 _traj(steps=1, outcome="unstable simulation")):
        m, label = _measure(traj)
        assert label == "unstable" and m["outcome"] == "unstable simulation"
    assert _measure(_traj(steps=1))[1] == "still"  # the same single step, ended by time: still


def test_standing_is_still():
    m, label = _measure(_traj(contacts=np.ones((501, 4))))
    assert label == "still"
    assert m["speed_mps"] == 0.0 and m["path_length_m"] == 0.0 and m["progress_m"] == 0.0
    # slow creep, just under the threshold, is still too
    m, label = _measure(_traj(xy=_straight(0.09), contacts=_trot()))
    assert label == "still" and m["speed_mps"] == pytest.approx(0.09)


def test_early_fall_is_fell_late_fall_is_the_gait():
    m, label = _measure(_traj(50, xy=_straight(1.0, 50), contacts=_trot(50), outcome="fell"))
    assert label == "fell"
    assert m["episode_steps"] == 50 and m["duration_s"] == pytest.approx(2.0) and m["fall_rate"] == 1.0
    # a fall after a quarter of the time limit does not hide a gait
    m, label = _measure(_traj(200, xy=_straight(1.0, 200), contacts=_trot(200), outcome="fell"))
    assert label == "steps" and m["fall_rate"] == 1.0
    # a short time limit: 50 steps of 100 is past the quarter
    m, label = _measure(_traj(50, xy=_straight(1.0, 50), contacts=_trot(50), outcome="fell", max_steps=100))
    assert label == "steps"


def test_two_feet_stepping_is_other_and_tilt_is_measured():
    c = _trot()
    c[:, 2:] = 0.0  # hind feet held up: only two feet step
    tilt = math.radians(30.0)
    up = np.tile([math.sin(tilt), 0.0, math.cos(tilt)], (501, 1))
    m, label = _measure(_traj(xy=_straight(1.0), contacts=c, up=up))
    assert label == "other"
    assert m["duty_factor_feet"][2:] == [0.0, 0.0] and m["touchdown_hz_feet"][2:] == [0.0, 0.0]
    assert m["tilt_deg"] == pytest.approx(30.0)


def test_a_two_footed_body_steps_when_both_feet_step():
    """A biped (or a one-segment body) has two feet: both stepping is a walk; one is not."""
    both = _trot()[:, :2]  # FL and FR: in antiphase
    m, label = _measure(_traj(xy=_straight(1.0), contacts=both))
    assert label == "steps" and len(m["duty_factor_feet"]) == 2
    one = both.copy()
    one[:, 1] = 1.0  # the other foot planted throughout
    assert _measure(_traj(xy=_straight(1.0), contacts=one))[1] == "other"


def test_folded_feet_are_not_measured():
    """A one-segment body of the segmented plan has two feet; its four folded ones are left out."""
    from gaitforge.body.genome import Genome
    from gaitforge.body.plan import get_plan
    from gaitforge.run.config import resolve

    plan = get_plan("segmented")
    scales = np.array(Genome.default(plan).scales, dtype=float)
    scales[plan.sections.index("segment_count"), 0] = 0.5  # one segment
    genome = Genome(scales, plan)
    cfg = resolve("default", sets=["body.plan=segmented"])
    assert len(plan.placement(genome.scales).folded & set(plan.feet)) == 4
    (traj,) = gait.replay(genome, cfg.body_config(), cfg.task_config(0), lambda obs: np.zeros(48), episodes=1)
    assert traj.contacts.shape[1] == 2


def test_reached_goal_rate_and_run_label_ties():
    m, _ = _measure(_traj(xy=_straight(1.0), contacts=_trot(), outcome="reached goal"))
    assert m["reach_rate"] == 1.0 and m["fall_rate"] == 0.0
    assert gait.run_label(["steps", "spins"]) == "spins"  # tie: the earlier in priority
    assert gait.run_label(["steps", "steps", "spins"]) == "steps"
    assert gait.run_label(["other", "slithers", "other", "slithers", "still"]) == "slithers"
    with pytest.raises(ValueError):
        gait.run_label([])


def test_document_means_and_atomic_deterministic_json(tmp_path):
    spin_yaw = np.radians(90.0 * _t())
    eps = [gait.episode_metrics(_traj(xy=_straight(1.0), contacts=_trot())),
           gait.episode_metrics(_traj(xy=0.4 * np.column_stack([np.cos(spin_yaw), np.sin(spin_yaw)]), yaw=spin_yaw)),
           gait.episode_metrics(_traj(50, xy=_straight(1.0, 50), contacts=_trot(50), outcome="fell"))]
    doc = gait.gait_document(eps, run="r", lesson=3, seed=7, actuation="limb_torque", torque_multiplier=500.0)
    assert list(doc) == ["version", "run", "lesson", "episodes", "seed", "actuation", "torque_multiplier", "label",
                         "labels", "metrics", "per_episode"]
    assert doc["labels"] == {"fell": 1, "spins": 1, "steps": 1} and doc["label"] == "fell"
    assert set(doc["metrics"]) == set(gait.METRIC_KEYS)
    assert doc["metrics"]["episode_steps"] == pytest.approx((500 + 500 + 50) / 3, abs=1e-6)
    assert doc["metrics"]["fall_rate"] == pytest.approx(1 / 3, abs=1e-6)
    assert doc["metrics"]["yaw_rate_dps"] == pytest.approx(30.0, rel=0.01)
    for e in doc["per_episode"]:
        assert set(e) == {"outcome", "label", *gait.METRIC_KEYS, "duty_factor_feet", "touchdown_hz_feet"}
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    gait.write_json(doc, a)
    gait.write_json(doc, b)
    assert a.read_bytes() == b.read_bytes() and json.loads(a.read_text()) == doc
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "b.json"]  # no temporary files left


def test_bad_trajectories_are_rejected():
    with pytest.raises(ValueError):
        gait.episode_metrics(_traj(0))
    t = _traj(10)
    t.contacts = t.contacts[:5]
    with pytest.raises(ValueError):
        gait.episode_metrics(t)


# --------------------------------------------------------------------------- a real replay through the CLI


@pytest.fixture(scope="module")
def one_generation_run(run_cli, tmp_path_factory):
    """A 'tiny' run cut to its first generation (400 steps, 4 bodies: a few seconds)."""
    out = tmp_path_factory.mktemp("gait_run") / "tiny"
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(out.parent)  # the training subprocess's MUJOCO_LOG.TXT, if any, goes there too
        run_cli("train", "--preset", "tiny", "--steps", 400, "--out", out, "--no-progress", check=True)
    return out


@pytest.fixture
def run_copy(one_generation_run, tmp_path):
    dst = tmp_path / "tiny"
    shutil.copytree(one_generation_run, dst, ignore=shutil.ignore_patterns("tb", "checkpoints"))
    return dst


@pytest.mark.slow
def test_gait_of_a_real_tiny_run(run_copy, tmp_path, capsys):
    from gaitforge.run.store import RunData

    lesson = RunData(run_copy).final_lesson
    assert main(["gait", str(run_copy), "--episodes", "2"]) == 0
    stdout = capsys.readouterr().out
    out = run_copy / "gait.json"
    assert f"wrote {out}" in stdout
    assert f"tiny (pd_target, T = 250), lesson {lesson}, 2 episodes from seed 0: the gait " in stdout
    doc = json.loads(out.read_text())
    assert list(doc) == ["version", "run", "lesson", "episodes", "seed", "actuation", "torque_multiplier", "label",
                         "labels", "metrics", "per_episode"]
    assert doc["version"] == 1 and doc["run"] == "tiny" and doc["lesson"] == lesson and doc["episodes"] == 2
    assert doc["seed"] == 0 and doc["actuation"] == "pd_target" and doc["torque_multiplier"] == 250.0
    assert doc["label"] in gait.LABELS and set(doc["labels"]) <= set(gait.LABELS) and sum(doc["labels"].values()) == 2
    assert set(doc["metrics"]) == set(gait.METRIC_KEYS) and len(doc["per_episode"]) == 2
    for e in doc["per_episode"]:
        assert set(e) == {"outcome", "label", *gait.METRIC_KEYS, "duty_factor_feet", "touchdown_hz_feet"}
        assert e["outcome"] in ("reached goal", "fell", "time out", "unstable simulation")
        assert e["label"] in gait.LABELS
        assert 1 <= e["episode_steps"] <= 100  # the tiny preset's time limit
        if e["outcome"] == "time out":
            assert e["episode_steps"] == 100
        assert e["fall_rate"] == (1.0 if e["outcome"] == "fell" else 0.0)
        assert len(e["duty_factor_feet"]) == len(e["touchdown_hz_feet"]) == 4
        assert all(0.0 <= d <= 1.0 for d in e["duty_factor_feet"] + [e["duty_factor"]])
        assert all(hz >= 0.0 for hz in e["touchdown_hz_feet"] + [e["touchdown_hz"]])
        # at most one touchdown per step on each foot
        assert all(hz <= 1 / 0.04 for hz in e["touchdown_hz_feet"])
        for k in ("speed_mps", "path_length_m", "net_displacement_m", "yaw_rate_dps", "turns_per_metre",
                  "torso_height_rel", "tilt_deg"):
            assert e[k] >= 0.0 and math.isfinite(e[k]), k
        assert e["net_displacement_m"] <= e["path_length_m"] + 1e-6
        assert abs(e["progress_m"]) <= e["net_displacement_m"] + 1e-6
        assert e["speed_mps"] == pytest.approx(e["path_length_m"] / (0.04 * e["episode_steps"]), abs=2e-6)
    assert doc["metrics"]["episode_steps"] == pytest.approx(np.mean([e["episode_steps"] for e in doc["per_episode"]]))

    # the same seed writes the same bytes; another seed other numbers; --lesson and --out are obeyed
    first = out.read_bytes()
    other = tmp_path / "sub" / "g.json"
    assert main(["gait", str(run_copy), "--episodes", "2", "--out", str(other)]) == 0
    assert other.read_bytes() == first
    assert main(["gait", str(run_copy), "--episodes", "1", "--seed", "1", "--lesson", "0", "--out", str(other)]) == 0
    doc1 = json.loads(other.read_text())
    assert doc1["seed"] == 1 and doc1["lesson"] == 0 and doc1["episodes"] == 1
    assert doc1["per_episode"][0] != doc["per_episode"][0]
    capsys.readouterr()


@pytest.mark.slow
def test_gait_bad_input_is_a_one_line_error(run_copy, tmp_path, capsys, one_line_error):
    assert "is not a directory" in one_line_error(["gait", tmp_path / "no-such-run"])
    empty = tmp_path / "empty"
    empty.mkdir()
    assert "not a gaitforge run" in one_line_error(["gait", empty])
    assert "--episodes must be >= 1" in one_line_error(["gait", run_copy, "--episodes", 0])
    assert "--lesson 9 is out of range" in one_line_error(["gait", run_copy, "--lesson", 9])
    assert "--lesson -1 is out of range" in one_line_error(["gait", run_copy, "--lesson", -1])
    with pytest.raises(SystemExit) as e:  # a flag's type, checked by the parser: one line too
        main(["gait", str(run_copy), "--seed", "-1"])
    err = capsys.readouterr().err
    assert e.value.code == 2 and err == ("gaitforge: error: argument --seed: must be in [0, 4294967295], got -1 "
                                         "(see gaitforge gait --help)\n")
    with pytest.raises(UserError, match="--seed must be >= 0"):
        gait.measure_run(run_copy, seed=-1)
    assert "is a directory" in one_line_error(["gait", run_copy, "--out", tmp_path])
    (run_copy / "best" / "policy.zip").unlink()
    assert "no trained policy" in one_line_error(["gait", run_copy])
    (run_copy / "best" / "policy.zip").write_text("not a zip")
    assert "cannot load the policy" in one_line_error(["gait", run_copy])
    assert not (run_copy / "gait.json").exists() and not (empty / "gait.json").exists()
    assert not (tmp_path / "no-such-run").exists()


def test_tipping_over_onto_the_legs_and_lying_there_topples():
    """3 m covered in the first 1.5 s (a body toppling forward onto its legs), then lying still: topples."""
    x = np.minimum(_t(), 1.5) * 2.0
    m, label = _measure(_traj(xy=np.column_stack([x, np.zeros(501)])))
    assert label == "topples"
    assert m["path_length_m"] == pytest.approx(3.0) and m["early_path_fraction"] == pytest.approx(1.0)
    assert m["late_speed_mps"] == 0.0 and m["speed_mps"] == pytest.approx(0.15)
    # the same 3 m spread over the whole episode is a (slow) gait, not a topple
    m, label = _measure(_traj(xy=_straight(0.15), contacts=_trot()))
    assert label == "steps" and m["early_path_fraction"] == pytest.approx(0.25, abs=0.01)


def test_lying_tilted_on_its_legs_topples_whatever_the_feet_do():
    """A toppled stilt body kicking its feet (trot contacts, moving 0.5 m/s) with its torso tilted 80 deg
    topples; the same feet and path with the torso 40 deg over still step (the limit is 45 deg)."""
    for deg, want in ((80.0, "topples"), (40.0, "steps")):
        t = math.radians(deg)
        up = np.tile([math.sin(t), 0.0, math.cos(t)], (501, 1))
        m, label = _measure(_traj(xy=_straight(0.5), contacts=_trot(), up=up))
        assert label == want, deg
        assert m["tilt_deg"] == pytest.approx(deg) and m["early_path_fraction"] < 0.3


def test_committed_gait_labels_agree_with_the_classifier():
    """Every episode in the committed reproduction gait files relabels to what it stores (the rules are
    the ones its table was measured with)."""
    files = sorted((Path(__file__).parents[2] / "results" / "seed-reproduction").glob("*/gait.json"))
    if not files:
        pytest.skip("no committed gait files")
    for f in files:
        max_steps = yaml.safe_load((f.parent / "config.yaml").read_text())["task"]["max_episode_steps"]
        for e in json.loads(f.read_text())["per_episode"]:
            assert gait.classify({**e, "max_steps": max_steps}) == e["label"], (f.parent.name, e["label"])


def _fallen(up, z_end=REST_Z, yaw=0.0, outcome="fell"):
    """A 10-step episode whose last sample has the torso's up axis `up` (world frame), heading yaw."""
    ups = np.tile([0.0, 0.0, 1.0], (11, 1))
    ups[-1] = np.asarray(up, float) / np.linalg.norm(up)
    z = np.full(11, REST_Z)
    z[-1] = z_end
    t = _traj(10, up=ups, z=z, yaw=np.full(11, yaw), outcome=outcome)
    c, s = math.cos(yaw), math.sin(yaw)  # the forward axis, kept at right angles to up
    f = np.array([c, s, 0.0]) - np.dot([c, s, 0.0], ups[-1]) * ups[-1]
    t.forward[-1] = f / np.linalg.norm(f)
    return t


@pytest.mark.parametrize("yaw", [0.0, 2.0])
def test_a_fall_is_named_by_how_the_torso_went_down(yaw):
    """Past the tilt limit to the side is a roll, to the front or back a pitch; below the height limit while upright
    it sank; neither, it touched the floor; an episode that did not fall has no kind."""
    c, s = math.cos(yaw), math.sin(yaw)
    lean = math.tan(math.radians(60))  # 60 degrees from upright, past the 50 degree limit
    side, front = np.array([-s, c, 0.0]), np.array([c, s, 0.0])
    assert gait.fall_kind(_fallen(side * lean + [0, 0, 1], yaw=yaw), 50.0, 0.5) == "roll"
    assert gait.fall_kind(_fallen(-front * lean + [0, 0, 1], yaw=yaw), 50.0, 0.5) == "pitch"
    assert gait.fall_kind(_fallen(side * 0.2 + [0, 0, 1], z_end=0.4 * REST_Z, yaw=yaw), 50.0, 0.5) == "sank"
    assert gait.fall_kind(_fallen(side * 0.2 + [0, 0, 1], z_end=0.9 * REST_Z, yaw=yaw), 50.0, 0.5) == "touch"
    assert gait.fall_kind(_fallen(side * lean + [0, 0, 1], yaw=yaw), 70.0, 0.5) == "touch"  # within a wider limit
    assert gait.fall_kind(_fallen(side * lean + [0, 0, 1], yaw=yaw, outcome="time out"), 50.0, 0.5) is None
    assert gait.FALL_KINDS == ("roll", "pitch", "sank", "touch")
