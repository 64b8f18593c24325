# CMA-ES (nmcpg_drake/evolve/refine.py) on #22's fifteen must-show pairs themselves: flat
# ground and +-5 deg, each from 0.25, 0.275, 0.30, 0.325 and 0.35 m/s, each scoring
# (t / 30 s) x (0.05 + 0.95 x distance / 3 m), their sum the fitness (15: every pair
# walked 30 s and 3 m). Every real gene is searched. The start (runs/refine_pairs/
# start.json: a blend of two runs/refine_draw champions, its uphill NMs' concentrations
# set from a grid) walks all of flat ground and -5 deg, and +5 deg from 0.30 and 0.325:
#   nmcpg refine runs/refine_pairs/start.json --config configs/refine_stage2_pairs.yaml --out runs/refine_pairs --workers 2
genes: "all"
sigma: 0.006
popsize: 12
iterations: 300
seed: 93
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {slope_deg: 5.0, speed: 0.25}
    - {slope_deg: 5.0, speed: 0.275}
    - {slope_deg: 5.0, speed: 0.30}
    - {slope_deg: 5.0, speed: 0.325}
    - {slope_deg: 5.0, speed: 0.35}
    - {slope_deg: -5.0, speed: 0.25}
    - {slope_deg: -5.0, speed: 0.275}
    - {slope_deg: -5.0, speed: 0.30}
    - {slope_deg: -5.0, speed: 0.325}
    - {slope_deg: -5.0, speed: 0.35}
    - {slope_deg: 0.0, speed: 0.25}
    - {slope_deg: 0.0, speed: 0.275}
    - {slope_deg: 0.0, speed: 0.30}
    - {slope_deg: 0.0, speed: 0.325}
    - {slope_deg: 0.0, speed: 0.35}
  score: level
  aggregate: sum
  pass_distance: 3.0
  time_share: 0.05
