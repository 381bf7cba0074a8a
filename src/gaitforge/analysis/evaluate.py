"""``gaitforge eval RUN``: does the trained policy walk to goals it never trained on?

Deterministic episodes of a run's final policy (``best/policy.zip`` + ``best/vecnormalize.pkl``)
on a body (``--body best``, ``default`` or a genome JSON file), with goals at ``--goal-distance``
m within +-``--goal-angle`` deg of the body's forward axis, drawn per episode from
``SeedSequence(seed, spawn_key=(i,))`` (``sim.episodes.episode_rng_state``).  The time limit is that of the
run's first lesson at least as far as the goal, or ``--time-limit`` s; beyond every lesson, the farthest
lesson's time per metre walked to the goal's radius, times the metres to walk.  The arena's walls stand
beyond the farthest goal (``world.arena.enclosing``): 75 m out for goals up to 65 m away, as in training.

Figures (``evaluate``; JSON with ``--json FILE``):

- ``arrivals``: share of episodes that reached the goal radius; ``falls``: share that ended unhealthy
- ``median_time_to_goal_s``: over the arrivals (null when none arrived)
- ``speed_to_goal_mps``: mean over episodes of (distance gained towards the goal) / (episode duration)
- ``late_progress_share``: mean share of the progress made in the second half of each episode
  (about 0.5 for a walk that lasts, near 0 for a lunge)
- ``torso_height_rel``, ``tilt_deg``: the torso's mean height over its height at reset, and its tilt
- ``label``: the gait label of most episodes (``gait.classify``), with ``labels`` counting each
- ``fall_kinds``: how many episodes fell each way (``gait.fall_kind``: roll, pitch, sank, touch); each episode's
  ``fell_by`` (null when it did not fall)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..errors import UserError

FORMAT_VERSION = 1


def _time_limit_steps(cfg, distance: float, time_limit: float | None) -> int:
    """Control steps of the evaluation's time limit (see the module docstring)."""
    dt = cfg.task.frame_skip * 0.01
    if time_limit is not None:
        return max(1, int(round(time_limit / dt)))
    lessons = cfg.lesson_list()
    steps = sorted((les.distance, cfg.episode_steps(i)) for i, les in enumerate(lessons))
    far_enough = [s for d, s in steps if d >= distance]
    if far_enough:
        return far_enough[0]
    # beyond every lesson: the farthest one's time per metre of walking (to the edge of its goal radius)
    i_far = max(range(len(lessons)), key=lambda i: (lessons[i].distance, cfg.episode_steps(i)))
    d_far, s_far, radius = lessons[i_far].distance, cfg.episode_steps(i_far), lessons[i_far].radius
    walk = max(d_far - radius, 0.25 * d_far)
    return int(math.ceil(s_far * max(distance - radius, 0.0) / walk))


def load_body(run, body, flag: str = "--body"):
    """The genome named by ``flag`` (``--body``, or ``--morph`` for either end of a morph): 'best', 'default',
    'map:I,J' (a MAP-Elites cell), a genome JSON file, or a Genome; UserError naming ``flag`` if unusable."""
    from ..body.genome import Genome, GenomeError

    if isinstance(body, Genome):
        return check_genome(run, body, "body")
    if body == "best":
        b = run.best_genome()
        if b is None:
            raise UserError(f"{run.path} has no best body yet (no generation finished)")
        return b.genome
    if body == "default":
        return Genome.default(run.cfg.body.body_plan())
    if body.startswith("map:"):  # a cell of a MAP-Elites run's archive
        from .archive import cell_genome

        return check_genome(run, cell_genome(run, body), f"{flag} {body}")
    try:
        g = Genome.load(body)
    except GenomeError as e:
        raise UserError(f"{flag} {body}: {e}") from None
    except OSError as e:
        raise UserError(f"{flag} {body}: cannot read it: {e.strerror or e}") from None
    return check_genome(run, g, f"{flag} {body}", repair_hint=body)


