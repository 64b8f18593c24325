# #44, the study's stage 2 genes with the walk score: the study's f2 = D_up x D_down on
# the long foot rewards hops (runs/foot/stage2_long_s2's champion bounds 31.6 m up 5 deg,
# 45 % of the time in flight, and falls at 1.4 s down), so here the NM genes alone evolve
# (the gait carried unchanged from the start) on +-3 deg from 0.30 m/s, each trial's walk
# score with the stall, their mean. The same start and seed as that study run:
#   nmcpg evolve --config configs/foot_stage2_walk_long.yaml --from runs/foot/stall_long_s2 --out runs/foot/stage2_walk_long --workers 1
stage: "2"
population: 20
seed: 2
numerics: start  # the start's own: the chosen numerics on the long foot (long_quarter)
fitness:
  scenarios:
    - {slope_deg: 3.0}
    - {slope_deg: -3.0}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
  stall_window: 3.0
