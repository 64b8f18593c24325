# Stage 2 with the graded fitness (ours, not the study's): flat ground, then +-1, +-2, ...
# +-5 deg, each a 30-s trial, walked in that order until the first level not passed (a
# fall, or under 3 m: #3's must-show); fitness = levels passed + that level's credit
# (time walked / 30 s x distance / 3 m). The stage-1 genes evolve too. E.g.
#   nmcpg evolve --config configs/stage2_graded.yaml --from runs/stage1_periodic --out runs/graded_5deg
stage: "2"
population: 60
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 13
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
graded_step_deg: 1.0
pass_distance: 3.0
