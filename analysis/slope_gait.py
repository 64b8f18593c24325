"""Experiment 2 (the study's Figure 6): the stage-2 gait walking up and down 5-deg slopes:
``nmcpg_drake.studies.slope_gait`` from the command line (``--help``: its config)."""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies import slope_gait as study


def main():
    script_main(study.__doc__, study.Config, study.run)


if __name__ == "__main__":
    main()
