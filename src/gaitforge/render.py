"""Offscreen rendering of a scene to RGB frames (uint8, H x W x 3), stills of bodies, and captions.

Needs an OpenGL backend without a screen: ``MUJOCO_GL=egl`` (Mesa llvmpipe) or
``osmesa``; importing ``gaitforge`` (or ``ensure_gl``) picks egl when nothing is set.
MuJoCo chooses its backend when it is first imported, so ``gaitforge`` must be
imported before ``mujoco``.

Two price points (measured on 2 CPU cores, Mesa llvmpipe, 640x480):

- cheap (``nice=False``, for videos): no shadows, no reflections, no MSAA, ~50 fps;
- nice (``nice=True``, for stills): shadows, 4x MSAA, ~4-5 fps.

Shadows: the arena is 150 m across, so MuJoCo's default shadow map (sized to the
whole model) is ~5 cm a texel and draws blocky black slabs.  The renderer shrinks
the shadow frustum to ``SHADOW_SPAN`` metres and moves the sun's shadow origin over
the creature every frame, which gives crisp shadows wherever the creature is.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

#: Side (m) of the square around the creature that casts and receives sharp shadows.
SHADOW_SPAN = 16.0


def ensure_gl() -> None:
    """Default MUJOCO_GL to egl when unset and no display is present (before mujoco renders)."""
    if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
        os.environ["MUJOCO_GL"] = "egl"
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")


@dataclass
class View:
    """A free camera aimed at a point: azimuth 0 looks along +x, 90 along +y (deg); elevation < 0 looks down."""

    lookat: tuple[float, float, float]
    distance: float
    azimuth: float = 135.0
    elevation: float = -15.0

    def camera(self):
        import mujoco

        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = self.lookat
        cam.distance = float(self.distance)
        cam.azimuth = float(self.azimuth)
        cam.elevation = float(self.elevation)
        return cam


class Renderer:
    """Wraps ``mujoco.Renderer`` with a camera choice and cheap or nice visual settings.

    Args:
        model: the MjModel to draw (not changed: settings read at context creation are restored).
        height, width: frame size (pixels), at most the model's offscreen buffer (1280x720).
        camera: camera name ('track' follows the torso, 'side'), -1 for the free camera,
            or a ``View`` / ``mujoco.MjvCamera``; ``frame(data, camera=...)`` can override it per frame.
        nice: shadows and 4x MSAA on (slow, ~4-5 fps at 640x480 on CPU); off for long videos.
        shadows, reflections, msaa: override single settings of ``nice`` (msaa: samples, 0 = off).
    """

    def __init__(self, model, height: int = 480, width: int = 640, camera="track",
                 nice: bool = False, *, shadows: bool | None = None, reflections: bool | None = None,
                 msaa: int | None = None):
        ensure_gl()
        import mujoco

        self._mj = mujoco
        self.model = model
        self.camera = camera
        self.shadows = nice if shadows is None else bool(shadows)
        self.reflections = False if reflections is None else bool(reflections)
        samples = (4 if nice else 0) if msaa is None else int(msaa)
        # Both are read once, when the GL context is made: set them, make it, put them back.
        old = (model.vis.quality.offsamples, model.vis.map.shadowclip)
        model.vis.quality.offsamples = samples
        if self.shadows and model.stat.extent > 0:
            model.vis.map.shadowclip = min(float(old[1]), SHADOW_SPAN / 2 / float(model.stat.extent))
        try:
            self._r = mujoco.Renderer(model, height, width)
        finally:
            model.vis.quality.offsamples, model.vis.map.shadowclip = old
        self._opt = mujoco.MjvOption()
        self._scene_flags = {mujoco.mjtRndFlag.mjRND_SHADOW: self.shadows,
                             mujoco.mjtRndFlag.mjRND_REFLECTION: self.reflections}
        self._root = creature_root(model)
        self.height, self.width = height, width

    def _camera(self, camera):
        if isinstance(camera, View):
            return camera.camera()
        return camera

    def frame(self, data, camera=None) -> np.ndarray:
        """One RGB frame of `data` (forward kinematics must be current)."""
        cam = self._camera(self.camera if camera is None else camera)
        self._r.update_scene(data, camera=cam, scene_option=self._opt)
        scn = self._r.scene
        for flag, on in self._scene_flags.items():
            scn.flags[flag] = on
        if self.shadows:
            centre = np.array(data.xpos[self._root] if self._root >= 0 else scn.camera[0].pos, dtype=float)
            for i in range(scn.nlight):
                light = scn.lights[i]
                if not light.headlight and light.castshadow:
                    d = np.array(light.dir, dtype=float)
                    light.pos[:] = centre - d / max(np.linalg.norm(d), 1e-9) * 10.0
        return self._r.render().copy()

    def refresh_hfields(self) -> None:
        """Upload the model's heightfields again: a world rewrites its terrain at every reset."""
        if self._r._gl_context:
            self._r._gl_context.make_current()
        for h in range(self.model.nhfield):
            self._mj.mjr_uploadHField(self.model, self._r._mjr_context, h)

    def close(self) -> None:
        self._r.close()

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# --------------------------------------------------------------------------- bodies

def creature_root(model) -> int:
    """Body id of the creature's root part (the body of the free joint), or -1 without one."""
    import mujoco

    free = np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE)
    return int(model.jnt_bodyid[free[0]]) if free.size else -1


