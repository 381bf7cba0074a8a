# The seed's four experiments x both actuation modes x seeds 0 and 1: 16 runs of 3 M steps
# (docs/RESULTS.md; results/seed-reproduction holds their small files).
#   gaitforge sweep sweeps/seed-reproduction.yaml --out runs/seed-reproduction --jobs 2
# then gaitforge collect --population --gait runs/seed-reproduction/*/ --out results/seed-reproduction and
# gaitforge results results/seed-reproduction --out docs/RESULTS.md.
# Runs start in this order: seed, then mode, then models 3 4 2 1 (T = 500 first).
seeds: [0, 1]
grid:
  body.actuation: [joint_motor, limb_torque]
  preset: [seed-model3, seed-model4, seed-model2, seed-model1]
name: "{preset}-{body.actuation}"
