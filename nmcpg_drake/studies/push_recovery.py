"""Experiment 4 (the study's Figure 10): a push on the hip, recovery, and the largest push.

A constant horizontal force on the waist from 4.05 s to 4.8 s. Recovery time: the time from
the end of the push until every later stride (left touchdown to left touchdown) has a
period within ``period_tolerance`` and a mean speed within ``speed_tolerance`` of the
unpushed gait's (measured over the same span, after ``settle_time``). The largest force
survived (no fall within ``duration``), forward and backward, is found by bisection for each
genome. Writes OUT/push_recovery.png, OUT/push_replay.html (the first genome's forward
push, in Meshcat) and OUT/push_recovery.json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..plots import save_figure  # noqa: E402
from ..experiments import load, walk, write_json  # noqa: E402
from ..gait import touchdown_times  # noqa: E402
from ..model.terrain import TerrainConfig  # noqa: E402
from ..trial import PushConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genomes: str = "stage1,stage2,monolithic"  # comma-separated names or files
    force: float = 30.0  # N, the push shown in the figure (+ forward)
    start: float = 4.05  # s
    end: float = 4.8  # s
    duration: float = 20.0  # s per trial
    settle_time: float = 8.0  # s, the reference gait is measured after this
    period_tolerance: float = 0.10  # relative
    speed_tolerance: float = 0.15  # relative
    max_force: float = 200.0  # N, bisection upper bound
    bisections: int = 7  # bisection steps per direction
    replay: bool = True  # a Meshcat replay of the first genome's forward push
    out: str = "out/analysis"


def strides(logs):
    """(start time, period, mean speed) of each complete left stride."""
    times = touchdown_times(logs, foot=0)
    t, x = logs["time"], logs["plant_state"][0]
    rows = []
    for a, b in zip(times, times[1:]):
        xa, xb = np.interp([a, b], t, x)
        rows.append((a, b - a, (xb - xa) / (b - a)))
    return np.array(rows).reshape(-1, 3)


def recovery_time(pushed_logs, reference, config) -> float | None:
    period, speed = reference
    rows = strides(pushed_logs)
    rows = rows[rows[:, 0] >= config.end]
    if not len(rows):
        return None
    ok = ((np.abs(rows[:, 1] - period) <= config.period_tolerance * period)
          & (np.abs(rows[:, 2] - speed) <= config.speed_tolerance * abs(speed)))
    for k in range(len(rows)):
        if ok[k:].all():
            return float(rows[k, 0] - config.end)
    return None


def survives(genome_file, force, config) -> bool:
    _, result = walk(genome_file, terrain=TerrainConfig(kind="flat"), duration=config.duration,
                     push=PushConfig(force=force, start=config.start, end=config.end),
                     log_period=0.0)
    return not result.fell and not result.failed


def largest_push(genome_file, sign, config) -> float:
    """The largest |force| survived in direction ``sign`` (bisection; 0 if none is)."""
    lo, hi = 0.0, config.max_force
    if survives(genome_file, sign * hi, config):
        return hi
    for _ in range(config.bisections):
        mid = (lo + hi) / 2
        if survives(genome_file, sign * mid, config):
            lo = mid
        else:
            hi = mid
    return lo


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    summary = {"window_s": [config.start, config.end], "genomes": {}}
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for name in config.genomes.split(","):
        genome_file = load(name)
        _, calm = walk(genome_file, terrain=TerrainConfig(kind="flat"), duration=config.duration)
        reference_rows = strides(calm.logs)
        reference_rows = reference_rows[reference_rows[:, 0] >= config.settle_time]
        row = {"unpushed_fell": calm.fell}
        reference = None
        if calm.fell or not len(reference_rows):
            row["note"] = "the unpushed gait falls or has no strides: no recovery measured"
        else:
            reference = (float(np.median(reference_rows[:, 1])),
                         float(np.median(reference_rows[:, 2])))
            row["reference_period_s"], row["reference_speed_mps"] = reference
        for label, sign in (("forward", 1.0), ("backward", -1.0)):
            meshcat = None
            if config.replay and label == "forward" and not summary.get("replay"):
                from pydrake.geometry import Meshcat
                meshcat = Meshcat()
            _, pushed = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                             duration=config.duration,
                             push=PushConfig(force=sign * config.force, start=config.start,
                                             end=config.end), meshcat=meshcat)
            if meshcat is not None:
                (out / "push_replay.html").write_text(pushed.replay_html)
                summary["replay"] = "push_replay.html"
            row[f"{label}_push_fell"] = pushed.fell
            if reference is not None:
                row[f"{label}_recovery_time_s"] = (None if pushed.fell else
                                                   recovery_time(pushed.logs, reference, config))
                if label == "forward":
                    rows = strides(pushed.logs)
                    ax.plot(rows[:, 0], rows[:, 2], "o-", ms=3,
                            label=f"{name}, +{config.force:g} N")
        if reference is not None:
            row["largest_forward_push_N"] = largest_push(genome_file, 1.0, config)
            row["largest_backward_push_N"] = largest_push(genome_file, -1.0, config)
        else:  # it falls without a push: no push is survived
            row["largest_forward_push_N"] = row["largest_backward_push_N"] = None
        summary["genomes"][name] = row
    ax.axvspan(config.start, config.end, color="0.85", label="push")
    ax.set_xlabel("stride start (s)")
    ax.set_ylabel("stride speed (m/s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save_figure(fig, out / "push_recovery.png")
    summary["figures"] = ["push_recovery.png"]
    write_json(out / "push_recovery.json", summary)
    return summary

