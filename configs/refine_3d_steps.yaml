# #46, the rolling-torso walker refined for the same walk at h, h/2 and h/4: the fitness of
# configs/refine_3d_load_all.yaml (the 3D walk score, the mean over three starts and half
# the step) plus the half step's start walked again at a quarter of the step, so that a
# walk of one step size alone earns two fifths at most (runs/refine_3d_ankle's champion
# falls at 19-28 s at h and h/4 and walks 30 s at h/2: that fitness credited the h/2 walk
# the integrator makes). First from that champion with the speed in the lean (design
# pitch_feedback 2) at k_v 0.02 rad s/m, v_s 0.6 m/s set by hand (runs/refine_3d_speed,
# retired: runs/README.md), then with the speed's leaky mean (speed_tau), seeds 79 and 80
# (the step scales are of the start's own plant step: 4 ms, then 2 ms):
#   nmcpg refine runs/refine_3d_mean/start.json --config configs/refine_3d_steps.yaml --seed 79 --out runs/refine_3d_mean --workers 2
#   nmcpg refine runs/refine_3d_2ms/start.json --config configs/refine_3d_steps.yaml --seed 80 --out runs/refine_3d_2ms --workers 2
genes: all
sigma: 0.01
popsize: 12
iterations: 200
seed: 78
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
numerics: start  # the start's own (the chosen numerics, its broad-foot robot)
