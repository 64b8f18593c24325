"""Experiment 3 (the study's Figures 7-9): the compound course, downhill, flat and uphill.

Trajectory snapshots; modulated weights and hip oscillator outputs over time with the slope
of the ground under the robot; distance covered, whether and where it falls; a Meshcat
replay. Writes OUT/compound_snapshots.png, OUT/compound_signals.png,
OUT/compound_replay.html and OUT/compound_course.json.
"""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies.compound_course import Config, run


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
