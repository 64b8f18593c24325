# #44, the second design: configs/foot_stage1.yaml with a stall ending each trial (the
# waist less than 0.1 m along the ground in 3 s: trial.STALL_DISTANCE_M), so that a robot
# that takes a few steps and stands earns the time it walked, not the whole 30 s. The first
# design's long-foot champions stood after five steps, which the walk score ranked with a
# walk of 3 m and a fall (docs/research-log.md, 2026-12-23). From a random population,
# three seeds a foot (1, 2, 3):
#   nmcpg evolve --config configs/foot_stall.yaml --seed 1 --out runs/foot/stall_short_s1 --workers 1
base: foot_stage1.yaml
fitness: {stall_window: 3.0}
