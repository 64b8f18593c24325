# #46, the rolling-torso walker refined for the same walk at h, h/2 and h/4: the fitness of
# configs/refine_3d_steps.yaml with its two finer-step scenarios also scored by their
# distance's agreement with the 0.30-m/s walk at the run's step (step_agreement 0.05: full
# credit within 5 %, none beyond 10 %). There every champion of runs/refine_3d_2ms from
# iteration 8 on scored the top, 1.0, though its h/4 walk went 10.6 % short of its h walk:
# a fitness that pays for lasting at h/4 cannot tell the walk from the integrator's. From
# that run's iteration-7 champion (converged, but turned 21.8 deg from 0.25 m/s), seed 81:
#   nmcpg refine runs/refine_3d_agree/start.json --config configs/refine_3d_agree.yaml --seed 81 --out runs/refine_3d_agree --workers 2
genes: all
sigma: 0.01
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
numerics: start  # the start's own (2 ms, the study's robot on broad corners)
