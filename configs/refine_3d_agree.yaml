# #46, the rolling-torso walker refined for the issue's walk: the fitness of
# configs/refine_3d_steps.yaml (the 3D walk score, heading credit included, the mean over
# three starts and the 0.30-m/s start at h/2 and h/4), with
# - its two finer-step scenarios also scored by their distance's agreement with the
#   0.30-m/s walk at the run's step (step_agreement 0.05: full credit within 5 %, none
#   beyond 10 %): there every champion of runs/refine_3d_2ms from iteration 8 on scored the
#   top, 1.0, though its h/4 walk went 10.6 % short of its h walk;
# - every trial also scored by its sway's keeping step with its stride (sway_agreement
#   0.05): a first run of this config without it (five iterations, not kept) found 0.997
#   in a walk whose torso's roll, from 0.25 and 0.35 m/s, swung most at 1.9-2.2 s against
#   strides of 0.37 s.
# From runs/refine_3d_2ms's iteration-7 champion (converged, every sway in step, turned
# 21.8 deg from 0.25 m/s): two runs of seed 81 (sigma 0.01 without the sway agreement,
# then this config; 5 and 8 iterations, stopped and not kept: their best turned 21-24 deg
# from 0.25 m/s; docs/research-log.md, 2026-12-24 (3D, the heading)); then with the
# heading feedback (design roll_feedback 3) at k_yh -0.1 1/rad set by hand, seed 82:
#   nmcpg refine runs/refine_3d_heading/start.json --config configs/refine_3d_agree.yaml --seed 82 --out runs/refine_3d_heading --workers 2
# (sigma 0.005, half runs/refine_3d_2ms's: at 0.01 none of the first 12 candidates walked
# all five scenarios.)
genes: all
sigma: 0.005
popsize: 12
iterations: 200
seed: 81
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
    - {speed: 0.30, step_scale: 0.5}
    - {speed: 0.30, step_scale: 0.25}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.0
  stall_window: 3.0
  step_agreement: 0.05
  sway_agreement: 0.05
numerics: start  # the start's own (2 ms, the study's robot on broad corners)
