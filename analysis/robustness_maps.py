"""Robustness maps (beyond the study): slopes walked across a sweep, and the largest push
survived against the phase of the gait at which it starts.

Slope sweep: each genome walks ``duration`` s on uniform slopes from ``slope_min`` to
``slope_max`` deg. Push map: a forward push of ``push_length`` s starting at phases 0..1 of a
left stride (left touchdown to left touchdown) measured on the unpushed walk after
``settle_time``; at each phase the largest force survived (bisection, no fall within
``duration``). Writes OUT/robustness_slopes.png, OUT/robustness_push_phase.png and
OUT/robustness_maps.json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.experiments import load, script_main, walk, write_json  # noqa: E402
from nmcpg_drake.gait import touchdown_times  # noqa: E402
from nmcpg_drake.plots import save_figure  # noqa: E402
from nmcpg_drake.model.terrain import TerrainConfig  # noqa: E402
from nmcpg_drake.trial import PushConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genomes: str = "stage1,stage2,monolithic"  # comma-separated names or files
    slope_min: float = -10.0  # deg
    slope_max: float = 10.0  # deg
    slope_step: float = 1.0  # deg
    duration: float = 30.0  # s per slope trial
    push_genome: str = "stage1"  # the genome of the push map
    phases: int = 8  # phases per stride
    push_length: float = 0.2  # s
    push_duration: float = 15.0  # s per push trial
    settle_time: float = 8.0  # s before the stride the phases refer to
    max_force: float = 200.0  # N
    bisections: int = 6
    out: str = "out/analysis"


def slope_sweep(genome_file, slopes, duration):
    rows = []
    for slope in slopes:
        _, result = walk(genome_file, terrain=TerrainConfig(kind="slope", slope_deg=slope),
                         duration=duration, log_period=0.0)
        rows.append({"slope_deg": float(slope), "distance_m": result.distance_m,
                     "fell": result.fell, "fall_time_s": result.fall_time_s})
    return rows


def push_phase_map(genome_file, config):
    _, calm = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                   duration=config.push_duration)
    if calm.fell:
        return {"note": "the unpushed gait falls: no push map"}
    times = touchdown_times(calm.logs, foot=0)
    times = times[times >= config.settle_time]
    if len(times) < 2:
        return {"note": "no complete stride after the settle time"}
    start, period = float(times[0]), float(times[1] - times[0])

    def survives(force, t0):
        _, r = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                    duration=config.push_duration, log_period=0.0,
                    push=PushConfig(force=force, start=t0, end=t0 + config.push_length))
        return not r.fell and not r.failed

    rows = []
    for phase in np.arange(config.phases) / config.phases:
        t0 = start + phase * period
        lo, hi = 0.0, config.max_force
        if survives(hi, t0):
            lo = hi
        else:
            for _ in range(config.bisections):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if survives(mid, t0) else (lo, mid)
        rows.append({"phase": float(phase), "push_start_s": t0, "largest_push_N": lo})
    return {"stride_start_s": start, "stride_period_s": period, "rows": rows}


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    slopes = np.arange(config.slope_min, config.slope_max + 1e-9, config.slope_step)
    summary = {"slopes": {}}
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name in config.genomes.split(","):
        rows = slope_sweep(load(name), slopes, config.duration)
        summary["slopes"][name] = rows
        ax.plot([r["slope_deg"] for r in rows], [r["distance_m"] for r in rows], "o-", label=name)
    ax.set_xlabel("slope (deg, uphill +)")
    ax.set_ylabel(f"distance in {config.duration:g} s (m)")
    ax.grid(alpha=0.3)
    ax.legend()
    save_figure(fig, out / "robustness_slopes.png")
    push = push_phase_map(load(config.push_genome), config)
    summary["push_phase"] = {"genome": config.push_genome, **push}
    fig, ax = plt.subplots(figsize=(6, 3.5))
    if "rows" in push:
        ax.plot([r["phase"] for r in push["rows"]], [r["largest_push_N"] for r in push["rows"]],
                "o-")
    ax.set_xlabel("phase of the left stride at push start")
    ax.set_ylabel("largest forward push survived (N)")
    ax.set_title(push.get("note", f"{config.push_genome}, {config.push_length:g}-s pushes"))
    ax.grid(alpha=0.3)
    save_figure(fig, out / "robustness_push_phase.png")
    summary["figures"] = ["robustness_slopes.png", "robustness_push_phase.png"]
    write_json(out / "robustness_maps.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
