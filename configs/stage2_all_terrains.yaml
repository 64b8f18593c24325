# Stage 2 over all three terrains (ours, not the study's): the fitness is
# D_flat x D_up x D_down, each distance weighted by (time walked / 30 s)^2, the stage-1 genes
# evolving too, so a genome cannot trade its flat gait for the slopes. Seeded from a
# curriculum run and climbed in slope steps, e.g.
#   nmcpg evolve --config configs/stage2_all_terrains.yaml --slope-deg 3 --from runs/curriculum_2deg --out runs/all_terrains_3deg
#   nmcpg evolve --config configs/stage2_all_terrains.yaml --from runs/curriculum_3.5deg --out runs/all_terrains_5deg
stage: "2"
population: 60
generations: 150
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 11
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: true
slope_deg: 5.0
survival_exponent: 2.0
include_flat: true
