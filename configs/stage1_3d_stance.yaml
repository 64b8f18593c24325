# #34, the stance feedback in 3D: configs/stage1_3d.yaml (the floating base, the study's
# torso joint, corner contacts, three starts) with the design choice stance_feedback 1, so
# that stage 1 also evolves the three stance gains, seeded with runs/stage1_3d's population
# after its generation 31 (the gains start at 0, each individual as it was). That search
# without the feedback had held its best (0.107) since generation 27: its champion rocks
# +-25 deg in roll on the spot, 2 steps in 30 s. A leg's load is what tells a rocking
# walker when its other foot may lift, and nothing in the study's circuit senses it:
#   nmcpg evolve --config configs/stage1_3d_stance.yaml --from runs/stage1_3d --out runs/stage1_3d_stance --workers 1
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
design: {stance_feedback: 1}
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
