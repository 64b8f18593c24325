# Stage 2 on the ground incline (#22): the incline neuron reads the pitch of a still foot
# (incline_source, evolved: 0 the torso, 1 the ground), every gene evolving (the stage-1
# genes at a fifth of the NM genes' mutation rate), on flat ground and +-5 deg from three
# start speeds: each level's trial_score (time share 0.05), their product per start, the
# mean over starts (raced). Seeded with the robust stage 1's last population:
#   nmcpg evolve --config configs/stage2_ground.yaml --from runs/stage1_robust --out runs/stage2_ground
stage: "2"
population: 40
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 42
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
base_mutation_rate: 0.02
levels: [0.0, 5.0, -5.0]
level_combine: product
pass_distance: 3.0
graded_time_share: 0.05
start_speeds: [0.25, 0.30, 0.35]
