# #44, the long foot's walker made to hold small slopes before anything else (a curriculum
# step): the converged flat-ground walker of runs/foot/stall_long_s2 falls within 3 s on
# -1 deg, its torso swinging between its joint limits every stride, and neither stage 2 of
# the study (NM genes, D_up x D_down: hops) nor ours on the suite's whole ranges
# (configs/foot_varied_long.yaml: no elite better than generation 0's in 17 generations)
# moved it. Stage 1's genes only, on half the plant step from 0.30 m/s and three scenarios
# drawn each generation from slopes of -2..+2 deg and starts of 0.25-0.35 m/s; the walk
# score with the stall, the mean; the champion chosen on held-out slopes and starts:
#   nmcpg evolve --config configs/foot_slopes_long.yaml --from runs/foot/stall_long_s2 --out runs/foot/slopes_long --workers 1
stage: "1"
population: 20
seed: 46
numerics: start  # the start's own: the chosen numerics on the long foot (long_quarter)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
  draw:
    count: 3
    slope_deg: [-2.0, 2.0]
    speed: [0.25, 0.35]
  validation:
    - {slope_deg: 2.0}
    - {slope_deg: -2.0}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
    - {speed: 0.25}
    - {speed: 0.35}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
  stall_window: 3.0
