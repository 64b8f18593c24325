# #34, the sway feedback in 3D (systems/incline_feedback.py; the design choice roll_feedback
# 1): configs/stage1_3d.yaml with the waist's roll fed to the hips, antisymmetrically, and to
# the torso, so that stage 1 also evolves those two gains, seeded with runs/stage1_3d's
# population after its generation 31 (the gains start at 0, each individual as it was).
# That search, and the same with the stance feedback (configs/stage1_3d_stance.yaml), held
# their best (0.107) from generation 27 and for 15 more: the champion's feet never leave
# the ground (a corner of each stays down), its centre of mass sways +-1.6 cm. Run with the
# incline read the same at any heading (since 2026-12-18), under which that champion falls
# at 3.1-5.1 s (it had read cos(heading) of its lean as it turned):
#   nmcpg evolve --config configs/stage1_3d_sway.yaml --from runs/stage1_3d --out runs/stage1_3d_sway --workers 1
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 41
bits: 10
duration: 30.0
numerics: {plant: {base: floating, sole_contacts: corners, torso_axis: forward}}
design: {roll_feedback: 1}
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
