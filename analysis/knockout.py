"""Experiment 5 (the study's Figure 11): knocking out each neuromodulator in turn:
``nmcpg_drake.studies.knockout`` from the command line (``--help``: its config)."""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies import knockout as study


def main():
    script_main(study.__doc__, study.Config, study.run)


if __name__ == "__main__":
    main()
