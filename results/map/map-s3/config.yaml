config_version: 6
seed: 3
total_steps: 3000000
population: 10
round_steps: 10000
fitness: mean_return
nthread: 2
checkpoint_every: 5
champion_episodes: 4
body:
  plan: quadruped
  actuation: pd_target
  torque_multiplier: 250.0
  ref_area: 0.05
  density: 1000.0
  armature: 0.1
  damping: 1.0
  stiffness: 2000.0
  pd_kp: 2000.0
  pd_kv: 20.0
  muscle_tone: 0.0
  muscle_reflex_kp: 0.0
  muscle_reflex_kv: 0.0
  tapered: false
task:
  kind: walk
  max_episode_steps: 1000
  frame_skip: 4
  reset_noise: 0.02
  max_tilt_deg: 50.0
  min_height_frac: 0.5
  target_speed: 1.0
  rewards:
    walk: 1.0
    arrival: 10.0
    action: 0.01
    fall: 10.0
    healthy: 0.0
    retreat: 1.2
    upright: 0.0
    ang_vel_xy: 0.0
    lin_vel_z: 0.0
  height_scan: false
  goal_obs_max: 25.0
  history: 0
  progress_scale: 25.0
  goal_bonus: 100.0
  fall_penalty: 100.0
  torque_cost: 0.01
curriculum:
  lessons:
  - distance: 15.0
    angle: 0.0
    radius: 6.0
    threshold: 0.8
    time_limit: 20.0
    relief: 1.0
    relief_spread: 0.0
  - distance: 15.0
    angle: 30.0
    radius: 6.0
    threshold: 0.8
    time_limit: 20.0
    relief: 1.0
    relief_spread: 0.0
  - distance: 20.0
    angle: 60.0
    radius: 6.0
    threshold: 0.8
    time_limit: 30.0
    relief: 1.0
    relief_spread: 0.0
  - distance: 20.0
    angle: 120.0
    radius: 6.0
    threshold: 0.8
    time_limit: 36.0
    relief: 1.0
    relief_spread: 0.0
  - distance: 25.0
    angle: 180.0
    radius: 6.0
    threshold: 0.8
    time_limit: 40.0
    relief: 1.0
    relief_spread: 0.0
  start_lesson: 0
  min_lesson_length: 100
  window: 100
  metric: arrivals
  exam_episodes: 20
  exam_every: 5
  exam_from: 0.5
  judged_share: 0.3
search:
  algorithm: map_elites
  ga:
    tournament_size: 3
    crossover_p: 0.5
    mutation_rate: 0.1
    mutation_sigma: 0.35
    init_mutation_rate: 1.0
    mutate: true
    elitism: true
  cmaes:
    sigma0: 0.35
    repair_penalty: 10.0
  map_elites:
    descriptors:
    - leg_torso_length
    - mass
    ranges: []
    cells:
    - 10
    - 10
    emitter: iso_line
    emitters: 1
    iso_sigma: 0.1
    line_sigma: 0.2
    sigma: 0.1
    init_sigma: 0.35
    objective: fitness
ppo:
  learning_rate: 0.0003
  anneal_lr: false
  n_epochs: 5
  minibatches: 8
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  net_arch:
  - 128
  - 128
  genome_film: false
  mirror_coef: 0.0
  log_std_init: -1.6
  normalize_obs: true
  normalize_reward: true
  torch_threads: 1
  train_threads: 2
world:
  kind: flat
  flat: {}
  amphibious:
    density: 1000.0
    viscosity: 0.0009
    depth: 0.8
    shore: 2.5
    width: 6.0
    bank: 2.0
  rough:
    amplitude: 0.08
    scale: 1.0
  slope:
    grade: 0.1
  steps:
    height: 0.05
    tread: 1.5
  water:
    density: 1000.0
    viscosity: 0.0009
    depth: 0.8
    shore: 2.5
drawn_bodies:
  count: 0
  distribution: random
  sigma: 0.35
  sigma_start: 0.0
  widen_share: 0.5
  curriculum: false
  replay: 0
push:
  speed: 0.0
  interval: 5.0
start_body: {}
