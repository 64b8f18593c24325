# The graded fitness with the time share (configs/stage2_graded_time.yaml), each level
# walked from three initial speeds and the fitness the mean of the three starts' (ours).
# The shipped stage 2 passes +-2 deg only from the one start its evolution used (0.30 m/s)
# and falls from every other of 0.25-0.35 m/s, so one start rewards a pass by luck.
# Seeded with the time-share run's population, e.g.
#   nmcpg evolve --config configs/stage2_graded_starts.yaml --from runs/graded_time_5deg --out runs/graded_starts_5deg
stage: "2"
population: 60
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 15
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
slope_deg: 5.0
graded_step_deg: 1.0
pass_distance: 3.0
graded_time_share: 0.5
start_speeds: [0.25, 0.3, 0.35]