def creature_spheres(model, data) -> tuple[np.ndarray, np.ndarray]:
    """Spheres covering every creature geom at `data`'s pose: (centres (K, 3), radii (K,)).

    The creature is the root part's tree (any body plan).  A capsule gives its two end spheres
    (tight); any other geom its bounding sphere.
    """
    import mujoco

    root = creature_root(model)
    ids = set(np.flatnonzero(model.body_rootid == root).tolist()) if root >= 0 else set()
    centres, radii = [], []
    for g in range(model.ngeom):
        if model.geom_bodyid[g] not in ids:
            continue
        c = np.array(data.geom_xpos[g], dtype=float)
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE:
            axis = np.array(data.geom_xmat[g], dtype=float).reshape(3, 3)[:, 2]
            r, h = float(model.geom_size[g, 0]), float(model.geom_size[g, 1])
            centres += [c + h * axis, c - h * axis]
            radii += [r, r]
        else:
            centres.append(c)
            radii.append(float(model.geom_rbound[g]))
    if not centres:
        return np.array([model.stat.center], dtype=float), np.array([float(model.stat.extent) / 2])
    return np.array(centres), np.array(radii)


def creature_bounds(model, data) -> tuple[np.ndarray, float]:
    """Centre (m, world) of the creature's bounding box and the radius (m) of a sphere holding it."""
    c, r = creature_spheres(model, data)
    lo, hi = (c - r[:, None]).min(axis=0), (c + r[:, None]).max(axis=0)
    return (lo + hi) / 2, float(np.linalg.norm(hi - lo) / 2)


def fit_distance(radius: float, fovy_deg: float = 45.0, margin: float = 1.15) -> float:
    """Camera distance (m) at which a sphere of `radius` fills the frame's height."""
    return margin * radius / math.sin(math.radians(fovy_deg) / 2)


def fit_view(centres: np.ndarray, radii: np.ndarray, azimuth: float = 135.0, elevation: float = -15.0,
             fovy_deg: float = 45.0, aspect: float = 4 / 3, margin: float = 1.12) -> View:
    """The free camera at (azimuth, elevation) closest to the spheres' box centre that still shows them all."""
    lo, hi = (centres - radii[:, None]).min(axis=0), (centres + radii[:, None]).max(axis=0)
    look = (lo + hi) / 2
    az, el = math.radians(azimuth), math.radians(elevation)
    fwd = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    ty = math.tan(math.radians(fovy_deg) / 2)
    tx = ty * aspect
    rel = centres - look
    x, y, z = rel @ right, rel @ up, rel @ fwd
    # A sphere of radius r at lateral offset x and depth z fits when |x| + r <= (d + z) tan(fov / 2)
    # (slightly loose for spheres seen off-axis; the margin covers it).
    need = np.maximum((margin * (np.abs(x) + radii)) / tx, (margin * (np.abs(y) + radii)) / ty) - z
    return View(tuple(look), float(max(need.max(), 0.5)), azimuth, elevation)


def hide_goal(model) -> None:
    """Make the goal marker invisible in `model` (for stills of a body alone)."""
    import mujoco

    from .world.arena import GOAL_DISC, GOAL_POLE

    for name in (GOAL_DISC, GOAL_POLE):
        gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name)
        if gid >= 0:
            model.geom_rgba[gid, 3] = 0.0


def rest_pose(genome, body_cfg=None):
    """(model, data) of a genome standing in its rest pose, goal hidden, kinematics done."""
    import mujoco

    from .body.builder import BodyConfig
    from .world.scene import build_model

    model = build_model(genome, body_cfg or BodyConfig())
    hide_goal(model)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def render_still(genome, body_cfg=None, height: int = 480, width: int = 640, distance: float | None = None,
                 azimuth: float = 135.0, elevation: float = -15.0, nice: bool = True) -> np.ndarray:
    """A still of a genome's body at rest, goal hidden, seen from the front-right three-quarter view.

    `distance` (m) fixes the camera distance (give several bodies the same one to compare
    their sizes); by default the body fills the frame.
    """
    model, data = rest_pose(genome, body_cfg)
    view = still_view(model, data, height, width, azimuth, elevation)
    if distance is not None:
        view.distance = float(distance)
    with Renderer(model, height, width, camera=view, nice=nice) as r:
        return r.frame(data)


def still_view(model, data, height: int, width: int, azimuth: float = 135.0, elevation: float = -15.0) -> View:
    """The camera that frames the creature in `data` for a still of that size."""
    c, r = creature_spheres(model, data)
    return fit_view(c, r, azimuth, elevation, float(model.vis.global_.fovy), width / height)


# --------------------------------------------------------------------------- captions

def write_image(path, img: np.ndarray) -> None:
    """Write an RGB frame (H x W x 3 uint8) as an image file (PNG by the path's suffix)."""
    import imageio.v3 as iio

    iio.imwrite(path, img)


def annotate(frame: np.ndarray, lines: list[str], corner: str = "tl") -> np.ndarray:
    """`frame` with a few lines of white text on a dark box in a corner ('tl' or 'bl'); returns a new array."""
    from PIL import Image, ImageDraw, ImageFont

    img = Image.fromarray(frame)
    draw = ImageDraw.Draw(img, "RGBA")
    size = max(12, frame.shape[0] // 30)
    try:
        font = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        font = ImageFont.load_default()
    pad, gap = 6, 3
    boxes = [draw.textbbox((0, 0), t, font=font) for t in lines]
    w = max((b[2] - b[0] for b in boxes), default=0) + 2 * pad
    line_h = max((b[3] - b[1] for b in boxes), default=size) + gap
    h = line_h * len(lines) + 2 * pad - gap
    x0 = 8
    y0 = 8 if corner == "tl" else frame.shape[0] - h - 8
    draw.rectangle([x0, y0, x0 + w, y0 + h], fill=(0, 0, 0, 150))
    for k, t in enumerate(lines):
        draw.text((x0 + pad, y0 + pad + k * line_h), t, fill=(255, 255, 255, 255), font=font)
    return np.asarray(img)
