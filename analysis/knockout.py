"""Experiment 5 (the study's Figure 11): knocking out each neuromodulator in turn.

The stage-2 champion, intact and with each NM removed, on the compound course and under the
push (on flat ground): distance and whether it falls. Writes OUT/knockout.png and
OUT/knockout.json.
"""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies.knockout import Config, run


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
