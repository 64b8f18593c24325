# Stage 1 on the chosen plant numerics (4-ms step, heel-and-toe soles; docs/design.md) from
# three start speeds, for a gait that holds from starts it was not fitted to (#22): each
# start's distance divided by 1 + P / 0.01 (P the walk's recurrence error: 0 for a periodic
# walk), the fitness their mean. Seeded with the shipped stage 1's run (reference numerics):
#   nmcpg evolve --config configs/stage1_robust.yaml --from runs/stage1_periodic --out runs/stage1_robust
stage: "1"
population: 60
generations: 60
seed: 21
fitness:
  scenarios:
    - {speed: 0.25}
    - {speed: 0.30}
    - {speed: 0.35}
  aggregate: mean
  recurrence_scale: 0.01
numerics:  # the numerics this run was evaluated on (recorded in its champion): the
  #           defaults of 2026-12-15, biped.PREVIOUS_PLANT
  plant: {multibody: {time_step: 0.004, discrete_contact_approximation: lagged},
          contact_stiffness: 500000.0, contact_dissipation: 50.0, sole_friction: 1.0}
robot: {sole_contacts: heel_toe}
