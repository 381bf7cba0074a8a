# The walking study (docs/WALKING.md; results/walking holds the committed runs' small files):
# co-evolution against the default body alone, on the walking task (the default preset), 3 seeds of 3 M steps;
# and co-evolution whose lessons may also pass on deterministic exams (curriculum.exam_episodes).
#   gaitforge sweep sweeps/walking.yaml --out runs/walking --jobs 2
# then bash scripts/collect.sh --dest results/walking --far RUN ... and gaitforge walking-results.
preset: default
seeds: [0, 1, 2]
steps: 3000000
settings:
  - name: coevo              # bodies evolve (the GA breeds and mutates them)
  - name: default-body       # every body the default, no mutation
    set: [search.ga.mutate=false]
  - name: coevo-exam         # co-evolution; a lesson may also pass on 20 deterministic exam episodes
    set: [curriculum.exam_episodes=20]
