"""Experiment 3 (the study's Figures 7-9): the compound course, downhill, flat and uphill.

Trajectory snapshots; modulated weights and hip oscillator outputs over time with the slope
of the ground under the robot; distance covered, whether and where it falls; a Meshcat
replay. Writes OUT/compound_snapshots.png, OUT/compound_signals.png,
OUT/compound_replay.html and OUT/compound_course.json.
"""

import dataclasses
from pathlib import Path

import numpy as np

from ..experiments import load, outcome, walk, write_json
from ..plots import plot_stick_figures, plot_walk
from ..model.terrain import TerrainConfig


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage2"
    duration: float = 90.0  # s, long enough to cross the default 24-m course (its 12-m
    #                         climb at the shipped stage 2's 0.2 m/s up 5 deg)
    replay: bool = True  # write the Meshcat replay
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    meshcat = None
    if config.replay:
        from pydrake.geometry import Meshcat
        meshcat = Meshcat()
    terrain = TerrainConfig(kind="compound")
    built, result = walk(genome_file, terrain=terrain, duration=config.duration,
                         meshcat=meshcat)
    plot_stick_figures(result.logs, built, out / "compound_snapshots.png",
                       times=np.arange(0.0, result.sim_time_s, max(result.sim_time_s / 40, 0.5)),
                       title=f"{config.genome} on the compound course")
    plot_walk(result.logs, built, out / "compound_signals.png",
              title=f"{config.genome} on the compound course")
    figures = ["compound_snapshots.png", "compound_signals.png"]
    if meshcat is not None:
        (out / "compound_replay.html").write_text(result.replay_html)
    course_length = sum(length for length, _ in terrain.segments)
    summary = {"genome": config.genome, "course": terrain.segments,
               "course_length_m": course_length, **outcome(result, built),
               "crossed_course": bool(result.distance_m >= course_length),
               "figures": figures,
               "replay": "compound_replay.html" if meshcat is not None else None}
    write_json(out / "compound_course.json", summary)
    return summary

