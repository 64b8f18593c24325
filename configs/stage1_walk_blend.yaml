# #33, the hip feedback's blended frame (systems/hip_feedback.py, design choice
# hip_feedback_frame 2: the sensed hip angle (1 - s) times the hip's plus s times the
# thigh's to the vertical, the share s evolved in [0, 1] with stage 1's genes), the
# comparison's fifth arm: configs/stage1_walk_varied_mean.yaml with that design, seeded with
# that run's population after its generation 22 (runs/stage1_walk_varied_mean_g22; s starts
# at 0, where each walk is as it was), the same seed and draws as the other arms. The
# thigh-to-vertical frame (frame 1) made the hop-shufflers of 2026-12-17 walk 10 of 11
# slopes, but switched on at once it fells the walkers:
#   nmcpg evolve --config configs/stage1_walk_blend.yaml --from runs/stage1_walk_varied_mean_g22 --out runs/stage1_walk_blend --workers 1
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
design: {hip_feedback_frame: 2}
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
