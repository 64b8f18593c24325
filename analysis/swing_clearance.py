"""How much room a gait leaves under a foot of another length (#44).

A genome walks flat ground on its own numerics and feet, logged every 10 ms. Each logged
configuration is then set on the plant of another sole layout (the same joints; only the
feet's sole spheres differ), and each sole sphere's height above the ground is read. For
each swing of the walk (a foot that carries less than 1 N on its own feet for at least
0.1 s), the least height over the swing's middle 60 % and the sphere that has it: where a
layout's least height is below 0, that foot would strike the ground in mid-swing. Per
layout: the swings, the median least height (m), the share of swings below 0 and how
often each sphere (0 the heel, the last the toe) is the lowest. Writes
OUT/swing_clearance.json.
"""

import dataclasses
from pathlib import Path

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.experiments import load, script_main, walk, write_json
from nmcpg_drake.model.biped import SOLE_LAYOUTS, add_biped
from nmcpg_drake.model.terrain import Terrain, TerrainConfig

SWING_FORCE_N = 1.0  # N, a foot carrying less than this swings
MIN_SWING_S = 0.1  # s, shorter unloadings are not swings
MIDDLE = 0.6  # the share of a swing, about its middle, whose least height is read


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1"
    layouts: str = "heel_toe,long_quarter"  # comma-separated SOLE_LAYOUTS
    duration: float = 10.0  # s of flat ground
    out: str = "out/analysis"


def swings(forces: np.ndarray, period: float) -> list:
    """(foot, first sample, end sample) of each swing in a (2, n) log of the feet's vertical
    forces sampled every ``period`` s: runs below SWING_FORCE_N of at least MIN_SWING_S,
    begun and ended inside the log."""
    out = []
    for foot in range(2):
        off = forces[foot] < SWING_FORCE_N
        starts = np.nonzero(~off[:-1] & off[1:])[0] + 1
        ends = np.nonzero(off[:-1] & ~off[1:])[0] + 1
        for start in starts:
            later = ends[ends > start]
            if len(later) and (later[0] - start) * period >= MIN_SWING_S:
                out.append((foot, int(start), int(later[0])))
    return sorted(out, key=lambda s: s[1])


def sphere_heights(states: np.ndarray, layout: str, robot) -> np.ndarray:
    """(n, 2, k): each logged state's sole spheres' bottoms above flat ground (m), per foot,
    on the plant of ``robot`` (a ``RobotConfig``) with the feet of ``layout``."""
    biped = add_biped(DiagramBuilder(), terrain=Terrain.from_config(TerrainConfig()),
                      robot=dataclasses.replace(robot, sole_contacts=layout))
    plant = biped.plant
    context = plant.CreateDefaultContext()
    out = np.empty((states.shape[1], 2, biped.sole_points.shape[1]))
    for k in range(states.shape[1]):
        plant.SetPositionsAndVelocities(context, states[:, k])
        out[k] = biped.sole_heights(context)
    return out


def run(*, config: Config) -> dict:
    layouts = [name.strip() for name in config.layouts.split(",") if name.strip()]
    unknown = [name for name in layouts if name not in SOLE_LAYOUTS]
    if unknown or not layouts:
        raise ValueError(f"--layouts takes comma-separated sole layouts of "
                         f"{', '.join(SOLE_LAYOUTS)}, got {config.layouts!r}")
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    period = 0.01
    _, result = walk(genome_file, terrain=TerrainConfig(kind="flat"), duration=config.duration,
                     log_period=period)
    found = swings(result.logs["foot_forces"], period)
    summary = {"genome": config.genome, "own_layout": genome_file.robot.sole_contacts,
               "distance_m": result.distance_m, "fell": result.fell, "swings": len(found),
               "layouts": {}}
    for layout in layouts:
        heights = sphere_heights(result.logs["plant_state"], layout, genome_file.robot)
        least, lowest = [], []
        for foot, start, end in found:
            trim = int(round((end - start) * (1 - MIDDLE) / 2))
            middle = heights[start + trim:end - trim, foot]  # (samples, spheres)
            least.append(float(middle.min()))
            lowest.append(int(np.unravel_index(np.argmin(middle), middle.shape)[1]))
        summary["layouts"][layout] = {
            "median_least_height_m": float(np.median(least)) if least else None,
            "share_below_ground": float(np.mean(np.array(least) < 0)) if least else None,
            "lowest_sphere_counts": np.bincount(lowest, minlength=heights.shape[2]).tolist(),
            "least_heights_m": least}
    write_json(out / "swing_clearance.json", summary)
    return summary


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
