"""PPO for one policy shared by a population of bodies.

``config`` its settings (run config section ``ppo``); ``ppo.Learner`` a round: a rollout, then SB3's update;
``rollout`` the rollout into SB3's buffer; ``normalise`` the observation normaliser (and the training-time
VecNormalize); ``policy`` a saved or live policy's deterministic actions, and the one loader of a run's policy;
``sb3_adapter`` every stable-baselines3 internal the others rely on.
"""
