"""What the study's stage 2 can reach (beyond the study): the genome's gait walked on each
slope with both hips' external-input weights held at every pair of a grid.

Stage 2 changes nothing but those weights: w = w_d + c_NMk(t) (eq 6), R1 / R3 on the hip
extensors' synapses, R2 / R4 on the flexors'. One NM of each sign of the incline is active
at a time, and c_NMk lies in [-1.5, 4], so a weight can be set anywhere in
[w_d - 1.5, w_d + 4]. Held constant for a whole trial (the best case for a uniform slope:
no switching), each grid pair is walked ``duration`` s on each slope, with all four of the
genome's own NMs knocked out, so the weights stay exactly at the pair (a stage-1 genome has
no NMs to knock out). If no pair walks a slope for the whole trial, no neuromodulation on
this gait can, unless switching during a stride does what no constant weight does. On a
uniform slope read by the ground incline (``incline_source`` 1, no lag) a genome's NM pair
acts from the first instant, so its walk with concentrations (c_ext, c_flex) is the grid's
walk at w_d + (c_ext, c_flex), bit for bit.

With several start ``speeds`` each pair is walked from each, and a pair walks a slope only
if it walks from every start (the panels show the time walked, least over the starts).

The grid is ``levels`` values a weight over the whole reach, or, with ``span`` > 0, over
[centre - span, centre + span] clipped to it (the centre w_d, or ``centre``): an evolved
gait can hang on its weights to a few hundredths (``gene_sweep``), finer than a grid over
the whole reach. Writes OUT/modulation_reach.json and OUT/modulation_reach.png (time
walked over the grid, one panel per slope).
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.evolve.evaluation import trial_runner  # noqa: E402
from nmcpg_drake.evolve.fitness import level_passed  # noqa: E402
from nmcpg_drake.experiments import (load, parse_slopes, parse_speeds, script_main,  # noqa: E402
                                     slope_terrain, walk_from_starts, write_results)
from nmcpg_drake.model.genome import gene_range  # noqa: E402
from nmcpg_drake.parsing import parse_floats  # noqa: E402

C_MIN, C_MAX = gene_range("c_nm1")  # 1, the NM concentrations' range (all four alike)


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"  # a shipped name or a genome file
    slopes: str = "5,-5"  # deg, comma-separated, uphill +
    speeds: str = "0.3"  # m/s, comma-separated start speeds, each in [0, 2]
    levels: int = 12  # grid levels per weight, >= 2
    span: float = 0.0  # 1, >= 0: the grid's half-width about its centre; 0: the whole reach
    centre: str = ""  # "EXT,FLEX": the window's centre with span > 0; "": the genome's w_d
    duration: float = 30.0  # s per trial, > 0
    pass_distance: float = 3.0  # m, a trial that lasts and goes this far walks the slope
    out: str = "out/analysis"


def weight_levels(w_d: float, levels: int, span: float = 0.0, centre: float | None = None
                  ) -> np.ndarray:
    """The grid of one hip weight: ``levels`` values over the reach [w_d + C_MIN,
    w_d + C_MAX], or with ``span`` > 0 over [centre - span, centre + span] (centre w_d by
    default) clipped to it."""
    low, high = w_d + C_MIN, w_d + C_MAX
    if span > 0:
        centre = w_d if centre is None else centre
        low, high = max(low, centre - span), min(high, centre + span)
        if not low < high:
            raise ValueError(f"the window {centre:g} +- {span:g} lies outside the reach "
                             f"[{w_d + C_MIN:g}, {w_d + C_MAX:g}]")
    return np.linspace(low, high, levels)


def run(*, config: Config) -> dict:
    if config.levels < 2:
        raise ValueError(f"--levels must be >= 2, got {config.levels}")
    if not config.span >= 0:
        raise ValueError(f"--span must be >= 0 (0: the whole reach), got {config.span}")
    if not config.duration > 0:
        raise ValueError(f"--duration must be > 0 s, got {config.duration}")
    slopes = parse_slopes(config.slopes)
    speeds = parse_speeds(config.speeds)
    centre = (None, None)
    if config.centre:
        centre = parse_floats(config.centre, flag="--centre", unit="weights EXT,FLEX")
        if len(centre) != 2 or not config.span > 0:
            raise ValueError(f"--centre takes two weights EXT,FLEX and needs --span > 0, "
                             f"got {config.centre!r}")
    genome_file = load(config.genome)
    genome = genome_file.genome
    ext_levels = weight_levels(genome.wd_hip_ext, config.levels, config.span, centre[0])
    flex_levels = weight_levels(genome.wd_hip_flex, config.levels, config.span, centre[1])
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    summary = {"genome": config.genome, "duration_s": config.duration, "span": config.span,
               "speeds": speeds,
               "centre": list(centre) if config.centre else None,
               "default_weights": {"ext": genome.wd_hip_ext, "flex": genome.wd_hip_flex},
               "ext_levels": ext_levels.tolist(), "flex_levels": flex_levels.tolist(),
               "slopes": []}
    fig, axes = plt.subplots(1, len(slopes), figsize=(4.2 * len(slopes), 3.8), squeeze=False)
    for ax, slope in zip(axes[0], slopes):
        runner = trial_runner(genome_file.controller, slope_terrain(slope),
                              genome_file.robot, genome_file.numerics)
        time_walked = np.zeros((len(ext_levels), len(flex_levels)))
        rows = []
        for i, w_ext in enumerate(ext_levels):
            for j, w_flex in enumerate(flex_levels):
                starts = walk_from_starts(runner, genome, speeds, duration=config.duration,
                                          hip_default_weights=[w_ext, w_flex],
                                          knockout=[1, 2, 3, 4])
                worst = min(starts, key=lambda r: (r["time_s"], r["distance_m"]))
                time_walked[i, j] = worst["time_s"]
                rows.append({"w_ext": float(w_ext), "w_flex": float(w_flex),
                             **{k: worst[k] for k in ("distance_m", "fell", "failed",
                                                      "time_s")},
                             "starts_walked": sum(level_passed(r, config.pass_distance)
                                                  for r in starts),
                             "starts": starts})
        longest = max(rows, key=lambda r: (r["starts_walked"], r["time_s"], r["distance_m"]))
        walks = [r for r in rows if r["starts_walked"] == len(speeds)]
        summary["slopes"].append({"slope_deg": slope, "longest": longest,
                                  "pairs_that_walk": len(walks), "pairs": len(rows),
                                  "rows": rows})
        image = ax.imshow(time_walked, origin="lower", aspect="auto", vmin=0,
                          vmax=config.duration,
                          extent=(flex_levels[0], flex_levels[-1], ext_levels[0],
                                  ext_levels[-1]))
        if (flex_levels[0] <= genome.wd_hip_flex <= flex_levels[-1]
                and ext_levels[0] <= genome.wd_hip_ext <= ext_levels[-1]):
            ax.plot(genome.wd_hip_flex, genome.wd_hip_ext, "w+", ms=10)  # the genome's w_d
        ax.set_xlabel("hip flexor weight")
        ax.set_ylabel("hip extensor weight")
        ax.set_title(f"{slope:+g} deg: {len(walks)} of {len(rows)} pairs walk")
        fig.colorbar(image, ax=ax, label="time walked (s)")
    return write_results(out, "modulation_reach", fig, summary)


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
