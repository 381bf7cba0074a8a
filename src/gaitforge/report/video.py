"""One episode of a body walking to a goal with a trained policy: to MP4 (H.264), GIF, or the live viewer.

The episode runs on the same backend (``sim.backend``, N = 1) the trainer uses, so physics,
goal sampling and episode ends are those of training.  The video has one frame at
the start and one per control step (25 fps at the default 0.01 s x frame skip 4,
real time), so an episode of S steps gives S + 1 frames.

MP4 is written with imageio's bundled ffmpeg (libx264, yuv420p: plays in browsers);
where that cannot be done (no ffmpeg, a writer error, or a path ending in .gif) the
episode goes to an animated GIF at half size instead.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..render import Renderer, View, still_view

#: Frames are this size by default (cheap settings: no shadows, no MSAA).
VIDEO_HEIGHT, VIDEO_WIDTH = 480, 640
#: How many evenly spaced stills the filmstrip keeps.
STRIP_FRAMES = 6


@dataclass
class EpisodeResult:
    """What one rendered episode did and where it went."""

    path: Path | None  #: the video file (None when only watched)
    format: str  #: 'mp4', 'gif' or 'viewer'
    frames: int  #: frames written (steps + 1)
    steps: int  #: control steps taken
    outcome: str  #: 'reached goal', 'fell', 'time out', 'unstable simulation' or 'stopped'
    ret: float  #: episode return
    start_distance: float  #: m from start to goal
    distance: float  #: m from goal at the end
    fps: float
    note: str = ""  #: e.g. why MP4 fell back to GIF
    poster: np.ndarray | None = None  #: the first frame
    strip: list[np.ndarray] = field(default_factory=list)  #: STRIP_FRAMES evenly spaced frames (half size)

    @property
    def seconds(self) -> float:
        return self.steps / self.fps if self.fps else 0.0

    def describe(self) -> str:
        """One line: outcome, time, return, distances."""
        return (f"{self.outcome} after {self.steps} steps ({self.seconds:.1f} s), return {self.ret:.1f}, "
                f"{self.distance:.1f} m from the goal (started {self.start_distance:.1f} m away)")


def outcome_of(reached: bool, fell: bool, unstable: bool, truncated: bool) -> str | None:
    if reached:
        return "reached goal"
    if fell:
        return "fell"
    if unstable:
        return "unstable simulation"
    if truncated:
        return "time out"
    return None


class _Writer:
    """Streams frames to MP4, falling back to GIF (half size) if MP4 cannot be written."""

    def __init__(self, path: Path, fps: float):
        self.fps = fps
        self.note = ""
        self._w = None
        self._gif_frames: list[np.ndarray] | None = None
        if path.suffix.lower() == ".gif":
            self.path, self.format = path, "gif"
            self._gif_frames = []
            return
        try:
            import imageio.v2 as iio2
            import imageio_ffmpeg  # noqa: F401  (the bundled ffmpeg binary)

            self._w = iio2.get_writer(str(path), format="FFMPEG", mode="I", fps=fps, codec="libx264",
                                      quality=7, pixelformat="yuv420p", macro_block_size=16,
                                      ffmpeg_log_level="error")
            self.path, self.format = path, "mp4"
        except Exception as e:  # no ffmpeg, no codec: a GIF still shows the walk
            self.note = f"MP4 could not be written ({type(e).__name__}: {e}); wrote a GIF instead"
            self.path, self.format = path.with_suffix(".gif"), "gif"
            self._gif_frames = []

    def add(self, frame: np.ndarray) -> None:
        if self._gif_frames is not None:
            self._gif_frames.append(np.ascontiguousarray(frame[::2, ::2]))
            return
        self._w.append_data(frame)

    def close(self) -> None:
        if self._w is not None:
            self._w.close()
        elif self._gif_frames is not None:
            import imageio.v3 as iio

            frames = self._gif_frames or [np.zeros((2, 2, 3), np.uint8)]
            iio.imwrite(self.path, np.stack(frames), extension=".gif", duration=1000.0 / self.fps, loop=0)


#: The follow camera looks this much to the left of the walking direction (deg): the body walks left to right.
FOLLOW_AZIMUTH = 60.0
FOLLOW_ELEVATION = -18.0
#: ... from this many times the distance that frames the body at rest.
FOLLOW_ZOOM = 1.7


def follow_view(centre: np.ndarray, heading: float, distance: float) -> View:
    """A camera beside and a little behind a creature walking along `heading` (rad)."""
    return View(tuple(centre), distance, math.degrees(heading) + FOLLOW_AZIMUTH, FOLLOW_ELEVATION)


def record_episode(genome, body_cfg, task_cfg, act: Callable[[np.ndarray], np.ndarray], path: str | Path | None, *,
                   seed: int = 0, steps: int | None = None, height: int = VIDEO_HEIGHT, width: int = VIDEO_WIDTH,
                   label: str = "", progress: bool = True, viewer: bool = False, world=None) -> EpisodeResult:
    """Run one deterministic episode of `genome` under policy `act` and render it.

    Args:
        genome, body_cfg, task_cfg: the body, how it is built, and the lesson (goal distance, angle).
        act: obs (92,) -> action (33,), e.g. ``learn.ppo.load_policy(...)``.
        path: MP4 (or .gif) to write; None with ``viewer=True``.
        seed: seeds the goal's direction and the reset noise.
        steps: at most this many control steps (default: the task's episode limit).
        label: text for the top-left caption (e.g. 'run tiny, generation 4').
        progress: tqdm progress bar on stderr (shown when stderr is a terminal).
        viewer: show the episode in MuJoCo's interactive viewer (needs a display) instead of writing a file.
        world: the world (``world.kinds``; None: flat), its terrain drawn as the episode made it.
    """
    from ..sim.backend import make_backend
    from ..render import annotate

    limit = int(steps) if steps is not None else int(task_cfg.max_episode_steps)
    if limit < 1:
        raise ValueError(f"steps must be >= 1, got {limit}")
    if limit > task_cfg.max_episode_steps:
        from dataclasses import replace

        task_cfg = replace(task_cfg, max_episode_steps=limit)
    sim = make_backend([genome], body_cfg, task_cfg, nthread=0, seed=seed, world=world)
    try:
        obs = sim.reset_env(0)
        model = sim.model(0)
        fps = 1.0 / sim.control_dt
        start = sim.goal_distance(0)
        data = sim.data(0)
        goal_dir = sim.goal_position(0) - sim.root_position(0)[0:2]
        heading = math.atan2(goal_dir[1], goal_dir[0])
        frame_dist = FOLLOW_ZOOM * still_view(model, data, height, width, math.degrees(heading) + FOLLOW_AZIMUTH,
                                              FOLLOW_ELEVATION).distance
        if viewer:
            return _watch(sim, act, obs, limit, fps, start, genome.plan.root)

        writer = _Writer(Path(path), fps)
        renderer = Renderer(model, height, width, nice=False)
        stride = max(1, limit // (4 * STRIP_FRAMES))
        kept: list[np.ndarray] = []
        ret, outcome, n = 0.0, None, 0
        look = sim.root_position(0)
        poster = None
        bar = None
        if progress and limit >= 50:
            from tqdm import tqdm

            bar = tqdm(total=limit + 1, unit="frame", desc="rendering", leave=False, file=sys.stderr,
                       disable=None, dynamic_ncols=True)

        def shoot(k: int) -> None:
            nonlocal look, poster
            d = sim.data(0)
            look = 0.85 * look + 0.15 * sim.root_position(0)  # smooth the bounce
            img = renderer.frame(d, camera=follow_view(look, heading, frame_dist))
            lines = [label] if label else []
            lines.append(f"t {k / fps:5.1f} s   {sim.goal_distance(0):5.1f} m to goal   return {ret:7.1f}")
            if outcome:
                lines.append(outcome)
            img = annotate(img, lines)
            writer.add(img)
            if poster is None:
                poster = img
            if k % stride == 0:
                kept.append(np.ascontiguousarray(img[::2, ::2]))
            if bar is not None:
                bar.update(1)

        try:
            shoot(0)
            while n < limit and outcome is None:
                r = sim.step(np.asarray(act(obs), dtype=np.float64)[None, :])
                n += 1
                ret += float(r.reward[0])
                obs = r.obs[0]
                outcome = outcome_of(bool(r.reached[0]), bool(r.fell[0]), bool(r.unstable[0]), bool(r.truncated[0]))
                shoot(n)
        finally:
            if bar is not None:
                bar.close()
            renderer.close()
            writer.close()
        if outcome is None:
            outcome = "time out"
        pick = np.unique(np.linspace(0, len(kept) - 1, min(STRIP_FRAMES, len(kept))).round().astype(int))
        return EpisodeResult(writer.path, writer.format, n + 1, n, outcome, ret, start, sim.goal_distance(0), fps,
                             writer.note, poster, [kept[i] for i in pick])
    finally:
        sim.close()


def _watch(sim, act, obs, limit: int, fps: float, start: float, root: str) -> EpisodeResult:
    """Play episodes in MuJoCo's passive viewer in real time until it is closed (or `limit` steps in one)."""
    import mujoco.viewer

    model = sim.model(0)
    data = sim.data(0)
    ret, n, outcome = 0.0, 0, "stopped"
    with mujoco.viewer.launch_passive(model, data) as v:
        v.cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        v.cam.trackbodyid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root)
        v.cam.distance = 6.0
        while v.is_running():
            t0 = time.perf_counter()
            r = sim.step(np.asarray(act(obs), dtype=np.float64)[None, :])
            n += 1
            ret += float(r.reward[0])
            obs = r.obs[0]
            done = outcome_of(bool(r.reached[0]), bool(r.fell[0]), bool(r.unstable[0]),
                              bool(r.truncated[0]) or n >= limit)
            with v.lock():
                sim.data(0)  # copies the new state into `data`
            v.sync()
            if done:
                outcome = done
                print(f"episode: {outcome} after {n} steps, return {ret:.1f}; starting another (close the window to stop)")
                obs, ret, n = sim.reset_env(0), 0.0, 0
            time.sleep(max(0.0, 1.0 / fps - (time.perf_counter() - t0)))
    return EpisodeResult(None, "viewer", 0, n, outcome, ret, start, sim.goal_distance(0), fps)


