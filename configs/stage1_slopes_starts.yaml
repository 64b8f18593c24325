# Stage 1 with a slope tolerance from five starts (#22, ours): as configs/stage1_slopes.yaml,
# from every start speed the report walks (0.25-0.35 m/s), seeded with stage1_slopes' last
# population. stage1_slopes' champion passes its six trials but fits them: from 0.275 m/s it
# falls on flat ground at 8.8 s (docs/research-log.md, 2026-12-15 night).
#   nmcpg evolve --config configs/stage1_slopes_starts.yaml --from runs/stage1_slopes --out runs/stage1_slopes_starts
stage: "1"
population: 30
generations: 60
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 73
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
levels: [0.0, 1.5, -1.5]
level_combine: product
pass_distance: 3.0
graded_time_share: 0.05
start_speeds: [0.25, 0.275, 0.30, 0.325, 0.35]
