# Stage 1 on scenarios drawn anew each generation (#22, build item 3): every generation
# walks six scenarios drawn from slopes in [-2, 2] deg and start speeds in [0.25, 0.35]
# m/s (one draw for the whole generation), so no fixed set of trials can be fitted
# (runs/stage1_slopes fitted its six). Each trial scores (t / 30 s) x (0.05 + 0.95 x
# distance / 3 m), divided by 1 + P / 0.05 (P the walk's recurrence error: 0 for a
# periodic walk), their product the fitness. The champion is chosen on a fixed validation
# set: flat ground and +-1.5 deg from 0.25, 0.30 and 0.35 m/s. Seeded with
# runs/stage1_slopes_starts' last population:
#   nmcpg evolve --config configs/stage1_draw.yaml --from runs/stage1_slopes_starts --out runs/stage1_draw
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 83
bits: 10
duration: 30.0
fitness:
  draw:
    count: 6
    slope_deg: [-2.0, 2.0]
    speed: [0.25, 0.35]
  validation:
    - {slope_deg: 0.0, speed: 0.25}
    - {slope_deg: 0.0, speed: 0.30}
    - {slope_deg: 0.0, speed: 0.35}
    - {slope_deg: 1.5, speed: 0.25}
    - {slope_deg: 1.5, speed: 0.30}
    - {slope_deg: 1.5, speed: 0.35}
    - {slope_deg: -1.5, speed: 0.25}
    - {slope_deg: -1.5, speed: 0.30}
    - {slope_deg: -1.5, speed: 0.35}
  score: level
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
  recurrence_scale: 0.05
