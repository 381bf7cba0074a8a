"""Offscreen rendering of a scene to RGB frames (uint8, H x W x 3).

Needs an OpenGL backend without a screen: ``MUJOCO_GL=egl`` (Mesa llvmpipe) or
``osmesa``; ``ensure_gl`` picks egl when nothing is set.
"""

from __future__ import annotations

import os

import numpy as np


def ensure_gl() -> None:
    """Default MUJOCO_GL to egl when unset and no display is present (before mujoco renders)."""
    if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
        os.environ["MUJOCO_GL"] = "egl"
        os.environ.setdefault("PYOPENGL_PLATFORM", "egl")


class Renderer:
    """Wraps ``mujoco.Renderer`` with a camera choice and cheap or nice visual settings.

    Args:
        model: the MjModel to draw.
        height, width: frame size (pixels), at most the model's offscreen buffer (1280x720).
        camera: camera name ('track' follows the torso) or -1 for the free camera.
        nice: shadows and reflections on (slow, ~7 fps at 640x480 on CPU); off for long videos.
    """

    def __init__(self, model, height: int = 480, width: int = 640, camera: str | int = "track", nice: bool = False):
        ensure_gl()
        import mujoco

        self._mj = mujoco
        self.model = model
        self.camera = camera
        self._r = mujoco.Renderer(model, height, width)
        self._opt = mujoco.MjvOption()
        self._scene_flags = {mujoco.mjtRndFlag.mjRND_SHADOW: nice, mujoco.mjtRndFlag.mjRND_REFLECTION: nice}

    def frame(self, data) -> np.ndarray:
        """One RGB frame of `data` (forward kinematics must be current)."""
        self._r.update_scene(data, camera=self.camera, scene_option=self._opt)
        for flag, on in self._scene_flags.items():
            self._r.scene.flags[flag] = on
        return self._r.render().copy()

    def close(self) -> None:
        self._r.close()
