# Stage 2 on scenarios drawn anew each generation (#22, build item 3): every generation
# walks six scenarios drawn from slopes in [-5, 5] deg and start speeds in [0.25, 0.35]
# m/s (one draw for the whole generation), so no fixed set of trials can be fitted. Each
# trial scores (t / 30 s) x (0.05 + 0.95 x distance / 3 m), their product the fitness.
# The champion is chosen on the fixed validation set, #22's fifteen must-show pairs
# (flat ground and +-5 deg from 0.25-0.35 m/s). Every gene evolves (the stage-1 genes at a
# fifth of the mutation rate), the incline neuron's too. Seeded with the slope-tolerant
# stage 1 (runs/stage1_slopes_starts: 32 of 35 slope-start pairs within +-1.5 deg):
#   nmcpg evolve --config configs/stage2_draw.yaml --from runs/stage1_slopes_starts --out runs/stage2_draw
stage: "2"
population: 30
seed: 81
evolve_base: true
base_mutation_rate: 0.02
fitness:
  draw:
    count: 6
    slope_deg: [-5.0, 5.0]
    speed: [0.25, 0.35]
  validation:
    - {slope_deg: 5.0, speed: 0.25}
    - {slope_deg: 5.0, speed: 0.275}
    - {slope_deg: 5.0, speed: 0.30}
    - {slope_deg: 5.0, speed: 0.325}
    - {slope_deg: 5.0, speed: 0.35}
    - {slope_deg: -5.0, speed: 0.25}
    - {slope_deg: -5.0, speed: 0.275}
    - {slope_deg: -5.0, speed: 0.30}
    - {slope_deg: -5.0, speed: 0.325}
    - {slope_deg: -5.0, speed: 0.35}
    - {slope_deg: 0.0, speed: 0.25}
    - {slope_deg: 0.0, speed: 0.275}
    - {slope_deg: 0.0, speed: 0.30}
    - {slope_deg: 0.0, speed: 0.325}
    - {slope_deg: 0.0, speed: 0.35}
  score: level
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
numerics: start  # the start's own
