# #34, a stepping stage for the 3D biped: from the planar walkers every 3D individual falls
# or rocks in place on both feet (a corner of each foot down), and the walk score gives
# that no gradient toward stepping (docs/research-log.md, 2026-12-18 (later)). The step
# score (evolve/fitness.py) credits the touchdowns of the foot that steps fewer times
# (alternating steps, even on the spot) and a kept heading, then distance. The floating
# base, the study's torso joint (about the forward axis) and the four-corner soles of
# configs/stage1_3d.yaml, with the sway feedback (roll_feedback 1), seeded with the
# population of that design's last search (34 generations on the mended incline reading,
# best walk score 0.031; commit 4e1cedb holds runs/stage1_3d_sway):
#   nmcpg evolve --config configs/stage1_3d_step.yaml --from runs/stage1_3d_sway --out runs/stage1_3d_step --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 43
bits: 10
duration: 30.0
numerics: {plant: {base: floating, sole_contacts: corners, torso_axis: forward}}
design: {roll_feedback: 1}
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
  score: step
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
