# configs/stage1_walk_varied_mean.yaml with the recurrence term five times stronger
# (1 + P / 0.01, the one runs/stage1_robust evolved under, P the trial's recurrence error
# over its last 10 s): the varied walkers wander near an unstable orbit (recurrence error
# 0.02-0.04 a stride), and a limit cycle that attracts wants a walk that repeats. Seeded
# with that run's last population, the same seed and draws:
#   nmcpg evolve --config configs/stage1_walk_orbit.yaml --from runs/stage1_walk_varied_mean --out runs/stage1_walk_orbit --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 35
bits: 10
duration: 30.0
numerics: {}  # the chosen numerics (the start's own too)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
  draw:
    count: 4
    slope_deg: [-2.0, 2.0]
    speed: [0.22, 0.38]
    friction: [0.6, 1.4]
    mass_scale: [0.9, 1.1]
    push_force: [-7.0, 7.0]
  validation:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
    - {push_force: 5.0}
    - {push_force: -5.0}
    - {friction: 0.5}
    - {friction: 1.5}
    - {mass_scale: 0.9}
    - {mass_scale: 1.1}
    - {step_scale: 0.5}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.01
