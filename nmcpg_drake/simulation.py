"""One genome's walk on one terrain, with its outputs: what ``nmcpg simulate`` runs.

:func:`simulate` builds the genome's diagram (``CpgBipedDiagram.from_genome_file``, on the
genome's own numerics or another base mobility), walks one trial and returns its summary:
the trial's fields, the hip weights' modulation, the gait metrics if asked, and what it
walked on. It writes the logged signals (``.npz``) and a Meshcat replay where asked.
"""

import dataclasses
from pathlib import Path

import numpy as np

from .builder import ControllerConfig, CpgBipedDiagram
from .gait import gait_metrics, hip_weight_modulation
from .model.network import NEURON_NAMES
from .model.terrain import TerrainConfig
from .trial import TrialConfig, TrialRunner


def simulate(genome_file, *, name: str, terrain: TerrainConfig = TerrainConfig(),
             trial: TrialConfig = TrialConfig(), base: str | None = None,
             log: str | None = None, meshcat_html: str | None = None, gait: bool = False,
             logged: bool = False) -> tuple:
    """Walks ``genome_file`` (a loaded ``GenomeFile`` called ``name``) once; returns (the
    ``TrialResult``, its summary dict). ``base``: a base mobility other than the genome's
    own; ``log``, ``meshcat_html``: files to write; ``gait``: add the gait metrics;
    ``logged``: log the signals even with neither (for the hip weights' modulation)."""
    meshcat = None
    if meshcat_html:
        from pydrake.geometry import Meshcat
        meshcat = Meshcat()
    robot = genome_file.robot if base is None else dataclasses.replace(genome_file.robot,
                                                                       base=base)
    built = CpgBipedDiagram.from_genome_file(
        genome_file, terrain=terrain, robot=robot,
        controller_config=ControllerConfig(log_period=0.01 if log or gait or logged else 0.0,
                                           fused=True),
        meshcat=meshcat)
    runner = TrialRunner(built)
    if built.visualizer is not None:
        built.start_replay()
    result = runner.run(genome_file.genome, trial)
    outputs = []
    if log:
        np.savez_compressed(log, neuron_names=np.array(NEURON_NAMES), **result.logs)
        outputs.append(log)
    if built.visualizer is not None:
        Path(meshcat_html).write_text(built.finish_replay(runner.context))
        outputs.append(meshcat_html)
    summary = result.summary()
    if result.logs:
        summary.update(hip_weight_modulation(result.logs, genome_file.genome))
    if gait:
        summary["gait"] = gait_metrics(result.logs, built)
    summary.update(genome=name, controller=genome_file.controller, terrain=terrain.kind,
                   slope_deg=terrain.slope_deg if terrain.kind == "slope" else None,
                   knockout=list(trial.knockout), outputs=outputs,
                   initial_speed=trial.forward_velocity,
                   robot=built.robot.record(),  # what it walked, and on what
                   numerics=built.numerics.record())
    if terrain.kind == "compound":
        summary["segments"] = [list(segment) for segment in terrain.segments]
    return result, summary


def text(result, summary: dict) -> str:
    """The walk in a few lines: distance, fall, speed and, if measured, the gait."""
    status = (f"fell at {result.fall_time_s:.2f} s" if result.fell else
              f"failed: {result.failure_reason}" if result.failed else "did not fall")
    lines = [f"{summary['genome']} on {summary['terrain']}: {result.distance_m:.2f} m in "
             f"{result.sim_time_s:.1f} s, {status}; min waist height "
             f"{result.min_waist_height_ratio:.2f} of upright; {result.wall_time_s:.2f} s "
             f"wall ({result.real_time_factor:.1f}x real time)"]
    if "gait" in summary:
        g = summary["gait"]
        lines.append(f"gait: {g['steps']} steps ({g.get('steps_left', 0)} left, "
                     f"{g.get('steps_right', 0)} right, {g.get('scuffs', 0)} scuffs), "
                     f"alternation {g.get('alternation', 0):.2f}, flight "
                     f"{g.get('flight_fraction', 0):.2f}, speed {g.get('speed_mps', 0):.2f} m/s")
    lines += [f"wrote {path}" for path in summary["outputs"]]
    return "\n".join(lines)
