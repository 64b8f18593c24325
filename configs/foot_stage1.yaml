# #44, the foot read both ways: stage 1 from a random population on the chosen numerics,
# the same budget on each foot (this file: the URDF's 0.10-m foot, heel and toe; its twin
# configs/foot_stage1_long.yaml changes only the foot). The walk score (a hop or a shuffle
# earns little) at the plant step and at half of it, their product, full credit at 6 m in
# 30 s, each divided by 1 + P / 0.05. Three seeds a foot (1, 2, 3):
#   nmcpg evolve --config configs/foot_stage1.yaml --seed 1 --out runs/foot/short_s1 --workers 1
stage: "1"
population: 20
seed: 1
numerics: chosen
robot: {sole_contacts: heel_toe}  # the 0.10-m foot
fitness:
  scenarios:
    - {speed: 0.30}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
