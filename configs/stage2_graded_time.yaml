# The graded fitness (configs/stage2_graded.yaml) with half of a failed level's credit for
# lasting alone: (t / 30 s) x (0.5 + 0.5 x distance / 3 m) (ours). The plain credit
# (t / 30 s) x (distance / 3 m) gives nothing to a robot that falls backward, however long
# it lasts, so it does not tell apart a fall at 1.5 s from one at 8 s. Seeded with the
# graded run's population, e.g.
#   nmcpg evolve --config configs/stage2_graded_time.yaml --from runs/graded_5deg --out runs/graded_time_5deg
stage: "2"
population: 60
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 14
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
graded_step_deg: 1.0
pass_distance: 3.0
graded_time_share: 0.5
