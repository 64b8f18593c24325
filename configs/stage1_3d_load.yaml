# #46, configs/stage1_3d_sway.yaml with the feet's lateral load fed to the torso's
# oscillator (roll_feedback 2, systems/stance_feedback.py: the foot that alone stands drives
# the torso's roll by the evolved gain stance_torso). In runs/stage1_3d_sway's champion the
# torso's oscillator is silent (both neurons held at 0 by the hips' inhibition) and the torso
# rolls passively at the hips' 0.72-s cycle, 6 deg where one foot needs 18.8 deg, so the
# walkers shuffle 0.07-m steps. Seeded with that run's last population (the new gene at 0):
#   nmcpg evolve --config configs/stage1_3d_load.yaml --from runs/stage1_3d_sway --out runs/stage1_3d_load --workers 2
base: stage1_3d_sway.yaml
seed: 58
design: {roll_feedback: 2}
