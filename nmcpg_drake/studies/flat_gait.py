"""Experiment 1 (the study's Figure 5): the stage-1 gait on flat ground.

Stick-figure snapshots over 0-8 s, and the right hip, knee and ankle angles over time.
Writes OUT/flat_gait_snapshots.png, OUT/flat_gait_angles.png and OUT/flat_gait.json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..plots import save_figure  # noqa: E402
from ..experiments import load, outcome, walk, write_json  # noqa: E402
from ..model.network import ANKLE_R, HIP_R, KNEE_R  # noqa: E402
from ..plots import plot_stick_figures  # noqa: E402
from ..model.terrain import TerrainConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"  # shipped name or file
    duration: float = 30.0  # s
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    built, result = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                         duration=config.duration)
    plot_stick_figures(result.logs, built, out / "flat_gait_snapshots.png",
                       times=np.arange(0.0, min(8.0, result.sim_time_s), 0.4),
                       title=f"{config.genome} on flat ground, 0-8 s")
    t = result.logs["time"]
    q = result.logs["plant_state"][built.biped.joint_position_indices]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    keep = t <= 8.0
    # Flexion-positive for the hip, as in the study's figure; knee flexion; ankle dorsiflexion.
    ax.plot(t[keep], np.degrees(-q[HIP_R, keep]), label="right hip (flexion +)")
    ax.plot(t[keep], np.degrees(-q[KNEE_R, keep]), label="right knee (flexion +)")
    ax.plot(t[keep], np.degrees(-q[ANKLE_R, keep]), label="right ankle (dorsiflexion +)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("deg")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, out / "flat_gait_angles.png")
    summary = {"genome": config.genome, **outcome(result, built),
               "figures": ["flat_gait_snapshots.png", "flat_gait_angles.png"]}
    write_json(out / "flat_gait.json", summary)
    return summary

