# #33, the placement reflex (systems/placement_reflex.py, design choice placement_reflex 1: a
# torque on the swing hip from the waist's speed, beside the CPG) evolved with the gait, the
# fourth arm of the side-by-side comparison: the same seed population (runs/
# stage1_walk_varied_mean_g22), config, seed and draws as configs/stage1_walk_speed.yaml
# (the stance and speed feeds) and configs/stage1_walk_stance.yaml (the stance feed), and
# that run resumed (neither); stage 1 also evolves the reflex's two gains and reference (the
# gains start at 0, so each walk starts as it was):
#   nmcpg evolve --config configs/stage1_walk_placement.yaml --from runs/stage1_walk_varied_mean_g22 --out runs/stage1_walk_placement --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 35
bits: 10
duration: 30.0
numerics: {}  # the chosen numerics (the start's own too)
design: {placement_reflex: 1}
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
