"""What the neuromodulators see: the incline reading while a genome walks on each slope.

The NMs diffuse when the incline reading (the torso's pitch relative to gravity) crosses
their thresholds, so a slope can switch them only if it moves the reading away from where
the walk itself keeps it. For each slope: the reading's mean, standard deviation and 5-95 %
range after the first second (until the trial ends or the robot falls), and a histogram
with the genome's four NM thresholds. Writes OUT/incline_reading.png and .json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.experiments import (load, parse_slopes, script_main, slope_terrain,  # noqa: E402
                                     walk, write_json)
from nmcpg_drake.plots import save_figure  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"
    slopes: str = "0,5,-5"  # deg, comma-separated; 0 is flat ground
    duration: float = 30.0  # s per slope
    skip: float = 1.0  # s, the start left out of the statistics
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    slopes = parse_slopes(config.slopes)
    if not 0 <= config.skip < config.duration:
        raise ValueError(f"--skip must be in [0, duration), got {config.skip}")
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    genome = genome_file.genome
    summary = {"genome": config.genome, "slopes": []}
    fig, ax = plt.subplots(figsize=(8, 4))
    for slope in slopes:
        built, result = walk(genome_file, terrain=slope_terrain(slope),
                             duration=config.duration)
        t, reading = result.logs["time"], result.logs["incline"][0]
        keep = t >= config.skip
        row = {"slope_deg": slope, "fell": result.fell, "fall_time_s": result.fall_time_s,
               "distance_m": result.distance_m, "samples": int(keep.sum())}
        if keep.sum() >= 2:
            r = reading[keep]
            row |= {"mean_rad": float(np.mean(r)), "sd_rad": float(np.std(r)),
                    "p5_rad": float(np.percentile(r, 5)), "p95_rad": float(np.percentile(r, 95))}
            ax.hist(r, bins=60, alpha=0.5, density=True,
                    label=f"{slope:+g} deg{' (fell)' if result.fell else ''}")
        summary["slopes"].append(row)
    thresholds = [genome.theta_nm1, genome.theta_nm2, genome.theta_nm3, genome.theta_nm4]
    for k, theta in enumerate(thresholds):
        ax.axvline(theta, color="k", lw=0.8, ls=":")
        ax.text(theta, ax.get_ylim()[1] * 0.95, f"NM{k + 1}", fontsize=7, ha="center")
    summary["nm_thresholds_rad"] = thresholds
    ax.set_xlabel("incline reading: torso pitch (rad, forward +)")
    ax.set_ylabel("density")
    ax.set_title(f"{config.genome}: the incline reading while walking")
    ax.legend(fontsize=8)
    save_figure(fig, out / "incline_reading.png")
    summary["figures"] = ["incline_reading.png"]
    write_json(out / "incline_reading.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
