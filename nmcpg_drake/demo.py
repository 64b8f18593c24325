"""The main job: a shipped evolved genome on every terrain (``nmcpg demo``).

:func:`run` walks the genome on flat ground, up and down 5 deg and over the compound
course, and writes into its folder ``summary.json`` (every trial and gait metric), a
Meshcat replay (and, for a robot on the floating base, the same replay from behind) and a
plot of the signals (of the compound course, or of flat ground for a
genome that stage 1 made: a flat-ground walker) and the diagram.
"""

import json
from pathlib import Path

from .builder import ControllerConfig, CpgBipedDiagram
from .diagram_drawing import write_diagram
from .gait import gait_metrics
from .model.terrain import TerrainConfig
from .plots import plot_walk
from .trial import TrialConfig, TrialRunner

TERRAINS = (("flat", 0.0), ("slope", 5.0), ("slope", -5.0), ("compound", 0.0))


def shown_terrain(genome_file) -> str:
    """The terrain replayed and plotted: flat for a stage-1 genome, else the course."""
    return "flat" if str(genome_file.metadata.get("stage")) == "1" else "compound"


def run(genome_file, *, name: str, duration: float = 30.0, out="out/demo") -> dict:
    """Walks ``genome_file`` (called ``name``) ``duration`` s on each of :data:`TERRAINS`
    and writes the outputs into ``out``; returns the summary that ``summary.json`` holds."""
    from pydrake.geometry import Meshcat
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows, replays = [], []
    meshcat = Meshcat()
    shown = shown_terrain(genome_file)
    for kind, slope in TERRAINS:
        replay = kind == shown
        built = CpgBipedDiagram.from_genome_file(
            genome_file, terrain=TerrainConfig(kind=kind, slope_deg=slope),
            controller_config=ControllerConfig(log_period=0.01, fused=True),
            meshcat=meshcat if replay else None)
        if replay:
            built.start_replay()
        runner = TrialRunner(built)
        result = runner.run(genome_file.genome, TrialConfig(duration=duration))
        label = kind if kind != "slope" else f"slope {slope:+g} deg"
        rows.append(dict(terrain=label, **result.summary(),
                         gait=gait_metrics(result.logs, built)))
        if replay:
            replays.append(f"{shown}_replay.html")
            (out / replays[-1]).write_text(built.finish_replay(runner.context))
            if built.robot.base != "planar":  # out of the plane: the sway, from behind
                replays.append(f"{shown}_replay_behind.html")
                (out / replays[-1]).write_text(built.replay_view(runner.context, "behind"))
            plot_walk(result.logs, built, out / f"{shown}_walk.png",
                      title=f"{name} on "
                            + ("flat ground" if shown == "flat" else "the compound course"))
            write_diagram(built.diagram, out / "diagram.svg")
    summary = {"genome": name, "controller": genome_file.controller,
               "genome_metadata": genome_file.metadata, "duration_s": duration,
               "trials": rows, "shown": shown, "replays": replays, "out": str(out)}
    (out / "summary.json").write_text(json.dumps(
        {k: v for k, v in summary.items() if k not in ("shown", "replays", "out")},
        indent=2) + "\n")
    return summary


def table(summary: dict) -> str:
    """One row per terrain, then where the outputs are."""
    lines = [f"{'terrain':<16} {'distance m':>10} {'fell':>6} {'speed m/s':>9} {'steps':>6} "
             f"{'RTF':>6}"]
    for row in summary["trials"]:
        lines.append(f"{row['terrain']:<16} {row['distance_m']:>10.2f} {str(row['fell']):>6} "
                     f"{row['gait'].get('speed_mps', 0):>9.2f} {row['gait']['steps']:>6} "
                     f"{row['real_time_factor']:>6.1f}")
    shown = summary["shown"]
    replays = " and ".join(summary["replays"])
    lines.append(f"outputs in {summary['out']}/: summary.json, {replays} (open in a browser), "
                 f"{shown}_walk.png, diagram.svg")
    return "\n".join(lines)
