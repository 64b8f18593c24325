# #44: configs/foot_stall.yaml on the long foot (long_quarter, as configs/foot_stage1_long.yaml):
#   nmcpg evolve --config configs/foot_stall_long.yaml --seed 1 --out runs/foot/stall_long_s1 --workers 1
base: foot_stall.yaml
robot: {sole_contacts: long_quarter}
