# #44, stage 2 ours on the long foot: the study's stage 2 evolves the NM genes alone on
# +-5 deg, which leaves the gait as flat ground made it (the six study runs' champions
# fall on one slope or the other). Here every gene evolves (the stage-1 genes at half the
# mutation rate) under the suite's conditions: half the plant step from 0.30 m/s, and three
# scenarios drawn each generation from the suite's ranges of slope, start, friction, mass
# and push; the walk score with the stall, the mean over scenarios; the champion chosen on
# held-out cells. From the long foot's converged stage-1 walker's last population:
#   nmcpg evolve --config configs/foot_varied_long.yaml --from runs/foot/stall_long_s2 --out runs/foot/varied_long --workers 1
# and the monolithic baseline on the same fitness, budget and start:
#   nmcpg evolve --config configs/foot_varied_long.yaml --stage monolithic --from runs/foot/stall_long_s2 --out runs/foot/varied_long_monolithic --workers 1
stage: "2"
population: 20
seed: 44
evolve_base: true
base_mutation_rate: 0.05
numerics: start  # the start's own: the chosen numerics on the long foot (long_quarter)
fitness:
  scenarios:
    - {speed: 0.30, step_scale: 0.5}
  draw:
    count: 3
    slope_deg: [-5.0, 5.0]
    speed: [0.20, 0.40]
    friction: [0.5, 1.5]
    mass_scale: [0.9, 1.1]
    push_force: [-10.0, 10.0]
  validation:
    - {slope_deg: 5.0}
    - {slope_deg: -5.0}
    - {slope_deg: 2.0}
    - {slope_deg: -2.0}
    - {push_force: 10.0}
    - {push_force: -10.0}
    - {speed: 0.20}
    - {speed: 0.40}
  score: walk
  aggregate: mean
  pass_distance: 6.0
  time_share: 0.05
  recurrence_scale: 0.05
  stall_window: 3.0