def world_still(genome, body_cfg, task_cfg, world, path: str | Path, *, seed: int = 0, height: int = 360,
                width: int = 640) -> Path:
    """A PNG of `genome` standing at its start in `world`, seen from behind and above, looking toward its goal
    (the episode's terrain as the reset of seed `seed` drew it)."""
    from ..sim.backend import make_backend
    from .build import _imwrite

    sim = make_backend([genome], body_cfg, task_cfg, nthread=0, seed=seed, world=world)
    try:
        sim.reset_env(0)
        data = sim.data(0)
        start_xy = sim.root_position(0)[0:2]
        to_goal = sim.goal_position(0) - start_xy
        heading = math.atan2(to_goal[1], to_goal[0])
        ahead = start_xy + 4.0 * np.array([math.cos(heading), math.sin(heading)])
        look = (float(ahead[0]), float(ahead[1]), sim.terrain_height(0, float(ahead[0]), float(ahead[1])))
        view = View(look, 10.0, math.degrees(heading) + 25.0, -18.0)  # from behind the body, toward the goal
        with Renderer(sim.model(0), height, width, camera=view, nice=True) as r:
            img = r.frame(data)
        label = f"world: {sim.world.kind}"
        from ..render import annotate

        _imwrite(Path(path), annotate(img, [label]))
        return Path(path)
    finally:
        sim.close()
