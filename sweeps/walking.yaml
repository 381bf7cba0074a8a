# The walking study (docs/WALKING.md; results/walking holds the committed runs' small files):
# co-evolution against the default body alone, on the walking task (the walk-v2 preset, the default when these
# runs were trained: lessons also pass on deterministic exams), 3 seeds of 3 M steps.
#   gaitforge sweep sweeps/walking.yaml --out runs/walking --jobs 2
# then gaitforge collect --far RUN ... --out results/walking and gaitforge walking-results.
preset: walk-v2
seeds: [0, 1, 2]
steps: 3000000
settings:
  - name: coevo              # bodies evolve (the GA breeds and mutates them)
  - name: default-body       # every body the default, no mutation
    set: [search.ga.mutate=false]
