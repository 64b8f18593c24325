# configs/stage1_robust.yaml with the study's torso (#22, build item 2): its joint turns
# about the forward axis, so the torso rolls out of the sagittal plane and in the plane the
# upper body is rigid with the waist. The same seed population, fitness and budget as
# runs/stage1_robust (36 generations of 60):
#   nmcpg evolve --config configs/stage1_torso_forward.yaml --from runs/stage1_periodic --out runs/stage1_torso_forward
stage: "1"
population: 60
generations: 36
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 21
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
  aggregate: mean
  recurrence_scale: 0.01
numerics: {plant: {torso_axis: forward}}  # the study's torso: it rolls, out of the plane
