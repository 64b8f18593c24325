"""Experiment 1 (the study's Figure 5): the stage-1 gait on flat ground:
``nmcpg_drake.studies.flat_gait`` from the command line (``--help``: its config)."""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies import flat_gait as study


def main():
    script_main(study.__doc__, study.Config, study.run)


if __name__ == "__main__":
    main()
