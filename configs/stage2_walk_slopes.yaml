# #33, stage 2 our way on the converged physics: the NM genes and the gait (the stage-1
# genes at a low mutation rate, evolve_base), from the varied stage-1 walkers
# (runs/stage1_walk_varied_mean's last population: their champion walks -2..0 deg and
# falls on +1 deg and steeper). Every generation walks flat ground at half the plant step,
# +5 and -5 deg, and three scenarios drawn from slopes in [-5, 5] deg, starts, friction and
# masses; the walk score; their mean (a fall costs its own share). The champion is chosen
# on a held-out set of slopes and starts:
#   nmcpg evolve --config configs/stage2_walk_slopes.yaml --from runs/stage1_walk_varied_mean --out runs/stage2_walk_slopes --workers 1
stage: "2"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 61
bits: 10
duration: 30.0
evolve_base: true
base_mutation_rate: 0.02
numerics: {}  # the chosen numerics (the start's own too)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
    - {slope_deg: 5.0}
    - {slope_deg: -5.0}
  draw:
    count: 3
    slope_deg: [-5.0, 5.0]
    speed: [0.25, 0.35]
    friction: [0.8, 1.2]
    mass_scale: [0.95, 1.05]
  validation:
    - {slope_deg: 5.0}
    - {slope_deg: 3.0}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
    - {slope_deg: -3.0}
    - {slope_deg: -5.0}
    - {speed: 0.25}
    - {speed: 0.35}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
