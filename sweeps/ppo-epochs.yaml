# Sample efficiency of PPO's epochs and network widths on the seed's task (docs/DECISIONS.md, "PPO settings of
# the seed's task"): 4 settings x 6 seeds of 1 M steps, compared by lesson entry steps over seeds.
#   gaitforge sweep sweeps/ppo-epochs.yaml --out runs/ppo-epochs --jobs 2 --threads-per-run 1
#   gaitforge sweep-report runs/ppo-epochs
preset: seed
seeds: [0, 1, 2, 3, 4, 5]
steps: 1000000
settings:
  - name: epochs5-net256      # the settings before the choice
    set: [ppo.n_epochs=5, "ppo.net_arch=[256,256]"]
  - name: epochs3-net256
    set: [ppo.n_epochs=3, "ppo.net_arch=[256,256]"]
  - name: epochs2-net256
    set: [ppo.n_epochs=2, "ppo.net_arch=[256,256]"]
  - name: epochs3-net128      # the seed preset's settings
    set: [ppo.n_epochs=3, "ppo.net_arch=[128,128]"]
