# #33, the hip feedback's blended frame on the slope curriculum: configs/stage1_walk_slopes.yaml
# with the design choice hip_feedback_frame 2 (the sensed hip angle (1 - s) times the hip's
# plus s times the thigh's to the vertical, the share s evolved with stage 1's genes), the
# same seed population (runs/stage1_walk_flat; s starts at 0, each walk as it was), seed
# and fitness, so that it compares with runs/stage1_walk_slopes on one budget:
#   nmcpg evolve --config configs/stage1_walk_slopes_blend.yaml --from runs/stage1_walk_flat --out runs/stage1_walk_slopes_blend --workers 1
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
design: {hip_feedback_frame: 2}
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
