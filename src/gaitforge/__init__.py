"""gaitforge: evolve a quadruped's body and learn its gait together (MuJoCo + PPO).

Importing the package registers the Gymnasium env ``gaitforge/GoalReach-v0``.
"""

import os as _os

# Headless rendering: MuJoCo picks its OpenGL backend when first imported, so choose
# before anything imports it.  egl works with Mesa's llvmpipe (no GPU, no screen).
if "MUJOCO_GL" not in _os.environ and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "egl"
    _os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

# The numerical libraries' kernels (GAITFORGE_NUMERICS, numerics.py): set before numpy and torch load.  Either
# mode fixes MKL's split of a sum across threads, so a thread count never changes a result (docs/DECISIONS.md).
from . import numerics as _numerics  # noqa: E402  (imports only the standard library)

_numerics.apply()

__version__ = "0.1.0"

ENV_ID = "gaitforge/GoalReach-v0"


def _register() -> None:
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="gaitforge.envs:make_goal_reach")


_register()
