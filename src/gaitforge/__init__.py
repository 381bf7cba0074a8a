"""gaitforge: evolve a quadruped's body and learn its gait together (MuJoCo + PPO).

Importing the package registers the Gymnasium env ``gaitforge/GoalReach-v0``.
"""

import os as _os

# Headless rendering: MuJoCo picks its OpenGL backend when first imported, so choose
# before anything imports it.  egl works with Mesa's llvmpipe (no GPU, no screen).
if "MUJOCO_GL" not in _os.environ and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "egl"
    _os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

# Same result on any thread count: by default MKL splits a matrix product's sum differently for 1 and 2
# threads on some CPUs (seen on an AVX-512/AMX Xeon: PPO's weight gradients differed in the last bit
# for minibatches of 1,000+), so a run with --threads 1 drifted from one with 2.  MKL's strict
# reproducible mode fixes the split (read at MKL's first call, so setting it here is in time even when
# torch is already imported).  No cost measured end to end: alternating 30 k-step `bench --only train`
# runs, 3 each, gave 3,978 steps/s without it and 4,023 with it.
_os.environ.setdefault("MKL_CBWR", "AUTO,STRICT")

__version__ = "0.1.0"

ENV_ID = "gaitforge/GoalReach-v0"


def _register() -> None:
    import gymnasium

    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="gaitforge.envs:make_goal_reach")


_register()
