# Stage 2 with the stage-1 genes evolving too (our option, not the study's: it evolves the
# NM genes only), from the shipped stage-1 lineage:
#   nmcpg evolve --config configs/stage2_evolve_base.yaml --from runs/stage1 --out runs/stage2_base
stage: "2"
population: 60
generations: 120
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 3
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
