# Stage 2 as a curriculum (ours, not the study's): the stage-1 genes evolve too, each
# distance is weighted by (time walked / 30 s)^2, and the slopes grow from +-2 deg to the
# study's +-5 deg, each step seeded with the last's population, e.g.
#   nmcpg evolve --config configs/stage2_curriculum.yaml --from runs/stage1 --out runs/curriculum_2deg
#   nmcpg evolve --config configs/stage2_curriculum.yaml --slope-deg 3.5 --from runs/curriculum_2deg --out runs/curriculum_3.5deg
#   nmcpg evolve --config configs/stage2_curriculum.yaml --slope-deg 5 --from runs/curriculum_3.5deg --out runs/curriculum_5deg
stage: "2"
population: 60
generations: 60
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 7
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
slope_deg: 2.0
survival_exponent: 2.0
