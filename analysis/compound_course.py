"""Experiment 3 (the study's Figures 7-9): the compound course, downhill, flat and uphill:
``nmcpg_drake.studies.compound_course`` from the command line (``--help``: its config)."""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies import compound_course as study


def main():
    script_main(study.__doc__, study.Config, study.run)


if __name__ == "__main__":
    main()
