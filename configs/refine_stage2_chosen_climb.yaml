# The second step of configs/refine_stage2_chosen.yaml (#31): its champion (iteration 13,
# runs/refine_chosen) walks up 5 deg 30 s at 4 and 2 ms (5.18, 4.66 m) but falls at 1 ms.
# Every candidate walks up 5 deg at the plant step, at half and at a
# quarter of it, and down 5 deg at the step, from 0.30 m/s; the fitness is the least of the
# four distances (a level score saturates at its pass distance, so it cannot tell a climb
# of 5.2 m at 4 ms from one of 3.1 m at 1 ms; the least distance raises the worst step's).
# Every real gene is searched, with a step of 0.5 % of its range (at 2 %, a scratch run,
# iteration 0's best fell down 5 deg and no candidate of iterations 1 and 2 scored above 0):
#   nmcpg refine runs/refine_chosen/champion.json --config configs/refine_stage2_chosen_climb.yaml --out runs/refine_chosen_climb --workers 1
sigma: 0.005
iterations: 300
seed: 43
fitness:
  scenarios:
    - {slope_deg: 5.0, step_scale: 0.25}
    - {slope_deg: 5.0, step_scale: 0.5}
    - {slope_deg: 5.0}
    - {slope_deg: -5.0}
  score: distance
  aggregate: min
  time_share: 0.0
numerics: start  # the start's own
