# #44: configs/foot_stage1.yaml on the study's foot read as 0.36 m long and 0.10 m wide,
# modelled whole, the ankle a quarter of its length from the heel (long_quarter):
#   nmcpg evolve --config configs/foot_stage1_long.yaml --seed 1 --out runs/foot/long_s1 --workers 1
base: foot_stage1.yaml
robot: {sole_contacts: long_quarter}
