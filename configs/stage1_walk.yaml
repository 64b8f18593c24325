# The curriculum's third step (#33): configs/stage1_varied_b_vertical.yaml (the thighs'
# angles to the vertical, drawn physics and terrain, 12 held-out cells) with the "walk"
# score: each level score times the trial's walk credit (gait.walk_credit: 1 for flight
# <= 15 % and steps >= 0.15 m), since the second step evolved hop-shuffles (27-41 % flight,
# 7-cm steps) that distance and periodicity credit as walks. From the second step's
# population (add --resume to continue):
#   nmcpg evolve --config configs/stage1_walk.yaml --from runs/stage1_varied_b_vertical --out runs/stage1_walk --workers 1
# (From runs/stage1_robust's walkers of 2026-12-15 instead, five generations scored 0 to
# 1e-13: that population falls on the chosen numerics with this frame; stopped.)
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 33
design: {hip_feedback_frame: 1}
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
  score: walk
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
