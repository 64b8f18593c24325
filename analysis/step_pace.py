"""The pace and the waist's pitch step by step (beyond the study): whether a walk
festinates, its steps quickening as it leans forward, until it falls.

The genome walks flat ground from each start speed for ``duration`` s. Each step (a
touchdown of either foot, as the gait census counts them: ``gait.touchdowns``) but
the last gives a row: its time and foot, the interval to the next touchdown, the waist's
advance over that interval, its speed (advance / interval) and the torso's mean pitch there
(the incline sensor's reading, deg, forward +: with the forward torso axis the waist's
pitch). Per start the JSON gives the rows and their trends, the least-squares slopes over
the steps' times of the pitch (deg/s) and of the speed (m/s per s): near 0 for a steady
walk, whatever its pitch within a stride; both positive for a festinating one. Writes
OUT/step_pace.json and OUT/step_pace.png (the steps' speed and the pitch over time).
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from nmcpg_drake.experiments import (load, outcome, parse_speeds, script_main,  # noqa: E402
                                     walk, write_json)
from nmcpg_drake.gait import touchdowns  # noqa: E402
from nmcpg_drake.model.terrain import TerrainConfig  # noqa: E402
from nmcpg_drake.plots import save_figure  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage1_3d"  # a shipped name or a genome file
    speeds: str = "0.25,0.30,0.35"  # m/s, comma-separated start speeds
    duration: float = 30.0  # s per walk, > 0
    out: str = "out/analysis"


def step_rows(time: np.ndarray, steps: list, x: np.ndarray, pitch_deg: np.ndarray
              ) -> list[dict]:
    """One row per step but the last: ``steps`` both feet's touchdowns in time order
    ([(time, foot)], ``gait.touchdowns``), ``x`` the waist's forward position and
    ``pitch_deg`` the torso's pitch at the log's ``time``. The advance is x at the next
    touchdown's sample less x at this one's; the pitch the mean over the samples from this
    touchdown to the next (that one excluded)."""
    rows = []
    for (t0, foot), (t1, _) in zip(steps, steps[1:]):
        i, j = np.searchsorted(time, [t0, t1])
        advance = float(x[j] - x[i])
        rows.append({"time_s": t0, "foot": foot, "interval_s": t1 - t0,
                     "advance_m": advance, "speed_m_s": advance / (t1 - t0),
                     "pitch_deg": float(np.mean(pitch_deg[i:j]))})
    return rows


def trends(rows: list[dict]) -> dict:
    """The least-squares slopes over the steps' times of their pitch (deg/s) and of their
    speed (m/s per s); None for both with fewer than three steps."""
    if len(rows) < 3:
        return {"pitch_trend_deg_s": None, "speed_trend_m_s2": None}
    t = np.array([r["time_s"] for r in rows])
    return {"pitch_trend_deg_s": float(np.polyfit(t, [r["pitch_deg"] for r in rows], 1)[0]),
            "speed_trend_m_s2": float(np.polyfit(t, [r["speed_m_s"] for r in rows], 1)[0])}


def run(*, config: Config) -> dict:
    speeds = parse_speeds(config.speeds)
    if not config.duration > 0:
        raise ValueError(f"--duration must be > 0 s, got {config.duration}")
    genome_file = load(config.genome)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    starts = []
    fig, (ax_speed, ax_pitch) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for speed in speeds:
        built, result = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                             duration=config.duration, initial_speed=speed)
        logs = result.logs
        x = built.biped.base_xz(logs["plant_state"])[0]  # every sample's
        pitch = np.degrees(logs["incline"][0])
        rows = step_rows(logs["time"], touchdowns(logs), x, pitch)
        starts.append({"speed": speed, **outcome(result), **trends(rows), "rows": rows})
        ax_speed.plot([r["time_s"] for r in rows], [r["speed_m_s"] for r in rows], ".-",
                      label=f"from {speed:g} m/s")
        ax_pitch.plot(logs["time"], pitch, lw=0.8)
    ax_speed.set_ylabel("step's speed (m/s)")
    ax_speed.legend()
    ax_pitch.set_ylabel("torso pitch (deg, forward +)")
    ax_pitch.set_xlabel("time (s)")
    ax_speed.set_title(f"{config.genome}: pace and pitch, step by step")
    save_figure(fig, out / "step_pace.png")
    summary = {"genome": config.genome, "duration_s": config.duration, "starts": starts,
               "figures": ["step_pace.png"]}
    write_json(out / "step_pace.json", summary)
    return summary | {"starts": [{k: v for k, v in s.items() if k != "rows"}
                                 for s in starts]}


def main():
    script_main(__doc__, Config, run)


if __name__ == "__main__":
    main()
