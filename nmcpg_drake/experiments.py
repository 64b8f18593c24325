"""Shared pieces of the study's experiments (``analysis/`` scripts and ``nmcpg report``)."""

import argparse
import dataclasses
import json
import sys

import numpy as np

from .builder import ControllerConfig, CpgBipedDiagram
from .gait import gait_metrics
from .model.genome import GenomeError, atomic_write_text, load_genome, load_genome_named
from .parsing import join_negative_values, parse_floats
from .resources import models_dir
from .model.terrain import TerrainConfig, slope_terrain  # noqa: F401 (the scripts' name)
from .trial import PushConfig, TrialConfig, TrialRunner


def shipped(name: str):
    """A shipped genome file (``stage1``, ``stage2``, ``stage2_graded``, ``monolithic``,
    ``example``)."""
    return load_genome(models_dir() / "genomes" / f"{name}.json")


def load(name_or_path: str):
    return load_genome_named(name_or_path)


def walk(genome_file, *, terrain: TerrainConfig, duration: float, push: PushConfig = None,
         knockout=(), log_period: float = 0.01, meshcat=None,
         initial_speed: float = TrialConfig().forward_velocity):
    """(built diagram, TrialResult) of one logged walk, on the numerics the genome was
    evolved on; given ``meshcat``, the result's ``replay_html`` is its replay."""
    built = CpgBipedDiagram.from_genome_file(
        genome_file, terrain=terrain,
        controller_config=ControllerConfig(log_period=log_period, fused=True), meshcat=meshcat)
    if meshcat is not None:
        built.start_replay()
    runner = TrialRunner(built)
    result = runner.run(genome_file.genome, TrialConfig(
        duration=duration, push=push, knockout=list(knockout), forward_velocity=initial_speed))
    if meshcat is not None:
        result.replay_html = built.finish_replay(runner.context)
    return built, result


def outcome(result, built=None) -> dict:
    out = {"distance_m": result.distance_m, "fell": result.fell,
           "fall_time_s": result.fall_time_s, "sim_time_s": result.sim_time_s}
    if result.fell and built is not None:
        if "plant_state" in result.logs:
            x = built.biped.base_xz(result.logs["plant_state"][:, -1])[0]
            out["fall_x_m"] = float(x)
            out["fall_slope_deg"] = float(np.degrees(built.terrain.slope_at(x)))
    if built is not None and "foot_forces" in result.logs:
        out["gait"] = gait_metrics(result.logs, built)
    return out


def parse_slopes(text: str) -> list[float]:
    """A ``--slopes`` value: comma-separated degrees, uphill +."""
    return parse_floats(text, flag="--slopes", unit="degrees")


def parse_speeds(text: str) -> list[float]:
    """A ``--speeds`` value: comma-separated start speeds (m/s), each in [0, the fitness's
    ``MAX_START_SPEED``]."""
    from .evolve.fitness import MAX_START_SPEED
    speeds = parse_floats(text, flag="--speeds", unit="m/s")
    if not speeds or not all(0 <= v <= MAX_START_SPEED for v in speeds):
        raise ValueError(f"--speeds takes start speeds in [0, {MAX_START_SPEED:g}] m/s, got "
                         f"{text!r}")
    return speeds


def walk_from_starts(runner, genome, speeds, **trial) -> list[dict]:
    """One unlogged trial of ``genome`` on ``runner`` (a ``TrialRunner``) from each start
    speed, the other ``TrialConfig`` fields ``trial``: per start its speed, distance_m,
    fell, failed and time_s (the simulated time)."""
    starts = []
    for speed in speeds:
        result = runner.run(genome, TrialConfig(forward_velocity=speed, **trial))
        starts.append({"speed": speed, "distance_m": result.distance_m, "fell": result.fell,
                       "failed": result.failed, "time_s": result.sim_time_s})
    return starts


def write_json(path, data) -> None:
    atomic_write_text(path, json.dumps(data, indent=2, default=float) + "\n")


def write_results(out, name: str, fig, summary: dict) -> dict:
    """Writes OUT/NAME.png (``fig``) and OUT/NAME.json (``summary``, which gains its figure
    list), and returns the summary without each slope's per-trial ``rows``."""
    from .plots import save_figure
    save_figure(fig, out / f"{name}.png")
    summary["figures"] = [f"{name}.png"]
    write_json(out / f"{name}.json", summary)
    return {k: v for k, v in summary.items() if k != "slopes"} | {
        "slopes": [{k: v for k, v in s.items() if k != "rows"} for s in summary["slopes"]]}


def script_main(doc: str, config_type, run) -> None:
    """argparse for an analysis script: its config's fields as flags, then ``run``."""
    parser = argparse.ArgumentParser(description=doc)
    for field in dataclasses.fields(config_type):
        default = field.default if field.default is not dataclasses.MISSING else None
        flag = f"--{field.name.replace('_', '-')}"
        if isinstance(default, bool):
            parser.add_argument(flag, action=argparse.BooleanOptionalAction, default=default)
            continue
        kind = type(default) if default is not None else str
        parser.add_argument(flag, type=kind, default=default, help=f"default {default}")
    args = parser.parse_args(join_negative_values(sys.argv[1:]))
    config = config_type(**{f.name: getattr(args, f.name) for f in dataclasses.fields(config_type)})
    try:
        summary = run(config=config)
    except (GenomeError, ValueError, FileNotFoundError) as e:
        print(f"{parser.prog}: error: {' '.join(str(e).split())}", file=sys.stderr)
        sys.exit(2)
    print(json.dumps(summary, indent=2, default=float))
