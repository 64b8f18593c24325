# #34, the study's stage 2 in 3D: NM genes only (the stage-1 genes carried unchanged), from
# runs/stage1_3d_wide's last population (the 3D walkers on the wide feet; every one of its
# walkers evolved on flat ground, and its champion falls within 1.2 s on +-5 deg and 2.2 s
# on +-2 deg), the study's fitness f2 = D_up x D_down (the metres walked up and down 5 deg
# in 30 s), on that run's numerics:
#   nmcpg evolve --config configs/stage2_3d.yaml --from runs/stage1_3d_wide --out runs/stage2_3d --workers 1
stage: "2"
population: 30
seed: 49
numerics: chosen
robot: {base: floating, sole_contacts: wide_corners, torso_axis: lateral}
