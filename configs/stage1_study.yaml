# The study's stage-1 scale (SPEC section 6): nmcpg evolve --config configs/stage1_study.yaml --out runs/study1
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