def check_genome(run, g, what: str, repair_hint: str | None = None):
    """g as a genome of the run's plan; UserError naming ``what`` if it is another plan's or invalid."""
    from ..body.genome import as_plan, violations

    plan = run.cfg.body.body_plan()
    g = as_plan(g, plan)  # the run's body.tapered decides the shape
    if g.plan is not plan:
        raise UserError(f"{what}: a genome of body plan {g.plan.name!r}, the run's bodies are {plan.name!r}")
    bad = violations(g)
    if bad:
        hint = f" (gaitforge body --genome {repair_hint} --repair makes a valid one)" if repair_hint else ""
        raise UserError(f"{what}: invalid genome, violates: {', '.join(bad)}{hint}")
    return g


def check_episode_args(*, goal_distance: float, goal_angle: float, episodes: int, time_limit: float | None,
                       course: int = 0, morph_seconds: float = 10.0) -> None:
    """UserError (one line) for an evaluation argument out of range."""
    if episodes < 1:
        raise UserError(f"--episodes must be >= 1, got {episodes}")
    if not (goal_distance > 0 and math.isfinite(goal_distance)):
        raise UserError(f"--goal-distance must be a finite number > 0, got {goal_distance}")
    if not 0 <= goal_angle <= 180:
        raise UserError(f"--goal-angle must be in [0, 180] deg, got {goal_angle}")
    if time_limit is not None and not (time_limit > 0 and math.isfinite(time_limit)):
        raise UserError(f"--time-limit must be a finite number of seconds > 0, got {time_limit}")
    if course < 0:
        raise UserError(f"--course must be a whole number of goals >= 1, got {course}")
    if not (morph_seconds > 0 and math.isfinite(morph_seconds)):
        raise UserError(f"--morph-seconds must be a finite number of seconds > 0, got {morph_seconds}")


def eval_task(cfg, goal_distance: float, goal_angle: float, time_limit: float | None):
    """The evaluation's task: the run's last lesson in the world as configured, with these goals and time limit."""
    from dataclasses import replace

    last = cfg.task_config(len(cfg.lesson_list()) - 1)
    return replace(last.at_full_relief(), goal_distance=float(goal_distance), max_goal_angle=float(goal_angle),
                   max_episode_steps=_time_limit_steps(cfg, goal_distance, time_limit))


def evaluate(run, *, body="best", goal_distance: float = 15.0, goal_angle: float = 30.0,
             episodes: int = 30, seed: int = 0, time_limit: float | None = None, course: int = 0,
             morph=None, morph_seconds: float = 10.0, policy=None) -> dict[str, Any]:
    """The evaluation document (module docstring) of run `run` (a path or a ``run.store.RunData``).

    course > 0: each episode is a course of that many goals (``run_courses``).  morph: a genome file or Genome
    the body turns into, from ``body``, over ``morph_seconds``.  policy: (act, which) already loaded."""
    from ..run.store import RunData
    from .gait import FALL_KINDS, classify, episode_metrics, fall_kind, replay, run_label

    check_episode_args(goal_distance=goal_distance, goal_angle=goal_angle, episodes=episodes,
                       time_limit=time_limit, course=course, morph_seconds=morph_seconds)
    if course and morph is not None:
        raise UserError("--course and --morph go one at a time")
    if not isinstance(run, RunData):
        run = RunData(run)
    genome = load_body(run, body, "--body" if morph is None else "--morph")
    target = None if morph is None else load_body(run, morph, "--morph")
    act, which = policy if policy is not None else run.load_policy()
    cfg = run.cfg
    task = eval_task(cfg, goal_distance, goal_angle, time_limit)
    check_policy_fits(run, genome, task, act)
    if course:
        return run_courses(run, genome, act, which, task, course, episodes, seed, goal_distance, goal_angle)
    trajs = replay(genome, cfg.body_config(), task, act, episodes, seed, world=cfg.world_model(),
                   morph=None if target is None else (target, float(morph_seconds)))
    per = [episode_metrics(t) for t in trajs]
    labels = [classify(m) for m in per]
    fell_by = [fall_kind(t, task.max_tilt_deg, task.min_height_frac) for t in trajs]
    arrived = [m for m in per if m["outcome"] == "reached goal"]
    r = lambda x: None if x is None else round(float(x), 6)  # noqa: E731
    return {
        "version": FORMAT_VERSION, "run": run.name, "policy": which, "body": body if isinstance(body, str) else "given",
        "world": cfg.world.kind, "genome": genome.to_dict(), "episodes": episodes, "seed": int(seed),
        **({} if target is None else {"morph_to": target.to_dict(), "morph_seconds": float(morph_seconds)}),
        "goal_distance_m": float(goal_distance), "goal_angle_deg": float(goal_angle),
        "goal_radius_m": float(task.goal_radius), "time_limit_s": r(task.max_episode_steps * trajs[0].dt),
        "arrivals": r(len(arrived) / episodes), "falls": r(np.mean([m["fall_rate"] for m in per])),
        "median_time_to_goal_s": r(np.median([m["duration_s"] for m in arrived])) if arrived else None,
        "speed_to_goal_mps": r(np.mean([m["progress_m"] / m["duration_s"] for m in per])),
        "late_progress_share": r(np.mean([m["late_progress_share"] for m in per])),
        "torso_height_rel": r(np.mean([m["torso_height_rel"] for m in per])),
        "tilt_deg": r(np.mean([m["tilt_deg"] for m in per])),
        "label": run_label(labels), "labels": {k: labels.count(k) for k in sorted(set(labels))},
        "fall_kinds": {k: fell_by.count(k) for k in FALL_KINDS},
        "per_episode": [{"outcome": m["outcome"], "label": lab, "fell_by": how, "duration_s": r(m["duration_s"]),
                         "progress_m": r(m["progress_m"]), "late_progress_share": r(m["late_progress_share"]),
                         "torso_height_rel": r(m["torso_height_rel"]), "tilt_deg": r(m["tilt_deg"])}
                        for m, lab, how in zip(per, labels, fell_by)],
    }


