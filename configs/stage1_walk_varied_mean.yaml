# configs/stage1_walk_varied.yaml with the mean of the scenarios' scores instead of their
# product: a walker that falls in one drawn scenario (a push, low friction) keeps the
# credit of the others, so that partial robustness is graded. The same seed population:
#   nmcpg evolve --config configs/stage1_walk_varied_mean.yaml --from runs/stage1_walk_flat --out runs/stage1_walk_varied_mean --workers 1
stage: "1"
population: 30
seed: 35
numerics: chosen  # the chosen numerics (the start's own too)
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
  recurrence_scale: 0.05
