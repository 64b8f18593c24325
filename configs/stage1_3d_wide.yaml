# #34, the 3D biped on the study's foot read literally: 0.10 m long and 0.36 m wide
# (PlantConfig.sole_contacts wide_corners; the two feet overlap under the midline, so in
# single support the centre of mass lies over the stance foot with no sway). On the URDF's
# 0.16-m feet no 3D search found a walk (docs/research-log.md, 2026-12-21 (3D)); on these
# feet the planar varied-search champion walks 30 s in 3D from all three starts, but its
# heading drifts 42-51 deg. The torso joint pitches (torso_axis lateral, the seed's: with
# the study's rolling torso that champion falls within 3.6 s). The walk score, which on the
# floating base is also times the heading credit, from three starts and at half the plant
# step, seeded with that search's population (its recurrence term left out):
#   nmcpg evolve --config configs/stage1_3d_wide.yaml --from runs/stage1_walk_varied_mean --out runs/stage1_3d_wide --workers 1
stage: "1"
population: 30
seed: 47
numerics: chosen
robot: {base: floating, sole_contacts: wide_corners, torso_axis: lateral}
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
  recurrence_scale: 0.0  # the recurrence reads the whole floating state, whose heading and
  #   sideways position drift in any 3D walk (0.05 as on the planar base gave 0.03 at best)
