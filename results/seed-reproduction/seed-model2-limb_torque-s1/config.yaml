seed: 1
total_steps: 3000000
population: 10
round_steps: 5000
nthread: 2
checkpoint_every: 1
body:
  actuation: limb_torque
  torque_multiplier: 250.0
  ref_area: 0.05
  armature: 0.1
  damping: 1.0
task:
  max_episode_steps: 500
  frame_skip: 4
  progress_scale: 25.0
  goal_bonus: 100.0
  fall_penalty: 100.0
  torque_cost: 0.01
  reset_noise: 0.02
curriculum:
  lessons:
  - distance: 10.0
    angle: 0.0
    radius: 6.0
    threshold: 0.0
  - distance: 15.0
    angle: 0.0
    radius: 6.0
    threshold: 0.0
  - distance: 20.0
    angle: 5.0
    radius: 6.0
    threshold: 0.0
  - distance: 25.0
    angle: 10.0
    radius: 6.0
    threshold: 10.0
  - distance: 35.0
    angle: 15.0
    radius: 6.0
    threshold: 10.0
  - distance: 55.0
    angle: 30.0
    radius: 6.0
    threshold: 0.0
  start_lesson: 1
  min_lesson_length: 50
  window: 50
ga:
  tournament_size: 3
  crossover_p: 0.5
  mutation_rate: 0.1
  mutation_sigma: 0.35
  init_mutation_rate: 1.0
  mutate: true
  elitism: true
ppo:
  learning_rate: 0.0003
  n_epochs: 5
  minibatches: 4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  net_arch:
  - 256
  - 256
  log_std_init: -2.0
  normalize_obs: true
  normalize_reward: true
  torch_threads: 1
  train_threads: 2