def run_courses(run, genome, act, which: str, task, waypoints: int, courses: int, seed: int, goal_distance: float,
                goal_angle: float) -> dict[str, Any]:
    """Courses of ``waypoints`` goals in a row, as ML-Agents' Crawler's target moves: the first as a single
    episode's (``goal_distance``, ``goal_angle``); when one is reached the next appears at a bearing uniform in
    +-180 deg of the torso's heading and a distance uniform over the run's lessons' range, drawn from
    ``SeedSequence([seed, course, 'cour'])``.  Each goal has the time limit of the farthest one; a fall ends the
    course.  Course c's start is episode c's of a single-goal evaluation (``sim.episodes.episode_rng_state``)."""
    from dataclasses import replace

    from ..sim.backend import make_backend
    from ..world.arena import enclosing

    cfg = run.cfg
    dists = [les.distance for les in cfg.lesson_list()]
    lo, hi = min(dists), max(dists)
    task = replace(task, max_episode_steps=max(task.max_episode_steps, _time_limit_steps(cfg, hi, None)))
    # walls beyond the farthest a course can lead: its first goal, then every other at the lessons' farthest
    sim = make_backend([genome], cfg.body_config(), task, nthread=0, seed=seed, textures=False,
                       world=cfg.world_model(), arena=enclosing(goal_distance + (waypoints - 1) * hi))
    try:
        per = [_course(sim, act, seed, c, waypoints, lo, hi) for c in range(courses)]
    finally:
        sim.close()
    done = [p for p in per if p["outcome"] == "completed"]
    return {
        "version": FORMAT_VERSION, "run": run.name, "policy": which, "world": cfg.world.kind,
        "genome": genome.to_dict(), "courses": courses, "waypoints": waypoints, "seed": int(seed),
        "goal_distance_m": float(goal_distance), "goal_angle_deg": float(goal_angle),
        "waypoint_distance_m": [float(lo), float(hi)], "goal_radius_m": float(task.goal_radius),
        "time_limit_per_goal_s": round(task.max_episode_steps * sim.control_dt, 6),
        "courses_completed": round(len(done) / courses, 6),
        "waypoints_reached_mean": round(float(np.mean([p["waypoints_reached"] for p in per])), 6),
        "falls": round(sum(p["outcome"] == "fell" for p in per) / courses, 6),
        "per_course": per,
    }


