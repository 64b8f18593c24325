"""How sharply an evolved gait hangs on one of its genes (beyond the study): the genome
walked on each slope with one gene set to each value of a grid around its own, every other
gene as evolved.

The grid is ``points`` values over [value - span x range, value + span x range], clipped to
the gene's range, plus the genome's own value. Each value is walked ``duration`` s on each
slope (0: flat ground). A value *passes* a slope as a graded level does
(``fitness.level_passed``: no fall, at least ``pass_distance`` m). Per slope the JSON
gives the values that pass and the *margin*: the distance from the genome's value to the
nearest grid value that does not pass (0 when the genome itself does not pass there), so a
gait whose margin is one grid step hangs on that gene's exact value. Writes OUT/gene_sweep.json
and OUT/gene_sweep.png (time walked over gene value and slope; passes ringed).
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.evolve.evaluation import trial_runner  # noqa: E402
from nmcpg_drake.evolve.fitness import level_passed  # noqa: E402
from nmcpg_drake.experiments import (load, parse_slopes, script_main, slope_terrain,  # noqa: E402
                                     write_results)
from nmcpg_drake.model.genome import GENE_NAMES, gene_range  # noqa: E402
from nmcpg_drake.trial import TrialConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage2"  # a shipped name or a genome file
    gene: str = "wd_hip_flex"  # one of the genome's genes
    span: float = 0.1  # 1, (0, 1]: half-width of the grid, a fraction of the gene's range
    points: int = 21  # grid values, >= 2 (the genome's own value is added)
    slopes: str = "0,1,-1,2,-2,3"  # deg, comma-separated, uphill +; 0: flat ground
    duration: float = 30.0  # s per trial, > 0
    pass_distance: float = 3.0  # m, > 0: a value that lasts and goes this far passes
    out: str = "out/analysis"


def sweep_values(value: float, low: float, high: float, span: float, points: int
                 ) -> np.ndarray:
    """``points`` values over [value -+ span x (high - low)] clipped to [low, high], and
    ``value`` itself, sorted."""
    width = span * (high - low)
    grid = np.linspace(max(low, value - width), min(high, value + width), points)
    nearest = np.argmin(np.abs(grid - value))
    if abs(grid[nearest] - value) <= 1e-9 * (high - low):  # a grid value is the genome's
        grid[nearest] = value
    return np.unique(np.append(grid, value))


def margin(values: np.ndarray, passed, own: int) -> float:
    """Distance from ``values[own]`` to the nearest value that does not pass (to the nearer
    end of the grid if every value passes; 0 if ``values[own]`` itself does not pass)."""
    passed = np.asarray(passed, dtype=bool)
    if not passed[own]:
        return 0.0
    failing = values[~passed]
    if failing.size == 0:
        return float(min(values[own] - values[0], values[-1] - values[own]))
    return float(np.min(np.abs(failing - values[own])))


def run(*, config: Config) -> dict:
    if config.gene not in GENE_NAMES:
        raise ValueError(f"unknown gene {config.gene!r}; choose one of {', '.join(GENE_NAMES)}")
    if not 0 < config.span <= 1:
        raise ValueError(f"--span must be in (0, 1], got {config.span}")
    if config.points < 2:
        raise ValueError(f"--points must be >= 2, got {config.points}")
    if not config.duration > 0:
        raise ValueError(f"--duration must be > 0 s, got {config.duration}")
    if not config.pass_distance > 0:
        raise ValueError(f"--pass-distance must be > 0 m, got {config.pass_distance}")
    slopes = parse_slopes(config.slopes)
    genome_file = load(config.genome)
    genome = genome_file.genome
    value = float(getattr(genome, config.gene))
    low, high = gene_range(config.gene)
    values = sweep_values(value, low, high, config.span, config.points)
    own = int(np.flatnonzero(values == value)[0])
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    summary = {"genome": config.genome, "gene": config.gene, "value": value,
               "range": [low, high], "values": values.tolist(), "duration_s": config.duration,
               "pass_distance_m": config.pass_distance, "slopes": []}
    time_walked = np.zeros((len(slopes), len(values)))
    passes = np.zeros_like(time_walked, dtype=bool)
    for i, slope in enumerate(slopes):
        runner = trial_runner(genome_file.controller, slope_terrain(slope),
                              genome_file.robot, genome_file.numerics)
        rows = []
        for j, v in enumerate(values):
            result = runner.run(genome.replace(**{config.gene: float(v)}),
                                TrialConfig(duration=config.duration))
            row = {"value": float(v), "distance_m": result.distance_m, "fell": result.fell,
                   "failed": result.failed, "time_s": result.sim_time_s}
            row["passed"] = level_passed(row, config.pass_distance)
            rows.append(row)
            time_walked[i, j], passes[i, j] = row["time_s"], row["passed"]
        summary["slopes"].append({
            "slope_deg": slope, "own": rows[own],
            "values_that_pass": int(passes[i].sum()), "values": len(values),
            "margin": margin(values, passes[i], own), "rows": rows})
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(slopes) + 2.2))
    edges = np.concatenate([[values[0]], (values[1:] + values[:-1]) / 2, [values[-1]]])
    image = ax.pcolormesh(edges, np.arange(len(slopes) + 1) - 0.5, time_walked, vmin=0,
                          vmax=config.duration)
    rows_i, cols_j = np.nonzero(passes)
    ax.plot(values[cols_j], rows_i, "wo", mfc="none", ms=7)
    ax.axvline(value, color="r", lw=1)
    ax.set_yticks(range(len(slopes)), [f"{s:+g} deg" for s in slopes])
    ax.set_xlabel(f"{config.gene} (the genome's: {value:.3g}, red)")
    ax.set_title(f"{config.genome}: time walked ({config.duration:g} s trials; ringed: passes)")
    fig.colorbar(image, ax=ax, label="time walked (s)")
    return write_results(out, "gene_sweep", fig, summary)


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
