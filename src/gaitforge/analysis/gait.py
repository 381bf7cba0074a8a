"""Gait measurement: what a run's final policy does with its best body, as numbers and one label.

``gaitforge gait RUN`` replays E deterministic episodes of the run's best body
(``best/genome.json``) under its final policy (``best/policy.zip`` + ``best/vecnormalize.pkl``),
built with the run's body config (actuation, T) on the task at one lesson, on the same
backend (``sim.backend``, N = 1) the trainer and ``play`` use.  Episode i draws its goal and reset
noise from the generator ``SeedSequence(seed, spawn_key=(i,))`` (episode 0 is therefore the
episode ``play --seed S`` shows).  It writes RUN/gait.json (schema below) and prints a summary.

Recording (one sample at reset, then one after every control step; S steps give S + 1 samples):
torso position (its z over the terrain under it, ``Backend.ground_height``), the torso's forward (x) and up
(z) axes (``Backend.root_pose``), the foot contacts the
task observes (``Backend.foot_contacts``; the quadruped's FL, FR, BL, BR), the goal, and how the
episode ended (``sim.episodes.outcome_of``: 'reached goal', 'fell', 'time out', 'unstable simulation').
The rest torso height is the torso's height over the terrain at reset.  dt is the control step,
``frame_skip * model.opt.timestep`` (0.04 s by default).

Metrics of one episode (``episode_metrics``; pure numpy over a ``Trajectory``):

- ``episode_steps`` S, ``duration_s`` = S dt, ``outcome``
- ``path_length_m``: sum of the horizontal torso displacement per step; ``net_displacement_m``:
  start to end, horizontal; ``progress_m``: goal distance at reset minus at the end;
  ``speed_mps`` = path_length / duration; ``early_path_fraction``: the share of the path covered in
  the first ``EARLY_FRACTION`` of the steps (0 when the path is under ``MIN_PATH``);
  ``late_speed_mps``: the mean speed over the rest; ``late_progress_share``: the share of the
  progress made in the second half of the steps (0 when the progress is under ``LUNGE_MIN_PROGRESS``)
- heading yaw = atan2(fwd_y, fwd_x), unwrapped, and its moving mean over ``HEADING_WINDOW_S``;
  ``yaw_rate_dps`` = sum |d mean yaw| / the span of the means (deg/s: a gait's side-to-side wobble of the torso,
  as on a segmented body's flexing spine, averages out, a turn does not); ``net_turn_deg`` = yaw_end - yaw_start;
  ``turns_per_metre`` = (yaw_rate * duration / 360) / max(path, 0.1 m)
- ``torso_height_rel`` = mean torso height over the terrain / its height at reset; ``tilt_deg`` = mean
  angle between the up axis and world z (both means over the S samples after each step)
- per foot: ``duty_factor`` = fraction of the S steps in contact, ``touchdown_hz`` = landings per
  second, a landing being a 0 -> 1 contact transition after at least ``MIN_AIR_STEPS`` samples off the
  floor (contact chatter of one 40 ms sample is not a step); ``duty_factor`` / ``touchdown_hz`` are the
  means over the body's feet (a folded foot, ``plans/segmented.py``, is none), ``duty_factor_feet`` /
  ``touchdown_hz_feet`` the lists
- ``fall_rate`` / ``reach_rate``: 1.0 if the episode ended in a fall / at the goal, else 0.0

How a fall fell (``fall_kind``, from the last sample and the task's health rules), first match wins: ``roll`` or
``pitch``, the torso tilted past ``max_tilt_deg``, to the side or to the front or back (whichever of its left and
forward axes leans further from level); ``sank``, the torso lower than ``min_height_frac`` of its height at reset;
``touch``, neither, so the head or torso touched the floor.

Labels (``classify``), first match wins, in ``LABELS`` order:

- ``unstable``: the simulation diverged (the episode ended as 'unstable simulation'); its motion
  says nothing about a gait
- ``fell``: ended in a fall before ``EARLY_FALL_FRACTION`` of the time limit
- ``topples``: at least ``TOPPLE_PATH_FRACTION`` of the path covered in the first
  ``EARLY_FRACTION`` of the episode, then under ``STILL_SPEED``: it tips over forward (onto its
  legs, the torso kept off the floor) and lies there, which earns the progress of one fall; or
  the torso tilted ``TOPPLE_TILT_DEG`` or more from upright on average: it lies on its legs or
  side, whatever its legs do there (a stilt body, toppled, kicked its feet against the floor
  and was labelled ``steps`` before this rule)
- ``lunges``: not at the goal, at least ``LUNGE_MIN_PROGRESS`` of progress towards it, and under
  ``LUNGE_LATE_SHARE`` of that made in the second half of the episode: a burst, then nothing
- ``spins``: yaw rate >= ``SPIN_YAW_RATE`` and turns per metre >= ``SPIN_TURNS_PER_METRE``
  (before ``still``: a body turning on the spot spins, it is not still)
- ``still``: speed < ``STILL_SPEED``
- ``slithers``: mean duty >= ``SLITHER_DUTY`` and mean touchdown rate < ``STEP_TOUCHDOWN_HZ``: it
  moves without lifting its feet.  (Not torso height: a torso on the floor ends the episode as a
  fall, and a tall evolved body that crouches while stepping is not slithering; the height is
  reported as ``torso_height_rel``.)
- ``steps``: at least ``STEP_FEET`` feet (or every foot, if it has fewer) with touchdown rate >=
  ``STEP_TOUCHDOWN_HZ`` and duty within ``STEP_DUTY_RANGE``
- ``other``: none of these

The run's ``label`` is the most common episode label (ties: the one earlier in ``LABELS``).

gait.json (``FORMAT_VERSION`` 1; written atomically; the same run, lesson, episodes and seed
give byte-identical files)::

    {"version": 1, "run": dir name, "lesson": int, "episodes": int, "seed": int,
     "actuation": str, "torque_multiplier": float, "label": str, "labels": {label: count},
     "metrics": {METRIC_KEYS: means over episodes},
     "per_episode": [{"outcome", "label", METRIC_KEYS..., "duty_factor_feet", "touchdown_hz_feet"}]}
"""

