# #33, the curriculum's second step for the walkers of runs/stage1_walk_flat (a converged
# flat walk, 8 generations from runs/stage1_robust): physics and terrain drawn anew each
# generation (four draws: slope [-2, 2] deg, start 0.22-0.38 m/s, friction 0.6-1.4, masses
# x 0.9-1.1, push [-7, 7] N; and flat ground at half the step), the walk score (a hop or a
# shuffle earns little), full credit at 6 m, each score divided by 1 + P / 0.05; the
# champion chosen on 12 held-out cells. The study's hip feedback (frame 0):
#   nmcpg evolve --config configs/stage1_walk_varied.yaml --from runs/stage1_walk_flat --out runs/stage1_walk_varied --workers 1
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
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
