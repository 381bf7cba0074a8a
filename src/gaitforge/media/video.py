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

from ..render import Renderer, View, annotate, still_view, write_image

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
    """Run one deterministic episode of `genome` under policy `act` (``sim.episodes.play``) and render it.

    Args:
        genome, body_cfg, task_cfg: the body, how it is built, and the lesson (goal distance, angle).
        act: obs (92,) -> action (33,), e.g. ``learn.policy.load_policy(...)``.
        path: MP4 (or .gif) to write; None with ``viewer=True``.
        seed: seeds the goal's direction and the reset noise.
        steps: at most this many control steps (default: the task's episode limit; a longer one lifts the limit).
        label: text for the top-left caption (e.g. 'run tiny, generation 4').
        progress: tqdm progress bar on stderr (shown when stderr is a terminal).
        viewer: show the episode in MuJoCo's interactive viewer (needs a display) instead of writing a file.
        world: the world (``world.kinds``; None: flat), its terrain drawn as the episode made it.
    """
    from ..sim.backend import make_backend
    from ..sim.episodes import play

    limit = int(steps) if steps is not None else int(task_cfg.max_episode_steps)
    if limit < 1:
        raise ValueError(f"steps must be >= 1, got {limit}")
    if limit > task_cfg.max_episode_steps:
        from dataclasses import replace

        task_cfg = replace(task_cfg, max_episode_steps=limit)
    sim = make_backend([genome], body_cfg, task_cfg, nthread=0, seed=seed, world=world)
    try:
        obs = sim.reset_env(0)
        if viewer:
            return _watch(sim, act, obs, limit, genome.plan.root)
        film = _Film(sim, Path(path), height, width, label, limit, progress)
        try:
            eps = play(sim, act, obs=obs[None, :], limit=limit, watch=[film])
        finally:
            film.close()
        return film.result(sim, eps)
    finally:
        sim.close()


class _Film:
    """A watcher (``sim.episodes.play``) that films env 0 from a follow camera: a captioned frame after the reset
    and after every control step, streamed to the video file; keeps the first frame and a strip of stills."""

    def __init__(self, sim, path: Path, height: int, width: int, label: str, limit: int, progress: bool):
        model, data = sim.model(0), sim.data(0)
        self.fps = 1.0 / sim.control_dt
        self.start = sim.goal_distance(0)
        goal_dir = sim.goal_position(0) - sim.root_position(0)[0:2]
        self.heading = math.atan2(goal_dir[1], goal_dir[0])
        self.distance = FOLLOW_ZOOM * still_view(model, data, height, width,
                                                 math.degrees(self.heading) + FOLLOW_AZIMUTH, FOLLOW_ELEVATION).distance
        self.writer = _Writer(path, self.fps)
        self.renderer = Renderer(model, height, width, nice=False)
        self.label = label
        self.stride = max(1, limit // (4 * STRIP_FRAMES))
        self.kept: list[np.ndarray] = []
        self.look = sim.root_position(0)
        self.poster = None
        self.bar = None
        if progress and limit >= 50:
            from tqdm import tqdm

            self.bar = tqdm(total=limit + 1, unit="frame", desc="rendering", leave=False, file=sys.stderr,
                            disable=None, dynamic_ncols=True)

    def __call__(self, sim, eps, r) -> None:
        k, ret = int(eps.steps[0]), float(eps.returns[0])
        d = sim.data(0)
        self.look = 0.85 * self.look + 0.15 * sim.root_position(0)  # smooth the bounce
        img = self.renderer.frame(d, camera=follow_view(self.look, self.heading, self.distance))
        lines = [self.label] if self.label else []
        lines.append(f"t {k / self.fps:5.1f} s   {sim.goal_distance(0):5.1f} m to goal   return {ret:7.1f}")
        if r is not None and (r.terminated[0] or r.truncated[0]):  # the episode's own end (not a cut at `steps`)
            lines.append(eps.outcomes[0])
        img = annotate(img, lines)
        self.writer.add(img)
        if self.poster is None:
            self.poster = img
        if k % self.stride == 0:
            self.kept.append(np.ascontiguousarray(img[::2, ::2]))
        if self.bar is not None:
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        self.renderer.close()
        self.writer.close()

    def result(self, sim, eps) -> EpisodeResult:
        n, kept = int(eps.steps[0]), self.kept
        pick = np.unique(np.linspace(0, len(kept) - 1, min(STRIP_FRAMES, len(kept))).round().astype(int))
        return EpisodeResult(self.writer.path, self.writer.format, n + 1, n, eps.outcomes[0], float(eps.returns[0]),
                             self.start, sim.goal_distance(0), self.fps, self.writer.note, self.poster,
                             [kept[i] for i in pick])


def _watch(sim, act, obs, limit: int, root: str) -> EpisodeResult:
    """Play episodes in MuJoCo's passive viewer in real time until it is closed (or `limit` steps in one)."""
    import mujoco.viewer

    from ..sim.episodes import play

    model, data, fps, start = sim.model(0), sim.data(0), 1.0 / sim.control_dt, sim.goal_distance(0)
    with mujoco.viewer.launch_passive(model, data) as v:
        v.cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        v.cam.trackbodyid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, root)
        v.cam.distance = 6.0
        t0 = [time.perf_counter()]

        def show(sim, eps, r) -> None:
            if r is None:
                return
            with v.lock():
                sim.data(0)  # copies the new state into `data`
            v.sync()
            time.sleep(max(0.0, 1.0 / fps - (time.perf_counter() - t0[0])))
            t0[0] = time.perf_counter()
            if not v.is_running():
                eps.stop()

        while True:
            eps = play(sim, act, obs=obs[None, :], limit=limit, watch=[show])
            if eps.outcomes[0] == "stopped":
                break
            print(f"episode: {eps.outcomes[0]} after {eps.steps[0]} steps, return {eps.returns[0]:.1f}; starting "
                  "another (close the window to stop)")
            obs = sim.reset_env(0)
    return EpisodeResult(None, "viewer", 0, int(eps.steps[0]), "stopped", float(eps.returns[0]), start,
                         sim.goal_distance(0), fps)


def world_still(genome, body_cfg, task_cfg, world, path: str | Path, *, seed: int = 0, height: int = 360,
                width: int = 640) -> Path:
    """A PNG of `genome` standing at its start in `world`, seen from behind and above, looking toward its goal
    (the episode's terrain as the reset of seed `seed` drew it)."""
    from ..sim.backend import make_backend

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
        write_image(Path(path), annotate(img, [f"world: {sim.world.kind}"]))
        return Path(path)
    finally:
        sim.close()