from __future__ import annotations

import json
import math
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

FORMAT_VERSION = 1

#: Labels in priority order (classification and tie-breaking).
LABELS = ("unstable", "fell", "topples", "lunges", "spins", "still", "slithers", "steps", "other")

#: An early fall is a gait that never got going; a late fall ends a gait worth describing.
EARLY_FALL_FRACTION = 0.25
#: The opening part of an episode that ``early_path_fraction`` measures.
EARLY_FRACTION = 0.25
#: Most of the path (3/4) in that opening quarter, then standing still: a topple, not a gait.
TOPPLE_PATH_FRACTION = 0.75
#: deg: a torso tilted 45 deg or more on average is lying down (stepping gaits measured 6-25 deg,
#: toppled bodies 30-88 deg).
TOPPLE_TILT_DEG = 45.0
#: m/s: below 0.1 m/s (2 m in a 20 s episode, under a body length) the body is not going anywhere.
STILL_SPEED = 0.1
#: deg/s: 45 deg/s is a full turn every 8 s, far beyond the steering a 30 deg goal needs.
SPIN_YAW_RATE = 45.0
#: s: the window of the heading's moving mean for the turn rate: wobbles at 1 Hz and faster average out.
HEADING_WINDOW_S = 1.0
#: A quarter turn of heading change per metre travelled: more rotation than travel.
SPIN_TURNS_PER_METRE = 0.25
#: Feet in contact 80 % of the time or more ...
SLITHER_DUTY = 0.8
#: ... with fewer than 0.5 touchdowns per second (one every 2 s): feet drag, they do not step.
#: Also the least touchdown rate of a stepping foot.
STEP_TOUCHDOWN_HZ = 0.5
#: A walk needs at least 3 feet stepping (a quadruped's 3-legged limp still steps), or every foot of a body with
#: fewer (a biped, a one-segment body).
STEP_FEET = 3
#: A stepping foot is on the ground between 10 % (not a foot held up) and 95 % (not a dragged one) of the time.
STEP_DUTY_RANGE = (0.1, 0.95)
#: m: a lunge has made at least this much progress towards the goal ...
LUNGE_MIN_PROGRESS = 1.0
#: ... and under this share of it in the second half of the episode (a walk that lasts makes about half).
LUNGE_LATE_SHARE = 0.1
#: Samples (control steps) a foot must be off the floor before its next contact counts as a landing.
MIN_AIR_STEPS = 2
#: Horizontal path below which turns per metre uses this length instead (m): no division by ~0.
MIN_PATH = 0.1

