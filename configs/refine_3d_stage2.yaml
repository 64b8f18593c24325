# #46, the study's stage 2 in 3D on the shipped stage1_3d (the rolling torso, the heading
# feedback): its NM genes only (the incline neuron's included; every stage-1 gene held),
# by CMA-ES, not the study's GA, since the stage-1 walker is a refinement's and has no
# binary population to seed a GA with. The study's f2 is D_up x D_down, the metres walked
# up and down 5 deg in 30 s; on this walker both trials fall within 2.1 s (uphill
# backwards, a negative distance), so f2 is 0 at the start and everywhere near it. The
# product here is of the level score (time walked x distance over 6 m, a twentieth of it
# for lasting alone: ours), which f2's plateau lacks, each trial ended by a stall (3 s).
# Two first runs, not kept: with half the score for lasting and no stall, standing uphill
# for 30 s earned half (40 iterations); with the stall, walking 6 m backwards uphill for
# 30 s did (22). The NMs' thresholds start at +-0.97-1.0 rad, where they never diffuse:
# sigma 0.3 of each gene's range.
#   nmcpg refine runs/refine_3d_stage2/start.json --config configs/refine_3d_stage2.yaml --out runs/refine_3d_stage2 --workers 2
genes: "2"
sigma: 0.3
popsize: 12
iterations: 200
seed: 83
fitness:
  scenarios:
    - {slope_deg: 5.0}
    - {slope_deg: -5.0}
  score: level
  aggregate: product
  pass_distance: 6.0
  time_share: 0.05
  stall_window: 3.0
numerics: start  # the start's own (2 ms)
