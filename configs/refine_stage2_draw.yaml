# CMA-ES (nmcpg_drake/evolve/refine.py) on scenarios drawn anew each iteration (#22): every
# iteration's candidates walk five scenarios drawn from slopes in [-5, 5] deg and start
# speeds in [0.25, 0.35] m/s, each scoring (t / 30 s) x (0.05 + 0.95 x distance / 3 m),
# their product the fitness; the iteration's best candidate walks #22's fifteen must-show
# pairs (flat ground and +-5 deg from 0.25-0.35 m/s), and the champion is the best there.
# Every real gene is searched. The start is the shipped stage 2 with its neuromodulation
# primed (runs/refine_draw/start.json: the ground's incline read, thresholds +-0.04 rad,
# concentrations 0), which on the chosen numerics walks flat ground and +5 deg from 0.35
# m/s and falls from the other starts:
#   nmcpg refine runs/refine_draw/start.json --config configs/refine_stage2_draw.yaml --out runs/refine_draw --workers 1
genes: "all"
sigma: 0.03
popsize: 12
iterations: 300
seed: 91
bits: 10
duration: 30.0
fitness:
  draw:
    count: 5
    slope_deg: [-5.0, 5.0]
    speed: [0.25, 0.35]
  validation:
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
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
