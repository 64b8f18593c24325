"""Experiment 2 (the study's Figure 6): the stage-2 gait walking up and down 5-deg slopes.

Hip flexor and extensor outputs and the modulated weights over time on +5 and -5 deg (the
hips', and the knees' where the genome puts receptors R3 and R4 on them).
Writes OUT/slope_gait.png and OUT/slope_gait.json.
"""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies.slope_gait import Config, run


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
