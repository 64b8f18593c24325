# Stage 1 on for a walk that repeats itself (our choice, not the study's): each trial's
# distance is divided by 1 + P / 0.01, P the walk's recurrence error over its last 10 s
# (gait.recurrence: 0 for a periodic walk). Seeded with the shipped stage-1 lineage:
#   nmcpg evolve --config configs/stage1_periodic.yaml --from runs/stage1 --out runs/stage1_periodic
stage: "1"
population: 60
generations: 100
seed: 5
fitness:
  recurrence_scale: 0.01
numerics: start  # the start's own
