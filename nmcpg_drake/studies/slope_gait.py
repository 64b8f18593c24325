"""Experiment 2 (the study's Figure 6): the stage-2 gait walking up and down 5-deg slopes.

Hip flexor and extensor outputs and the modulated weights over time on +5 and -5 deg (the
hips', and the knees' where the genome puts receptors R3 and R4 on them).
Writes OUT/slope_gait.png and OUT/slope_gait.json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..plots import save_figure  # noqa: E402
from ..experiments import load, outcome, walk, write_json  # noqa: E402
from ..model.network import HIP_R, KNEE_R, ext, flex  # noqa: E402
from ..model.terrain import TerrainConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage2"
    duration: float = 30.0  # s
    window: float = 6.0  # s, the span plotted (from the start)
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    fig, axes = plt.subplots(2, 2, figsize=(11, 6), sharex=True)
    summary = {"genome": config.genome, "slopes": {}}
    for column, slope in enumerate((5.0, -5.0)):
        built, result = walk(genome_file, terrain=TerrainConfig(kind="slope", slope_deg=slope),
                             duration=config.duration)
        t = result.logs["time"]
        keep = t <= config.window
        y, w = result.logs["neuron_outputs"], result.logs["weights"]
        axes[0, column].plot(t[keep], y[ext(HIP_R), keep], label="right hip extensor")
        axes[0, column].plot(t[keep], y[flex(HIP_R), keep], label="right hip flexor")
        axes[0, column].set_title(f"{slope:+g} deg: {result.distance_m:.1f} m in "
                                  f"{result.sim_time_s:.0f} s{', fell' if result.fell else ''}")
        axes[1, column].plot(t[keep], w[ext(HIP_R), keep], label="extensor weight")
        axes[1, column].plot(t[keep], w[flex(HIP_R), keep], label="flexor weight")
        if genome_file.genome.receptor_site_34 == 1:  # R3, R4 on the knees
            axes[1, column].plot(t[keep], w[ext(KNEE_R), keep], label="knee extensor weight")
            axes[1, column].plot(t[keep], w[flex(KNEE_R), keep], label="knee flexor weight")
        axes[1, column].set_xlabel("time (s)")
        for ax in axes[:, column]:
            ax.legend(fontsize=7)
            ax.grid(alpha=0.3)
        summary["slopes"][f"{slope:+g}"] = outcome(result, built) | {
            "mean_extensor_weight": float(w[ext(HIP_R)].mean()),
            "mean_flexor_weight": float(w[flex(HIP_R)].mean())} | ({
                "mean_knee_extensor_weight": float(w[ext(KNEE_R)].mean()),
                "mean_knee_flexor_weight": float(w[flex(KNEE_R)].mean())}
                if genome_file.genome.receptor_site_34 == 1 else {})
    axes[0, 0].set_ylabel("neuron output")
    axes[1, 0].set_ylabel("external-input weight")
    save_figure(fig, out / "slope_gait.png")
    summary["figures"] = ["slope_gait.png"]
    write_json(out / "slope_gait.json", summary)
    return summary

