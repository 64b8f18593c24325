# #46, configs/stage1_3d_broad.yaml at the code where the hips drive the rolling torso once
# a stride (network.ROLLING_TORSO_CONNECTIVITY: the right hip through the other pair; both
# hips alike drive the torso's oscillator once a step, which suits a pitching torso). In
# runs/stage1_3d_broad's champion the torso's oscillator is silent (its extensor never
# fires) and the torso rolls passively at the hips' 0.72-s cycle, 6 deg where one foot needs
# 18.8. Seeded with that run's last population:
#   nmcpg evolve --config configs/stage1_3d_sway.yaml --from runs/stage1_3d_broad --out runs/stage1_3d_sway --workers 2
base: stage1_3d_broad.yaml
seed: 57
