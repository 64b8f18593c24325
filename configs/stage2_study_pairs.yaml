# The study's method on #22's fitness (build item 4): stage 2 evolves only its own genes
# (the NMs' thresholds and concentrations, and the incline neuron's), the stage-1 gait
# held as evolved, from stage 1's last population (runs/stage1_robust, the shipped
# stage 1). The fitness is configs/refine_stage2_pairs.yaml's: the fifteen must-show
# pairs (flat ground and +-5 deg from 0.25-0.35 m/s), each scoring (t / 30 s) x (0.05 +
# 0.95 x distance / 3 m), their sum:
#   nmcpg evolve --config configs/stage2_study_pairs.yaml --from runs/stage1_robust --out runs/stage2_study_pairs
stage: "2"
population: 30
generations: 100
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 95
bits: 10
duration: 30.0
fitness:
  scenarios:
    - {slope_deg: 5.0, speed: 0.25}
    - {slope_deg: 5.0, speed: 0.275}
    - {slope_deg: 5.0, speed: 0.30}
    - {slope_deg: 5.0, speed: 0.325}
    - {slope_deg: 5.0, speed: 0.35}
    - {slope_deg: -5.0, speed: 0.25}
    - {slope_deg: -5.0, speed: 0.275}
    - {slope_deg: -5.0, speed: 0.30}
    - {slope_deg: -5.0, speed: 0.325}
    - {slope_deg: -5.0, speed: 0.35}
    - {slope_deg: 0.0, speed: 0.25}
    - {slope_deg: 0.0, speed: 0.275}
    - {slope_deg: 0.0, speed: 0.30}
    - {slope_deg: 0.0, speed: 0.325}
    - {slope_deg: 0.0, speed: 0.35}
  score: level
  aggregate: sum
  pass_distance: 3.0
  time_share: 0.05