#: The metrics of gait.json, per episode and (as means over episodes) for the run.
METRIC_KEYS = ("speed_mps", "progress_m", "net_displacement_m", "path_length_m", "yaw_rate_dps",
               "turns_per_metre", "torso_height_rel", "tilt_deg", "duty_factor", "touchdown_hz", "early_path_fraction",
               "late_speed_mps", "late_progress_share", "fall_rate", "reach_rate", "episode_steps")
#: Decimals kept in gait.json.
DECIMALS = 6


@dataclass
class Trajectory:
    """One recorded episode: S control steps, S + 1 samples (the reset first)."""

    pos: np.ndarray  #: (S+1, 3) torso position, m: x, y in the world, z over the terrain under it
    forward: np.ndarray  #: (S+1, 3) torso x axis in world frame
    up: np.ndarray  #: (S+1, 3) torso z axis in world frame
    contacts: np.ndarray  #: (S+1, feet) foot on the floor (0/1 or bool), the plan's feet (quadruped: FL, FR, BL, BR)
    goal: np.ndarray  #: (2,) goal position, m
    outcome: str  #: 'reached goal', 'fell', 'time out' or 'unstable simulation'
    dt: float  #: s per control step
    max_steps: int  #: the episode's time limit in control steps


# --------------------------------------------------------------------------- pure numpy: metrics and labels

#: How an episode that fell fell (``fall_kind``; module docstring).
FALL_KINDS = ("roll", "pitch", "sank", "touch")


def fall_kind(t: Trajectory, max_tilt_deg: float, min_height_frac: float) -> str | None:
    """How the episode fell (one of ``FALL_KINDS``), from its last sample and the task's health rules; None when it
    did not fall."""
    if t.outcome != "fell":
        return None
    fwd, up = np.asarray(t.forward[-1], dtype=np.float64), np.asarray(t.up[-1], dtype=np.float64)
    if max_tilt_deg < 180.0 and up[2] < math.cos(math.radians(max_tilt_deg)):
        left = np.cross(up, fwd)  # world z in the torso frame is (fwd_z, left_z, up_z): the larger lean wins
        return "roll" if abs(left[2]) > abs(fwd[2]) else "pitch"
    if min_height_frac > 0.0 and t.pos[-1][2] < min_height_frac * t.pos[0][2]:
        return "sank"
    return "touch"


