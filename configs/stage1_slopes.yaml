# Stage 1 with a slope tolerance (#22, ours): the stage-1 gait walked on flat ground and on
# +-1.5 deg, from two start speeds, each level's trial_score (time share 0.05), their product
# per start, the mean over starts (raced). The flat-ground stage 1 tolerates no slope: it
# falls within 1.4-3.3 s when it starts on +-2 deg, and after a 4-m flat run-in on +-1 deg
# (docs/research-log.md, 2026-12-15 night), so stage 2 has no gait to modulate. Seeded with
# the shipped stage 1's last population:
#   nmcpg evolve --config configs/stage1_slopes.yaml --from runs/stage1_robust --out runs/stage1_slopes
stage: "1"
population: 40
generations: 60
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 71
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
levels: [0.0, 1.5, -1.5]
level_combine: product
pass_distance: 3.0
graded_time_share: 0.05
start_speeds: [0.25, 0.35]
