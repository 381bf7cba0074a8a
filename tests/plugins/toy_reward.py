"""A toy reward term from outside the package: the torso's height (m) each step, weight 0.5 by default
(``task.rewards.torso_height``).  Importing the module adds it."""

from gaitforge.task.walk import StepContext, reward_term

TERM = "torso_height"


@reward_term(TERM, weight=0.5)
def torso_height(step: StepContext):
    return step.qpos[:, 2]