def episode_metrics(t: Trajectory) -> dict[str, Any]:
    """The gait descriptors of one episode (see the module docstring), floats unless named otherwise."""
    pos = np.asarray(t.pos, dtype=np.float64)
    fwd = np.asarray(t.forward, dtype=np.float64)
    up = np.asarray(t.up, dtype=np.float64)
    feet = np.asarray(t.contacts) > 0.5
    n = pos.shape[0] - 1
    if n < 1:
        raise ValueError("a trajectory needs at least one step (two samples)")
    if not (fwd.shape == up.shape == pos.shape and feet.shape[0] == n + 1 and pos.shape[1] == 3):
        raise ValueError("pos, forward, up (S+1, 3) and contacts (S+1, feet) must have S+1 rows")
    if not t.dt > 0:
        raise ValueError(f"dt must be > 0, got {t.dt}")
    duration = n * float(t.dt)

    xy = pos[:, 0:2]
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)  # (S,) horizontal travel per step
    path = float(seg.sum())
    k = max(1, int(round(EARLY_FRACTION * n)))
    early = float(seg[:k].sum() / path) if path >= MIN_PATH else 0.0
    late_speed = float(seg[k:].sum() / ((n - k) * float(t.dt))) if n > k else 0.0
    net = float(np.linalg.norm(xy[-1] - xy[0]))
    goal = np.asarray(t.goal, dtype=np.float64)[0:2]
    progress = float(np.linalg.norm(goal - xy[0]) - np.linalg.norm(goal - xy[-1]))
    half = n // 2
    late_progress = float(np.linalg.norm(goal - xy[half]) - np.linalg.norm(goal - xy[-1]))
    late_share = late_progress / progress if progress >= LUNGE_MIN_PROGRESS else 0.0

    yaw = np.unwrap(np.arctan2(fwd[:, 1], fwd[:, 0]))
    w = int(round(HEADING_WINDOW_S / float(t.dt)))
    w = w if 1 < w < n + 1 else 1  # an episode shorter than the window: the raw heading
    mean_yaw = np.convolve(yaw, np.full(w, 1.0 / w), mode="valid")  # (S + 2 - w,)
    yaw_rate = float(np.degrees(np.abs(np.diff(mean_yaw)).sum())) / ((len(mean_yaw) - 1) * float(t.dt))
    net_turn = float(np.degrees(yaw[-1] - yaw[0]))

    rest_z = float(pos[0, 2])
    height_rel = float(pos[1:, 2].mean() / rest_z) if rest_z > 0 else float("nan")
    upn = up[1:] / np.maximum(np.linalg.norm(up[1:], axis=1, keepdims=True), 1e-12)
    tilt = float(np.degrees(np.arccos(np.clip(upn[:, 2], -1.0, 1.0))).mean())

    duty = feet[1:].mean(axis=0).astype(np.float64)
    touchdowns = np.array([_landings(feet[:, k]) for k in range(feet.shape[1])], dtype=np.float64)
    touch_hz = touchdowns / duration

    return {
        "outcome": t.outcome,
        "episode_steps": n,
        "duration_s": duration,
        "speed_mps": path / duration,
        "progress_m": progress,
        "net_displacement_m": net,
        "path_length_m": path,
        "early_path_fraction": early,
        "late_speed_mps": late_speed,
        "late_progress_share": late_share,
        "yaw_rate_dps": yaw_rate,
        "net_turn_deg": net_turn,
        "turns_per_metre": (yaw_rate * duration / 360.0) / max(path, MIN_PATH),
        "torso_height_rel": height_rel,
        "tilt_deg": tilt,
        "duty_factor": float(duty.mean()),
        "touchdown_hz": float(touch_hz.mean()),
        "duty_factor_feet": [float(x) for x in duty],
        "touchdown_hz_feet": [float(x) for x in touch_hz],
        "fall_rate": 1.0 if t.outcome == "fell" else 0.0,
        "reach_rate": 1.0 if t.outcome == "reached goal" else 0.0,
        "max_steps": int(t.max_steps),
    }


def _landings(down: np.ndarray) -> int:
    """Landings in one foot's contact series (S+1,) bool: 0 -> 1 after >= MIN_AIR_STEPS samples off the floor."""
    n, air = 0, 0
    for d in down:
        if d:
            n += air >= MIN_AIR_STEPS
            air = 0
        else:
            air += 1
    return n


def classify(m: dict[str, Any]) -> str:
    """One label (``LABELS``) for an episode's metrics (``episode_metrics``), first match in priority order."""
    if m["outcome"] == "unstable simulation":
        return "unstable"
    if m["outcome"] == "fell" and m["episode_steps"] < EARLY_FALL_FRACTION * m["max_steps"]:
        return "fell"
    if (m["early_path_fraction"] >= TOPPLE_PATH_FRACTION and m["late_speed_mps"] < STILL_SPEED) \
            or m["tilt_deg"] >= TOPPLE_TILT_DEG:
        return "topples"
    if (m["outcome"] != "reached goal" and m["progress_m"] >= LUNGE_MIN_PROGRESS
            and m.get("late_progress_share", 1.0) < LUNGE_LATE_SHARE):
        return "lunges"
    if m["yaw_rate_dps"] >= SPIN_YAW_RATE and m["turns_per_metre"] >= SPIN_TURNS_PER_METRE:
        return "spins"
    if m["speed_mps"] < STILL_SPEED:
        return "still"
    if m["duty_factor"] >= SLITHER_DUTY and m["touchdown_hz"] < STEP_TOUCHDOWN_HZ:
        return "slithers"
    lo, hi = STEP_DUTY_RANGE
    stepping = sum(1 for d, hz in zip(m["duty_factor_feet"], m["touchdown_hz_feet"])
                   if hz >= STEP_TOUCHDOWN_HZ and lo <= d <= hi)
    if stepping >= min(STEP_FEET, len(m["duty_factor_feet"])):
        return "steps"
    return "other"


