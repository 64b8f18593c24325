# Stage 2 with the stage-1 genes evolving too and each slope's distance weighted by the
# square of the fraction of the trial walked before a fall (both ours, not the study's):
# fast falls score little, a 30-s walk scores its distance. Seeded with runs/stage2_base:
#   nmcpg evolve --config configs/stage2_survive.yaml --from runs/stage2_base --out runs/stage2_survive
stage: "2"
population: 60
generations: 150
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 6
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
survival_exponent: 2.0
