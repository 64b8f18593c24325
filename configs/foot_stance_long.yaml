# #44, a design change after two stalled searches: configs/foot_slopes_long.yaml with the
# stance feedback on (design stance_feedback 1: a standing leg excites its extensors and
# inhibits its flexors by three signed gains, which stage 1 evolves from 0 with the gait),
# a feedback from the ground that the lurching long-foot walker lacks:
#   nmcpg evolve --config configs/foot_stance_long.yaml --from runs/foot/stall_long_s2 --out runs/foot/stance_long --workers 1
base: foot_slopes_long.yaml
seed: 47
design: {stance_feedback: 1}
