"""Experiment 1 (the study's Figure 5): the stage-1 gait on flat ground.

Stick-figure snapshots over 0-8 s, and the right hip, knee and ankle angles over time.
Writes OUT/flat_gait_snapshots.png, OUT/flat_gait_angles.png and OUT/flat_gait.json.
"""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies.flat_gait import Config, run


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
