"""Receptors R3 and R4 on the knees (beyond the study): a grid of the up-slope NMs'
concentrations, each pair walked up a slope from several starts and over the compound course.

The study puts all four receptors on the hips' external-input synapses. With the genome's
``receptor_site_34`` set to 1, R3 sits on each knee extensor's synapse and R4 on each knee
flexor's, so the NMs of an up-slope reading (NM3, NM4) change the knees' weights while NM1
and NM2 keep changing the hips'. Each pair (c_NM3, c_NM4) of the grid is walked
``duration`` s up ``slope`` deg from every start speed, and the default compound course
(down, flat, up) ``course_duration`` s from ``course_speed``. A pair walks the slope from a
start as a graded level does (``fitness.level_passed``); it crosses the course when it does
not fall and goes the course's whole length. Every other gene is the genome's. Writes
OUT/knee_receptors.json and OUT/knee_receptors.png (starts walked over the grid, the pairs
that cross the course ringed).
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.evolve.evaluation import trial_runner  # noqa: E402
from nmcpg_drake.evolve.fitness import MAX_START_SPEED, level_passed  # noqa: E402
from nmcpg_drake.experiments import (load, parse_speeds, script_main, slope_terrain,  # noqa: E402
                                     walk_from_starts, write_results)
from nmcpg_drake.model.terrain import TerrainConfig  # noqa: E402
from nmcpg_drake.parsing import parse_floats  # noqa: E402
from nmcpg_drake.trial import TrialConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage2"  # a shipped name or a genome file, its NMs reading the ground
    c3: str = "0,0.1,0.2,0.3,0.4"  # 1, comma-separated c_NM3 values, each in [-1.5, 4]
    c4: str = "-0.5,-0.4,-0.3,-0.2,-0.1,0"  # 1, comma-separated c_NM4 values, [-1.5, 4]
    slope: float = 5.0  # deg, uphill +: the slope each pair walks from every start
    speeds: str = "0.25,0.275,0.3,0.325,0.35"  # m/s, comma-separated start speeds
    duration: float = 30.0  # s per slope trial, > 0
    course_speed: float = 0.3  # m/s, the compound course's start speed
    course_duration: float = 90.0  # s, > 0: long enough to walk the 24-m course's climb
    pass_distance: float = 3.0  # m, a slope trial that lasts and goes this far walks
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    c3s = parse_floats(config.c3, flag="--c3", unit="concentrations")
    c4s = parse_floats(config.c4, flag="--c4", unit="concentrations")
    speeds = parse_speeds(config.speeds)
    if not 0 <= config.course_speed <= MAX_START_SPEED:
        raise ValueError(f"--course-speed takes a start speed in [0, {MAX_START_SPEED:g}] m/s, "
                         f"got {config.course_speed}")
    if not (config.duration > 0 and config.course_duration > 0):
        raise ValueError("--duration and --course-duration must be > 0 s")
    genome_file = load(config.genome)
    genomes = {(c3, c4): genome_file.genome.replace(receptor_site_34=1, c_nm3=c3, c_nm4=c4)
               for c3 in c3s for c4 in c4s}  # validates every value against its range
    course = TerrainConfig(kind="compound")
    course_length = sum(length for length, _ in course.segments)
    slope_runner = trial_runner(genome_file.controller, slope_terrain(config.slope),
                                genome_file.robot, genome_file.numerics)
    course_runner = trial_runner(genome_file.controller, course, genome_file.robot,
                                 genome_file.numerics)
    starts_walked = np.zeros((len(c3s), len(c4s)))
    rows = []
    for i, c3 in enumerate(c3s):
        for j, c4 in enumerate(c4s):
            genome = genomes[(c3, c4)]
            starts = walk_from_starts(slope_runner, genome, speeds, duration=config.duration)
            result = course_runner.run(genome, TrialConfig(duration=config.course_duration,
                                                           forward_velocity=config.course_speed))
            crossed = not result.fell and result.distance_m >= course_length
            starts_walked[i, j] = sum(level_passed(r, config.pass_distance) for r in starts)
            rows.append({"c_nm3": c3, "c_nm4": c4, "starts_walked": int(starts_walked[i, j]),
                         "starts": starts, "course": {
                             "distance_m": result.distance_m, "fell": result.fell,
                             "time_s": result.sim_time_s, "crossed": crossed}})
    both = [r for r in rows if r["course"]["crossed"] and r["starts_walked"] == len(speeds)]
    summary = {"genome": config.genome, "slope_deg": config.slope, "speeds": speeds,
               "course_speed": config.course_speed, "course_length_m": course_length,
               "c3_levels": c3s, "c4_levels": c4s,
               "pairs": len(rows), "pairs_that_cross": sum(r["course"]["crossed"] for r in rows),
               "pairs_that_walk_from_every_start": sum(r["starts_walked"] == len(speeds)
                                                      for r in rows),
               "pairs_that_do_both": [[r["c_nm3"], r["c_nm4"]] for r in both],
               "slopes": [{"slope_deg": config.slope, "rows": rows}]}
    fig, ax = plt.subplots(figsize=(5.4, 4.2))
    image = ax.imshow(starts_walked, origin="lower", aspect="auto", vmin=0, vmax=len(speeds),
                      cmap="viridis", extent=(-0.5, len(c4s) - 0.5, -0.5, len(c3s) - 0.5))
    for r in rows:
        if r["course"]["crossed"]:
            ax.plot(c4s.index(r["c_nm4"]), c3s.index(r["c_nm3"]), "o", mfc="none", mec="w",
                    ms=14, mew=2)
    ax.set_xticks(range(len(c4s)), [f"{c:g}" for c in c4s])
    ax.set_yticks(range(len(c3s)), [f"{c:g}" for c in c3s])
    ax.set_xlabel("c_NM4 (knee flexors)")
    ax.set_ylabel("c_NM3 (knee extensors)")
    ax.set_title(f"{config.slope:+g} deg starts walked (of {len(speeds)});\n"
                 f"ringed: crosses the compound course from {config.course_speed:g} m/s",
                 fontsize=9)
    fig.colorbar(image, ax=ax, label="starts walked")
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    return write_results(out, "knee_receptors", fig, summary)


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