def _course(sim, act, seed: int, c: int, waypoints: int, lo: float, hi: float) -> dict[str, Any]:
    """Course c (``run_courses``): one episode per goal (``sim.episodes.play``), each but the first going on from
    where the last one reached its goal."""
    from ..sim.episodes import episode_rng_state, play

    sim.set_rng_states([episode_rng_state(seed, c)])
    rng = np.random.default_rng(np.random.SeedSequence([seed, c, 0x636F7572]))  # 'cour'
    obs, reached, steps = None, 0, 0
    while True:
        eps = play(sim, act, obs=obs)
        steps += int(eps.steps[0])
        if eps.outcomes[0] != "reached goal":
            end = eps.outcomes[0]
            break
        reached += 1
        if reached == waypoints:
            end = "completed"
            break
        w, x, y, z = sim.root_pose(0)[3:7]
        yaw = math.atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z))
        d, b = rng.uniform(lo, hi), yaw + math.radians(rng.uniform(-180.0, 180.0))
        obs = sim.set_goal(0, sim.root_pose(0)[0:2] + d * np.array([math.cos(b), math.sin(b)]))[None, :]
    return {"waypoints_reached": reached, "outcome": end, "duration_s": round(steps * sim.control_dt, 6)}


def describe_courses(doc: dict[str, Any]) -> str:
    lo, hi = doc["waypoint_distance_m"]
    return (f"{doc['run']}: {doc['courses']} courses of {doc['waypoints']} goals (the first {doc['goal_distance_m']:g} m "
            f"within +-{doc['goal_angle_deg']:g} deg, then {lo:g}-{hi:g} m at any bearing; radius "
            f"{doc['goal_radius_m']:g} m, {doc['time_limit_per_goal_s']:g} s a goal), seed {doc['seed']}:\n"
            f"  courses completed {100 * doc['courses_completed']:.0f} %, goals reached per course "
            f"{doc['waypoints_reached_mean']:.1f} of {doc['waypoints']}, falls {100 * doc['falls']:.0f} %")


def check_policy_fits(run, genome, task, act) -> None:
    """UserError unless the policy takes this body's observation (a foreign genome shape or task)."""
    from ..sim.backend import make_backend

    sim = make_backend([genome], run.cfg.body_config(), task, nthread=0, seed=0, world=run.cfg.world_model())
    try:
        obs = sim.reset_env(0)
        try:
            a = np.asarray(act(obs))
        except Exception as e:
            raise UserError(f"the policy of {run.path} does not take this body's observation "
                            f"({obs.shape[0]} numbers): {type(e).__name__}: {e}") from None
        if a.size != sim.nu:
            raise UserError(f"the policy of {run.path} gives {a.size} actions, the body has {sim.nu}")
    finally:
        sim.close()


def fall_counts(doc: dict[str, Any]) -> str:
    """'roll 3, sank 1': how the falls of an evaluation document fell; '' without falls (or a document written
    before ``fall_kinds``)."""
    return ", ".join(f"{k} {v}" for k, v in doc.get("fall_kinds", {}).items() if v)


def describe(doc: dict[str, Any]) -> str:
    """A few lines for a person."""
    t = doc["median_time_to_goal_s"]
    kinds = fall_counts(doc)
    falls = f"{100 * doc['falls']:.0f} %" + (f" ({kinds})" if kinds else "")
    body = f"{doc['body']} body" + (f" changing into another over {doc['morph_seconds']:g} s" if "morph_to" in doc
                                      else "")
    return (f"{doc['run']}: {body}, {doc['episodes']} deterministic episodes, goals "
            f"{doc['goal_distance_m']:g} m away within +-{doc['goal_angle_deg']:g} deg (radius "
            f"{doc['goal_radius_m']:g} m, limit {doc['time_limit_s']:g} s), seed {doc['seed']}:\n"
            f"  arrivals {100 * doc['arrivals']:.0f} %, falls {falls}, median time to goal "
            f"{'-' if t is None else f'{t:.1f} s'}, speed towards the goal {doc['speed_to_goal_mps']:.2f} m/s\n"
            f"  progress in the second half {100 * doc['late_progress_share']:.0f} %, torso at "
            f"{doc['torso_height_rel']:.2f} of its height, tilted {doc['tilt_deg']:.0f} deg; gait: {doc['label']} "
            f"({', '.join(f'{k} {v}' for k, v in doc['labels'].items())})")
