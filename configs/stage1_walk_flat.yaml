# #33, a change of design after the walk score stalled on the hop-shufflers' populations
# (runs/stage1_walk, runs/stage1_walk_hip: their 7-cm steps are the gait itself, no
# mutation lengthens them): start from walkers instead, the 2026-12-15 stage-1 population
# (runs/stage1_robust, made on the previous numerics, where its walks fall within 6 s on
# the chosen ones), and ask first for a converged walk on flat ground: the plant step and
# half of it, the walk score (a hop or a shuffle earns little), full credit at 6 m in 30 s,
# each score divided by 1 + P / 0.05. The study's hip feedback (frame 0), the chosen
# numerics (not the start's own):
#   nmcpg evolve --config configs/stage1_walk_flat.yaml --from runs/stage1_robust --out runs/stage1_walk_flat --workers 1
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
numerics: {}  # the chosen numerics (model.numerics.Numerics()), not the start's own
fitness:
  scenarios:
    - {speed: 0.30}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
