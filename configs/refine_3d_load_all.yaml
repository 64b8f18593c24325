# #46, the feet's lateral load to the rolling torso (roll_feedback 2) searched by CMA-ES
# from runs/stage1_3d_sway's champion, every gene (the stage-1 genes and the feedback gains),
# each step 1 % of its range (the fragile 3D shufflers: most larger steps fall). The start
# (the run folder's start.json) is that genome with the new design at its neutral gain
# stance_torso 0, where it walks as the champion. The GA seeded with that run's population
# (configs/stage1_3d_sway.yaml with design roll_feedback 2, seed 58; its config and run
# not kept: docs/research-log.md) stalled: 13 generations at 0.494. The fitness is the
# GA's (the 3D walk score, the mean over three starts and half the step):
#   nmcpg refine runs/refine_3d_load_all/start.json --config configs/refine_3d_load_all.yaml --out runs/refine_3d_load_all --workers 1
# (that run retired on 2026-12-24: commit db5c864 holds it, runs/README.md)
# That and four more starts returned to 30-s shuffles (research log, 2026-12-24 (3D,
# later)), so the walk credit's step factor now rises from 0.10-m steps (b71c7ae). At
# that credit, from the torso's oscillator set free by hand (the hips' weights onto it 0,
# p_torso 2.5) and from k_t 0.5 set by hand (the scan's 0.21-m steps):
#   nmcpg refine runs/refine_3d_rock/start.json --config configs/refine_3d_load_all.yaml --seed 67 --out runs/refine_3d_rock --workers 1
# (that run retired on 2026-12-24 (night): commit f0d3c5a holds it, runs/README.md)
#   nmcpg refine runs/refine_3d_rock_load/start.json --config configs/refine_3d_load_all.yaml --seed 68 --out runs/refine_3d_rock_load --workers 1
# (that run retired on 2026-12-24 (late night): commit e08a66c holds it, runs/README.md)
# From its iteration-97 champion, seed 71, runs/refine_3d_rock_restart; from that one's champion
# with the ankles' pitch reflex on at k_pa 0.07 (design pitch_feedback 1):
#   nmcpg refine runs/refine_3d_ankle/start.json --config configs/refine_3d_load_all.yaml --seed 76 --out runs/refine_3d_ankle --workers 2
#   (runs/refine_3d_ankle retired since: runs/README.md)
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
