# #46, the study's stage 2 in 3D on the study's rolling torso: NM genes only (the stage-1
# genes carried unchanged), f2 = D_up x D_down (the metres walked up and down 5 deg in
# 30 s), from runs/stage1_3d_broad's last population (3D walkers on the long foot at the
# URDF foot's width, the posture reflex on the hips, the sway feedback on):
#   nmcpg evolve --config configs/stage2_3d_broad.yaml --from runs/stage1_3d_broad --out runs/stage2_3d_broad --workers 1
stage: "2"
population: 20
seed: 56
numerics: chosen
robot: {base: floating, sole_contacts: long_quarter_broad_corners, torso_axis: forward}
design: {roll_feedback: 1}
