# #33: the study's stage 2 on the walkers evolved on the converged physics: NM genes only
# (the stage-1 genes carried unchanged), from runs/stage1_walk_flat's last population, the
# study's fitness f2 = D_up x D_down (the metres walked up and down 5 deg in 30 s), the
# numerics of the start (the chosen ones):
#   nmcpg evolve --config configs/stage2_study.yaml --from runs/stage1_walk_flat --out runs/stage2_study --workers 1
stage: "2"
population: 30
generations: 200
crossover_rate: 0.2
mutation_rate: 0.1
elite: 2
tournament: 3
seed: 36
bits: 10
duration: 30.0
