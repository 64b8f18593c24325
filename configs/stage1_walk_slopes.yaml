# #33, the curriculum's step from flat ground to slopes for the walkers of
# runs/stage1_walk_flat (which walk flat ground and +1 deg, and fall down 1 deg): flat
# ground at the plant step and half of it, and +-1, +-2 deg, from 0.30 m/s; the walk score,
# full credit at 6 m, each score divided by 1 + P / 0.05; their mean (a fall on one slope
# costs that slope's share). The study's hip feedback, the chosen numerics:
#   nmcpg evolve --config configs/stage1_walk_slopes.yaml --from runs/stage1_walk_flat --out runs/stage1_walk_slopes --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 37
bits: 10
duration: 30.0
numerics: {}  # the chosen numerics (the start's own too)
fitness:
  scenarios:
    - {slope_deg: -1.0}
    - {slope_deg: -2.0}
    - {slope_deg: 1.0}
    - {slope_deg: 2.0}
    - {speed: 0.30}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
