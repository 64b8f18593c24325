"""Experiment 4 (the study's Figure 10): a push on the hip, recovery, and the largest push:
``nmcpg_drake.studies.push_recovery`` from the command line (``--help``: its config)."""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies import push_recovery as study


def main():
    script_main(study.__doc__, study.Config, study.run)


if __name__ == "__main__":
    main()
