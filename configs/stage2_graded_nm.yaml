# The graded fitness with the time share (configs/stage2_graded_time.yaml), evolving the NM
# genes only, as the study's stage 2 does (evolve_base false). With evolve_base every child
# mutates about 4 of its 41 genes, and one mutated gene (any of the 41) loses the graded
# champion's +-2 deg levels 12 times in 13 (a scratch count), so the NM genes were hardly
# searched. Held constant, the hip weights the receptors can set walk the graded
# champion's gait 30 s on +3 to +5 deg (analysis/modulation_reach.py --span): this run asks
# whether NMs switched by the incline can set them. Seeded with the graded run's
# population, e.g.
#   nmcpg evolve --config configs/stage2_graded_nm.yaml --from runs/graded_5deg --out runs/graded_nm_5deg
stage: "2"
population: 60
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 16
bits: 10
duration: 30.0
fall_pitch_deg: 0.0
evolve_base: false
slope_deg: 5.0
graded_step_deg: 1.0
pass_distance: 3.0
graded_time_share: 0.5
