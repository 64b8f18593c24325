# The study's method on the ground incline (#22): stage 2 from the robust stage 1's last
# population with only the NM genes evolving (thresholds, concentrations, and ours: the
# incline neuron's time constant, offset and source), on the fitness of
# configs/stage2_ground.yaml (flat ground and +-5 deg from three starts, each level's
# trial_score, their product per start, the mean over starts), at a small budget:
#   nmcpg evolve --config configs/stage2_ground_nm.yaml --from runs/stage1_robust --out runs/stage2_ground_nm
stage: "2"
population: 20
generations: 10
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 43
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
levels: [0.0, 5.0, -5.0]
level_combine: product
pass_distance: 3.0
graded_time_share: 0.05
start_speeds: [0.25, 0.30, 0.35]
