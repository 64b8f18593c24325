# #34, stage 1 in 3D: the floating base, the study's torso joint (about the forward axis:
# its oscillator drives the lateral sway) and sole contacts at the feet's four corners (a
# foot that can bear a roll), from the walkers of runs/stage1_walk_flat (which fall within
# 2.3 s in 3D: their torso pitched, and nothing swayed them over the stance foot); the walk
# score from three starts, full credit at 6 m in 30 s, their mean:
#   nmcpg evolve --config configs/stage1_3d.yaml --from runs/stage1_walk_flat --out runs/stage1_3d --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 41
bits: 10
duration: 30.0
numerics: {plant: {base: floating, sole_contacts: corners, torso_axis: forward}}
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
