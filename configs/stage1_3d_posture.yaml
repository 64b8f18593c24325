# #46, the rolling torso with the posture reflex where it can act: configs/stage1_3d_long.yaml
# at the code where the posture reflex of a torso about the forward axis goes to the hips
# (InclineFeedback's posture_site 1; before, it drove the rolling torso from the pitch).
# Seeded with runs/stage1_3d_long's last population (evolved before that change: its
# champion's waist pitch drifts from -13 to +43 deg in 9.5 s and it dives forward):
#   nmcpg evolve --config configs/stage1_3d_posture.yaml --from runs/stage1_3d_long --out runs/stage1_3d_posture --workers 2
base: stage1_3d_long.yaml
seed: 54
