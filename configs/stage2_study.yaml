# The study's stage 2 (SPEC section 6): NM genes only, the stage-1 genes carried unchanged
# from a stage-1 run's last population, the study's fitness f2 = D_up x D_down (the metres
# walked up and down 5 deg in 30 s), on the start's numerics. #44 runs it on each foot's
# stage-1 runs:
#   nmcpg evolve --config configs/stage2_study.yaml --from runs/foot/short_s1 --seed 1 --out runs/foot/stage2_short_s1 --workers 1
stage: "2"
population: 20
generations: 200
seed: 36
numerics: start
