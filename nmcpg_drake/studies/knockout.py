"""Experiment 5 (the study's Figure 11): knocking out each neuromodulator in turn.

The stage-2 champion, intact and with each NM removed, on the compound course and under the
push (on flat ground): distance and whether it falls. Writes OUT/knockout.png and
OUT/knockout.json.
"""

import dataclasses
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..plots import save_figure  # noqa: E402
from ..experiments import load, outcome, walk, write_json  # noqa: E402
from ..model.terrain import TerrainConfig  # noqa: E402
from ..trial import PushConfig  # noqa: E402


@dataclasses.dataclass(kw_only=True)
class Config:
    genome: str = "stage2"
    duration: float = 90.0  # s on the compound course (long enough to cross it)
    push_force: float = 30.0  # N, forward, from 4.05 s to 4.8 s (the study's window)
    push_duration: float = 20.0  # s
    out: str = "out/analysis"


def run(*, config: Config) -> dict:
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    genome_file = load(config.genome)
    rows = []
    for knockout in ([], [1], [2], [3], [4]):
        label = "intact" if not knockout else f"NM{knockout[0]} out"
        built, compound = walk(genome_file, terrain=TerrainConfig(kind="compound"),
                               duration=config.duration, knockout=knockout, log_period=0.0)
        _, pushed = walk(genome_file, terrain=TerrainConfig(kind="flat"),
                         duration=config.push_duration, knockout=knockout, log_period=0.0,
                         push=PushConfig(force=config.push_force))
        rows.append({"controller": label, "compound": outcome(compound),
                     "push": outcome(pushed)})
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.5))
    labels = [r["controller"] for r in rows]
    for ax, key, title in ((axes[0], "compound", "compound course"),
                           (axes[1], "push", f"push {config.push_force:g} N")):
        d = [r[key]["distance_m"] for r in rows]
        colors = ["tab:red" if r[key]["fell"] else "tab:blue" for r in rows]
        ax.bar(np.arange(len(rows)), d, color=colors)
        ax.set_xticks(np.arange(len(rows)), labels)
        ax.set_ylabel("distance (m)")
        ax.set_title(f"{title} (red: fell)")
    save_figure(fig, out / "knockout.png")
    summary = {"genome": config.genome, "rows": rows, "figures": ["knockout.png"]}
    write_json(out / "knockout.json", summary)
    return summary

