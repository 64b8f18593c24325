# CMA-ES (nmcpg_drake/evolve/refine.py) on #22's must-shows themselves: the fifteen pairs
# (flat ground and +-5 deg, each from 0.25, 0.275, 0.30, 0.325 and 0.35 m/s) and the
# compound course (6 m down 5 deg, 6 m flat, 12 m up 5 deg, from 0.30 m/s), each trial
# scoring (t / 30 s) x (0.05 + 0.95 x distance / 3 m), their sum the fitness (16: all
# walked 30 s and 3 m; 30 s on the course reach its climb). Every real gene is searched.
# The start is runs/refine_pairs' champion (12.33 of the fifteen pairs' sum: flat ground
# and -5 deg from every start, +5 deg from two; on the course it falls where the downhill
# ends; that run and its config are held by commit 53a0bf8):
#   nmcpg refine runs/refine_course/start.json --config configs/refine_stage2_course.yaml --out runs/refine_course --workers 2
genes: "all"
sigma: 0.006
popsize: 12
iterations: 300
seed: 97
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
    - {segments: [[6.0, -5.0], [6.0, 0.0], [12.0, 5.0]], speed: 0.30}
  score: level
  aggregate: sum
  pass_distance: 3.0
  time_share: 0.05
