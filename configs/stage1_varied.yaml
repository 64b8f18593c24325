# Stage 1 under varied conditions on the chosen numerics ("similar", 4 ms, the named contact;
# #31, #33): every generation walks flat ground from 0.30 m/s at half the plant step (so a
# gait must hold as the step shrinks) and four scenarios drawn anew: slopes in [-2, 2] deg,
# starts in [0.22, 0.38] m/s, friction in [0.6, 1.4], link masses x [0.9, 1.1] and a push
# in [-7, 7] N over the study's window (4.05-4.8 s). Each trial scores (t / 30 s) x
# (0.05 + 0.95 x distance / 3 m), their product the fitness. The champion is chosen on a
# held-out set: three starts, +-1 deg, +-5 N, friction 0.5 and 1.5, masses +-10 %, and the
# step halved. Seeded with runs/stage1_robust's last population (the shipped stage 1's run):
#   nmcpg evolve --config configs/stage1_varied.yaml --from runs/stage1_robust --out runs/stage1_varied --workers 2
stage: "1"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 31
bits: 10
duration: 30.0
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
  score: level
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
numerics: {}  # the chosen numerics (model.numerics.Numerics()), not the start's own
