# #34, the study's own 3D setting: configs/stage1_3d_wide.yaml with the study's torso joint,
# about the forward axis (torso_axis forward: the torso rolls, Fig 2), and the sway
# feedback on (roll_feedback 1: the waist's roll to the hips and the torso oscillator, the
# gains from 0). Seeded with runs/stage1_3d_wide's population (its walkers pitch their
# torso; with the rolling torso its champion falls within 3 s):
#   nmcpg evolve --config configs/stage1_3d_rolling.yaml --from runs/stage1_3d_wide --out runs/stage1_3d_rolling --workers 1
stage: "1"
population: 30
seed: 52
numerics: chosen
robot: {base: floating, sole_contacts: wide_corners, torso_axis: forward}
design: {roll_feedback: 1}
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
    - {speed: 0.30, step_scale: 0.5}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.0
