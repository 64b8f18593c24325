# CMA-ES (nmcpg_drake/evolve/refine.py) of runs/stage1_walk_varied_mean's champion, its
# stage-1 genes only, toward a walk that repeats: each trial's walk score is divided by
# 1 + P / 0.01, P its recurrence error over the last 10 s (the champion's is 0.02-0.03 on
# flat ground, and its orbit is unstable). Fixed scenarios, since on draws CMA-ES loses
# its step (2026-12-21): flat ground from 0.30 m/s at the plant step and at half of it,
# and +-1 deg; their mean. Beside runs/stage1_walk_orbit (the GA on the same term):
#   nmcpg refine runs/stage1_walk_varied_mean/champion.json --config configs/refine_stage1_orbit.yaml --out runs/refine_stage1_orbit --workers 1
genes: "1"
sigma: 0.01
popsize: 8
iterations: 200
seed: 47
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {speed: 0.30}
    - {speed: 0.30, step_scale: 0.5}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.01
numerics: {}  # the chosen numerics (the start's own too)
