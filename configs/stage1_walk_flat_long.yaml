# #33, the foot's length on the same budget: configs/stage1_walk_flat.yaml (the design
# change that found the first converged walks, from the same start, runs/stage1_robust, the
# same seed) with the 0.36-m-long foot (PlantConfig.sole_contacts long_heel_toe: the study's
# table read as d x w = 0.10 x 0.36 with 0.36 the length) instead of the URDF's 0.10 m.
# Compare with runs/stage1_walk_flat generation by generation:
#   nmcpg evolve --config configs/stage1_walk_flat_long.yaml --from runs/stage1_robust --out runs/stage1_walk_flat_long --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 34
bits: 10
duration: 30.0
numerics: {plant: {sole_contacts: long_heel_toe}}  # the chosen numerics, the long foot
fitness:
  scenarios:
    - {speed: 0.30}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
