# The curriculum's second step (#33): configs/stage1_varied.yaml's scenarios and held-out
# set, with a walk's full credit at 6 m in 30 s (0.2 m/s; the first step's 3 m let a 0.15-m/s
# shuffle score as a walk) and each score divided by 1 + P / 0.05 (P the walk's recurrence
# error: 0 for a periodic walk). Seeded with runs/stage1_varied's last population (13
# generations of the first step):
#   nmcpg evolve --config configs/stage1_varied_b.yaml --from runs/stage1_varied --out runs/stage1_varied_b --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 32
bits: 10
duration: 30.0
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
  score: level
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
