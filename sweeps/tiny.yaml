# A smoke test of gaitforge sweep: 2 settings x 2 seeds of the tiny preset (2,000 steps each, ~10 s a run).
#   gaitforge sweep sweeps/tiny.yaml --out runs/tiny-sweep
# Fields: see gaitforge/sweep/spec.py (SweepSpec) or docs/SWEEPS.md.
preset: tiny
seeds: [0, 1]
grid:
  ppo.n_epochs: [3, 1]
