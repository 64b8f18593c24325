# #46, the study's 3D robot on the foot #44 ships: configs/stage1_3d_rolling.yaml (the
# floating base, the study's rolling torso, the sway feedback on) on the long foot's four
# corners (long_quarter_corners: the feet 0.08 m apart side by side, so the weight must
# move over the stance foot), with the stall ending a trial. Seeded with the planar
# long-foot walkers of runs/foot/stall_long_s2 (its champion in 3D falls at 1.8 s with the
# rolling torso, 3.2 s with the pitching one):
#   nmcpg evolve --config configs/stage1_3d_long.yaml --from runs/foot/stall_long_s2 --out runs/stage1_3d_long --workers 1
base: stage1_3d_rolling.yaml
population: 20
seed: 53
robot: {sole_contacts: long_quarter_corners}
fitness: {stall_window: 3.0}
