# #33, the placement reflex (systems/placement_reflex.py: a torque on the swing hip from the
# waist's speed, beside the CPG) searched by CMA-ES on a fixed evolved gait (genes
# "feedback": its two gains and reference alone). Set by hand on that gait, a gain of
# 4 N m s/m carried the three forward 5-N pushes that it had not (docs/research-log.md,
# 2026-12-21). The start is runs/stage1_walk_speed's champion (generation 20) with the
# reflex on at gains 0 (runs/refine_stage1_placement/start.json says what was set). The
# fitness is fixed (CMA-ES ranks a fitness that changes every iteration poorly: the
# refinement on draws, configs/refine_stage1_feedback.yaml, lost its step size): flat
# ground at half the plant step, pushes of 5 N either way in windows 0.15 s and 0.4 s after
# the study's (the suite's are at 0, 0.25 and 0.5 s), +-1.5 deg and friction 0.6; the
# iteration's best walks the twelve held-out cells of the varied runs:
#   nmcpg refine runs/refine_stage1_placement/start.json --config configs/refine_stage1_placement.yaml --out runs/refine_stage1_placement --workers 1
genes: "feedback"
sigma: 0.15
popsize: 6
iterations: 200
seed: 38
bits: 10
duration: 30.0
numerics: {}  # the chosen numerics (the start's own too)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
    - {push_force: 5.0, push_window: [4.2, 4.95]}
    - {push_force: -5.0, push_window: [4.2, 4.95]}
    - {push_force: 5.0, push_window: [4.45, 5.2]}
    - {push_force: -5.0, push_window: [4.45, 5.2]}
    - {slope_deg: 1.5}
    - {slope_deg: -1.5}
    - {friction: 0.6, speed: 0.25}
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
