# Stage 1 at the study's scale with an upright-posture fall (our choice, not the study's):
# a trial also ends when the torso leans more than 30 deg from the vertical, either way.
# nmcpg evolve --config configs/stage1_upright.yaml --out runs/upright_stage1
stage: "1"
population: 100
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 1
bits: 10
duration: 30.0
fall_pitch_deg: 30.0
