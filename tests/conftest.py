"""Import gaitforge before anything imports mujoco: it picks the headless GL backend and registers the env."""

import gaitforge  # noqa: F401