def run_label(labels: Iterable[str]) -> str:
    """The most common label; ties go to the label earlier in ``LABELS``."""
    counts = Counter(labels)
    if not counts:
        raise ValueError("no episodes")
    return max(counts, key=lambda k: (counts[k], -LABELS.index(k)))


def gait_document(per_episode: list[dict[str, Any]], *, run: str, lesson: int, seed: int, actuation: str,
                  torque_multiplier: float) -> dict[str, Any]:
    """The gait.json document from each episode's metrics (labels added here)."""
    if not per_episode:
        raise ValueError("no episodes")
    labels = [classify(m) for m in per_episode]
    counts = Counter(labels)
    r = lambda x: round(float(x), DECIMALS)  # noqa: E731
    episodes = []
    for m, lab in zip(per_episode, labels):
        e: dict[str, Any] = {"outcome": m["outcome"], "label": lab}
        for k in METRIC_KEYS:
            e[k] = int(m[k]) if k == "episode_steps" else r(m[k])
        e["duty_factor_feet"] = [r(x) for x in m["duty_factor_feet"]]
        e["touchdown_hz_feet"] = [r(x) for x in m["touchdown_hz_feet"]]
        episodes.append(e)
    return {
        "version": FORMAT_VERSION,
        "run": run,
        "lesson": int(lesson),
        "episodes": len(per_episode),
        "seed": int(seed),
        "actuation": actuation,
        "torque_multiplier": float(torque_multiplier),
        "label": run_label(labels),
        "labels": {k: counts[k] for k in LABELS if counts[k]},
        "metrics": {k: r(np.mean([float(m[k]) for m in per_episode])) for k in METRIC_KEYS},
        "per_episode": episodes,
    }


def describe(doc: dict[str, Any]) -> str:
    """A one-paragraph summary of a gait document."""
    m = doc["metrics"]
    n = doc["episodes"]
    counts = ", ".join(f"{k} {v}" for k, v in doc["labels"].items())
    secs = [e["episode_steps"] for e in doc["per_episode"]]
    length = (f"{secs[0]} steps" if min(secs) == max(secs) else
              f"{m['episode_steps']:.0f} steps on average, {min(secs)}-{max(secs)}")
    return (f"{doc['run']} ({doc['actuation']}, T = {doc['torque_multiplier']:g}), lesson {doc['lesson']}, "
            f"{n} episode{'s' if n != 1 else ''} from seed {doc['seed']}: "
            f"{'no gait, the simulation diverged' if doc['label'] == 'unstable' else 'the gait ' + doc['label']} "
            f"({counts}). Speed {m['speed_mps']:.2f} m/s along the path ({m['path_length_m']:.1f} m walked, "
            f"{m['net_displacement_m']:.1f} m net, {m['progress_m']:.1f} m towards the goal, "
            f"episodes of {length}); yaw rate "
            f"{m['yaw_rate_dps']:.1f} deg/s ({m['turns_per_metre']:.2f} turns per metre); duty factor "
            f"{m['duty_factor']:.2f}, touchdown rate {m['touchdown_hz']:.2f} Hz per foot; torso at "
            f"{m['torso_height_rel']:.2f} of its rest height, tilted {m['tilt_deg']:.0f} deg; "
            f"{100 * m['fall_rate']:.0f} % falls, {100 * m['reach_rate']:.0f} % reached the goal.")


def write_json(doc: dict[str, Any], path: str | Path) -> Path:
    """Write `doc` to `path` atomically (``run.store.atomic_write``), making its folder if needed."""
    from ..run.store import atomic_write

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, json.dumps(doc, indent=2, allow_nan=True) + "\n")
    return path


# --------------------------------------------------------------------------- replay (physics and policy)

def morph_genome(a, b, u: float):
    """The body a share u in [0, 1] of the way from genome a to b: each scale's log moves linearly, then repaired."""
    from ..body.genome import Genome, repair

    u = min(max(float(u), 0.0), 1.0)
    return repair(Genome(np.exp((1.0 - u) * np.log(a.scales) + u * np.log(b.scales)), a.plan))


