# The study's stage 1 at its scale (SPEC section 6: 100 individuals, 200 generations, its
# fitness), from random bits on the chosen numerics:
#   nmcpg evolve --config configs/stage1_study.yaml --out runs/study1
stage: "1"
population: 100
generations: 200
seed: 1
numerics: chosen
