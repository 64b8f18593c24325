# #34, the 3D walkers of runs/stage1_3d_wide (the wide feet; every one walks flat ground
# only: its champion's robustness share is 0.34, no push carried, friction 0.5 and 0.75
# fallen) evolved under varied conditions as the planar walkers were (the base): half the
# plant step, and three scenarios drawn each generation from slopes, starts, friction,
# masses and pushes; the champion chosen on held-out cells (a heading-feedback arm beside
# it was stopped after 2 generations).
#   nmcpg evolve --config configs/stage1_3d_varied.yaml --from runs/stage1_3d_wide --out runs/stage1_3d_varied --workers 1
base: stage1_walk_varied_mean.yaml
seed: 51
numerics: chosen
robot: {base: floating, sole_contacts: wide_corners, torso_axis: lateral}
fitness:
  draw: {count: 3, slope_deg: [-1.5, 1.5], push_force: [-6.0, 6.0]}
  validation:  # the planar run's cells, milder: friction 0.75 only, one mass
    - {speed: 0.25}
    - {speed: 0.35}
    - {slope_deg: 1.0}
    - {slope_deg: -1.0}
    - {push_force: 5.0}
    - {push_force: -5.0}
    - {friction: 0.75}
    - {mass_scale: 0.9}
    - {step_scale: 0.5}
  recurrence_scale: 0.0