def morphing(genome, target, seconds: float):
    """A watcher (``sim.episodes.play``) that changes env 0's body from `genome` to `target` over `seconds`: after
    every control step until then it reshapes it (``morph_genome``, ``Backend.reshape``) and the policy sees the
    current genome."""
    def watch(sim, eps, r) -> None:
        k = int(eps.steps[0])
        if r is not None and (k - 1) * sim.control_dt < seconds:
            sim.reshape([morph_genome(genome, target, k * sim.control_dt / seconds)])
            eps.obs = sim.observe(slice(0, 1))
    return watch


class _Track:
    """A watcher that keeps env 0's torso pose (z over the terrain) and foot contacts after the reset and every step."""

    def __init__(self, genome):
        folded = genome.plan.placement(genome.scales).folded  # feet folded away (plans/segmented.py) are not feet
        self.active = [k for k, foot in enumerate(genome.plan.feet) if foot not in folded]
        self.pose, self.feet, self.goal = [], [], None

    def __call__(self, sim, eps, r) -> None:
        if r is None:
            self.goal = sim.goal_position(0)
        self.pose.append(over_ground(sim))  # (7,) torso position (z over the terrain) and quaternion
        self.feet.append(sim.foot_contacts(0)[self.active])


def replay(genome, body_cfg, task_cfg, act: Callable[[np.ndarray], np.ndarray], episodes: int,
           seed: int = 0, world=None, morph=None) -> list[Trajectory]:
    """Run `episodes` deterministic episodes of `genome` under policy `act` and record them.

    Episode i is seeded from (seed, i) (``sim.episodes.episode_rng_state``); every episode runs to its end
    (goal, fall, time limit or unstable simulation).  ``morph`` (B, seconds): the body changes shape while it
    walks, from `genome` to genome B over that many seconds (``morphing``).
    """
    from ..sim.backend import make_backend
    from ..sim.episodes import episode_rng_state, play
    from ..task.common import quat_axes

    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    sim = make_backend([genome], body_cfg, task_cfg, nthread=0, seed=seed, world=world)
    try:
        out = []
        for i in range(episodes):
            if morph is not None and i > 0:
                sim.set_bodies([genome])  # each episode starts from the first body
            sim.set_rng_states([episode_rng_state(seed, i)])
            track = _Track(genome)
            eps = play(sim, act, watch=([] if morph is None else [morphing(genome, *morph)]) + [track])
            q = np.asarray(track.pose)
            fwd, up = quat_axes(q[:, 3:7])
            out.append(Trajectory(q[:, 0:3], fwd, up, np.asarray(track.feet), track.goal,
                                  eps.outcomes[0], sim.control_dt, int(task_cfg.max_episode_steps)))
        return out
    finally:
        sim.close()


def over_ground(sim) -> np.ndarray:
    """Env 0's root pose (7,) with z the height over the terrain under it (on flat ground: its z)."""
    pose = sim.root_pose(0)
    pose[2] -= sim.ground_height(0)
    return pose


def measure_run(run, *, episodes: int = 5, seed: int = 0, lesson: int | None = None) -> dict[str, Any]:
    """The gait document of a run's final policy on its best body.

    `run` is a run directory or a ``run.store.RunData``; bad input (run, lesson, episodes, seed, a
    missing or unloadable policy) raises ``UserError`` before any episode runs.
    """
    from ..errors import UserError
    from ..run.store import RunData

    if episodes < 1:
        raise UserError(f"--episodes must be >= 1, got {episodes}")
    if seed < 0:
        raise UserError(f"--seed must be >= 0, got {seed}")
    if not isinstance(run, RunData):
        run = RunData(run)
    body = run.best_genome()
    if body is None:
        raise UserError(f"{run.path} has no best body yet (no generation finished)")
    nles = len(run.cfg.lesson_list())
    lesson = run.final_lesson if lesson is None else int(lesson)
    if not 0 <= lesson < nles:
        raise UserError(f"--lesson {lesson} is out of range: this run has lessons 0..{nles - 1}")
    act, _ = run.load_policy()
    trajs = replay(body.genome, run.cfg.body_config(), run.cfg.task_config(lesson), act, episodes, seed,
                   world=run.cfg.world_model())
    return gait_document([episode_metrics(t) for t in trajs], run=run.name, lesson=lesson, seed=seed,
                         actuation=run.cfg.body.actuation, torque_multiplier=run.cfg.body.torque_multiplier)
