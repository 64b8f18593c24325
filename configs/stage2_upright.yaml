# Stage 2 from the upright stage-1 run, keeping its upright-posture fall (our choice, not
# the study's): nmcpg evolve --config configs/stage2_upright.yaml --from runs/upright_stage1 --out runs/upright_stage2
stage: "2"
population: 100
generations: 60
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 1
bits: 10
duration: 30.0
fall_pitch_deg: 30.0
