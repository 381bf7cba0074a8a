"""gaitforge: evolve a quadruped's body and learn its gait together (MuJoCo + PPO).

Importing the package registers the Gymnasium env ``gaitforge/GoalReach-v0``.
"""

import os as _os

# Headless rendering: MuJoCo picks its OpenGL backend when first imported, so choose
# before anything imports it.  egl works with Mesa's llvmpipe (no GPU, no screen).
if "MUJOCO_GL" not in _os.environ and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "egl"
    _os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

# Same result on any thread count: MKL's strict reproducible mode fixes how a matrix product's sum is split
# across threads (read at MKL's first call, so in time even when torch is already imported); docs/DECISIONS.md.
_os.environ.setdefault("MKL_CBWR", "AUTO,STRICT")

__version__ = "0.1.0"

ENV_ID = "gaitforge/GoalReach-v0"


def _register() -> None:
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="gaitforge.envs:make_goal_reach")


_register()
