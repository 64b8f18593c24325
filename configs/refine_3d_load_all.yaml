# #46, the feet's lateral load to the rolling torso (roll_feedback 2) searched by CMA-ES
# from runs/stage1_3d_sway's champion, every gene (the stage-1 genes and the feedback gains),
# each step 1 % of its range (the fragile 3D shufflers: most larger steps fall). The start
# (the run folder's start.json) is that genome with the new design at its neutral gain
# stance_torso 0, where it walks as the champion. The GA seeded with that run's population
# (configs/stage1_3d_sway.yaml with design roll_feedback 2, seed 58; its config and run
# not kept: docs/research-log.md) stalled: 13 generations at 0.494, the mean falling from
# 0.16 to 0.10. The fitness is the GA's (the 3D walk score, the mean over three starts and
# half the step):
#   nmcpg refine runs/refine_3d_load_all/start.json --config configs/refine_3d_load_all.yaml --out runs/refine_3d_load_all --workers 1
# A scan of the gain on that champion (10 s flat) lengthens its steps with k_t (0.075 m at
# 0.25, 0.12 at 0.3, 0.16 at 0.4, 0.21 at 0.5) and fells it sooner (9.2, 5.2, 4.8 s); from
# k_t 0.3 this search took it back to 0.2 and to 0.07-m shuffles in 8 iterations. So the gait
# searched with k_t held at 0.5 (set by hand, a named design choice: --genes gait):
#   nmcpg refine runs/refine_3d_load_held/start.json --config configs/refine_3d_load_all.yaml --genes gait --seed 64 --out runs/refine_3d_load_held --workers 1
genes: all
sigma: 0.01
popsize: 12
iterations: 200
seed: 62
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.0
  stall_window: 3.0
numerics: start  # the start's own (the chosen numerics, its broad-foot robot)
