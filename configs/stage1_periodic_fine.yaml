# The periodic stage-1 run refined (ours): a ten times stronger pull towards a walk that
# repeats itself (each distance divided by 1 + P / 0.001) and half the mutation rate,
# seeded with runs/stage1_periodic's last population:
#   nmcpg evolve --config configs/stage1_periodic_fine.yaml --from runs/stage1_periodic --out runs/stage1_periodic_fine
stage: "1"
population: 60
generations: 100
crossover_rate: 0.2
mutation_rate: 0.05
elite: 2
tournament: 3
seed: 8
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
recurrence_scale: 0.001
