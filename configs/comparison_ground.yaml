# The neuromodulated-vs-monolithic comparison (the study's Fig 13, #22) on the chosen
# numerics: one fitness and one budget for both controllers, which differ only in their
# stage genes (the NM thresholds and concentrations, or the fixed feedback's signal, w_e,
# w_f); both evolve the incline sensory neuron (its time constant, offset and source: the
# torso's pitch or the ground's incline) and the stage-1 genes (at a fifth of the mutation
# rate). Flat ground and +-5 deg from 0.30 m/s, each level's trial_score (time share 0.05),
# their product. Seeded with the shipped stage 1's run; the stage and seed come from the
# command line (runs/comparison_ground/run.sh):
#   nmcpg evolve --config configs/comparison_ground.yaml --stage 2 --seed 11 \
#     --from runs/stage1_robust --out runs/comparison_ground/neuromodulated_s11
stage: "2"
population: 20
generations: 25
seed: 11
evolve_base: true
base_mutation_rate: 0.02
fitness:
  scenarios:
    - {slope_deg: 0.0, speed: 0.30}
    - {slope_deg: 5.0, speed: 0.30}
    - {slope_deg: -5.0, speed: 0.30}
  score: level
  aggregate: product
  pass_distance: 3.0
  time_share: 0.05
numerics: start  # the start's own
