# CMA-ES (nmcpg_drake/evolve/refine.py) of the shipped stage 2 on the chosen numerics
# ("similar", 4 ms, the named contact; #31), where it walks down 5 deg (converged: 32.18 m at
# 4 ms, 32.13 m at 2 ms) and falls on flat ground and up 5 deg within 3 s. Every candidate
# walks up 5 deg at the plant step and at half of it, flat ground and down 5 deg, from
# 0.30 m/s; each trial scores (t / 30 s) x (0.05 + 0.95 x distance / 3 m), their product the
# fitness. Every real gene is searched:
#   nmcpg refine stage2 --config configs/refine_stage2_chosen.yaml --out runs/refine_chosen --workers 1
genes: "all"
sigma: 0.03
popsize: 12
iterations: 300
seed: 41
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {slope_deg: 5.0}
    - {slope_deg: 5.0, step_scale: 0.5}
    - {slope_deg: 0.0}
    - {slope_deg: -5.0}
  score: level
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
numerics: {}  # the chosen numerics (model.numerics.Numerics()), not the start's own
