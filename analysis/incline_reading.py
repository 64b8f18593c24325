"""What the neuromodulators see: the incline reading while a genome walks on each slope.

The NMs diffuse when the incline reading crosses their thresholds, so a slope can switch
them only if it moves the reading away from where the walk itself keeps it. Two sensors are
measured on the same walk: the study's, the torso's pitch relative to gravity, and the
ground incline sensor's (the held pitch of a still foot, ``systems/ground_incline.py``;
recorded for a neuromodulated genome whichever of the two its NMs read). For each slope and
sensor: the reading's mean, standard deviation, 5-95 % range and extremes after the first
``skip`` s (until the trial ends or the robot falls), and a histogram with the genome's four
NM thresholds (as the neuron compares them: after its offset). Writes
OUT/incline_reading.png and .json.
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
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for slope in slopes:
        built, result = walk(genome_file, terrain=slope_terrain(slope),
                             duration=config.duration)
        t = result.logs["time"]
        keep = t >= config.skip
        row = {"slope_deg": slope, "fell": result.fell, "fall_time_s": result.fall_time_s,
               "distance_m": result.distance_m, "samples": int(keep.sum())}
        label = f"{slope:+g} deg{' (fell)' if result.fell else ''}"
        for ax, key, prefix in zip(axes, ("incline", "ground_incline"), ("", "ground_")):
            if key not in result.logs or keep.sum() < 2:
                continue
            r = result.logs[key][0][keep]
            row |= {f"{prefix}{name}_rad": float(value) for name, value in (
                ("mean", np.mean(r)), ("sd", np.std(r)), ("p5", np.percentile(r, 5)),
                ("p95", np.percentile(r, 95)), ("min", np.min(r)), ("max", np.max(r)))}
            ax.hist(r, bins=60, alpha=0.5, density=True, label=label)
        summary["slopes"].append(row)
    thresholds = [genome.theta_nm1, genome.theta_nm2, genome.theta_nm3, genome.theta_nm4]
    for ax in axes:
        for k, theta in enumerate(thresholds):
            ax.axvline(theta + genome.incline_offset, color="k", lw=0.8, ls=":")
            ax.text(theta + genome.incline_offset, ax.get_ylim()[1] * 0.95, f"NM{k + 1}",
                    fontsize=7, ha="center")
        ax.set_ylabel("density")
        ax.legend(fontsize=8)
    summary["nm_thresholds_rad"] = thresholds
    summary["incline_offset_rad"] = genome.incline_offset
    axes[0].set_xlabel("torso pitch (rad, forward +): the study's reading")
    axes[1].set_xlabel("ground incline: a still foot's pitch (rad, downhill +)")
    fig.suptitle(f"{config.genome}: the incline readings while walking")
    save_figure(fig, out / "incline_reading.png")
    summary["figures"] = ["incline_reading.png"]
    write_json(out / "incline_reading.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
