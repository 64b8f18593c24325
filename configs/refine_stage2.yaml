# CMA-ES refinement (ours, nmcpg_drake/evolve/refine.py) of stage2_graded (stage 2 until
# 2026-12-15) on the level-sum fitness: flat ground and +-2, +-3.5, +-5 deg, every level
# walked, each scoring (t / 30 s) x (0.5 + 0.5 x distance / 3 m). The settings of
# runs/refine_s05, whose iteration-24 champion walks 30 s down 5 deg:
#   nmcpg refine stage2_graded --config configs/refine_stage2.yaml --out runs/refine_s05 --workers 1
genes: "all"
sigma: 0.05
popsize: 12
iterations: 200
seed: 1
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {slope_deg: 0.0}
    - {slope_deg: 2.0}
    - {slope_deg: -2.0}
    - {slope_deg: 3.5}
    - {slope_deg: -3.5}
    - {slope_deg: 5.0}
    - {slope_deg: -5.0}
  score: level
  aggregate: sum
  pass_distance: 3.0
  time_share: 0.5
