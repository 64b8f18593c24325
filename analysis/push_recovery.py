"""Experiment 4 (the study's Figure 10): a push on the hip, recovery, and the largest push.

A constant horizontal force on the waist from 4.05 s to 4.8 s. Recovery time: the time from
the end of the push until every later stride (left touchdown to left touchdown) has a
period within ``period_tolerance`` and a mean speed within ``speed_tolerance`` of the
unpushed gait's (measured over the same span, after ``settle_time``). The largest force
survived (no fall within ``duration``), forward and backward, is found by bisection for each
genome. Writes OUT/push_recovery.png, OUT/push_replay.html (the first genome's forward
push, in Meshcat) and OUT/push_recovery.json.
"""

from nmcpg_drake.experiments import script_main
from nmcpg_drake.studies.push_recovery import Config, run


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
