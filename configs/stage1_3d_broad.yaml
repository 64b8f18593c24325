# #46, the long foot at the URDF foot's 0.16-m width (long_quarter_broad_corners: the feet
# 0.02 m apart, the inner spheres 0.02 m off the midline, so 18.8 deg of torso roll carries
# the weight over one foot at rest; on long_quarter_corners' 0.10 m the roll's 0.0446-m reach
# falls short of the 0.05 m needed: support.one_foot_reach). Otherwise
# configs/stage1_3d_posture.yaml, and seeded with that run's last population (30-s
# shuffles of 0.04-m steps at 4 a second: a lateral fall caught by each landing):
#   nmcpg evolve --config configs/stage1_3d_broad.yaml --from runs/stage1_3d_posture --out runs/stage1_3d_broad --workers 2
base: stage1_3d_posture.yaml
seed: 55
robot: {sole_contacts: long_quarter_broad_corners}
