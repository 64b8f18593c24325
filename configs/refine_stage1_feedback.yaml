# #33, the feedback gains searched by CMA-ES on a fixed evolved gait (nmcpg_drake/evolve/
# refine.py, genes "feedback"): bit flips beside every other gene did not take the stance
# and speed gains up (docs/research-log.md, 2026-12-18 (later)); here only those five genes
# move (the three stance gains, the swing hip's speed gain and reference), continuously,
# from the champion of runs/stage1_walk_speed (generation 20; its gains at 0, suite 0.53),
# on the fitness that run evolved on: every iteration's candidates walk half the plant step
# and four scenarios drawn from slopes, starts, friction, masses and pushes; the iteration's
# best walks the twelve held-out cells, on which the champion is chosen:
#   nmcpg refine runs/stage1_walk_speed/champion.json --config configs/refine_stage1_feedback.yaml --out runs/refine_stage1_feedback --workers 1
genes: "feedback"
sigma: 0.02
popsize: 8
iterations: 200
seed: 37
bits: 10
duration: 30.0
numerics: {}  # the chosen numerics (the start's own too)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
  draw:
    count: 4
    slope_deg: [-2.0, 2.0]
    speed: [0.22, 0.38]
    friction: [0.6, 1.4]
    mass_scale: [0.9, 1.1]
    push_force: [-7.0, 7.0]
  validation:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
    - {push_force: 5.0}
    - {push_force: -5.0}
    - {friction: 0.5}
    - {friction: 1.5}
    - {mass_scale: 0.9}
    - {mass_scale: 1.1}
    - {step_scale: 0.5}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
