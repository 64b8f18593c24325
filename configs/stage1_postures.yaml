# Stage 1 from several start postures as well as speeds (#22): the robust stage 1 falls on
# flat ground when its start's hip split is 0.22 rad instead of 0.20, and on +0.5 deg
# from the start (analysis/start_posture.py), so each individual walks flat ground from
# hip splits 0.15, 0.20 and 0.25 rad, each at 0.25 and 0.35 m/s (six starts), each
# distance divided by 1 + P / 0.01, the mean over starts. Seeded with the robust stage 1's
# last population:
#   nmcpg evolve --config configs/stage1_postures.yaml --from runs/stage1_robust --out runs/stage1_postures
stage: "1"
population: 40
generations: 60
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 61
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {speed: 0.25, step_angle: 0.15}
    - {speed: 0.35, step_angle: 0.15}
    - {speed: 0.25, step_angle: 0.20}
    - {speed: 0.35, step_angle: 0.20}
    - {speed: 0.25, step_angle: 0.25}
    - {speed: 0.35, step_angle: 0.25}
  aggregate: mean
  recurrence_scale: 0.01
