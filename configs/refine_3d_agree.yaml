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
# From runs/refine_3d_2ms's iteration-7 champion (converged, every sway in step, but
# turned 21.8 deg from 0.25 m/s), at half that run's sigma (0.005: at 0.01 none of the
# first run's first 12 candidates walked all five), seed 81:
#   nmcpg refine runs/refine_3d_agree/start.json --config configs/refine_3d_agree.yaml --seed 81 --out runs/refine_3d_agree --workers 2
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
