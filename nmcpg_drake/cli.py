"""The ``nmcpg`` command: simulate, draw, evolve, plot, benchmark and analyse.

Every sub-command turns bad input into one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import sys
from pathlib import Path


# TrialConfig's initial speed (m/s), repeated here so that `--help` needs no pydrake import;
# a test keeps the two equal.
DEFAULT_INITIAL_SPEED = 0.3


class UsageError(Exception):
    """Bad input: printed as one line, exit status 2."""


def _real(lo: float, hi: float, *, lo_open: bool = False, hi_open: bool = False,
          integer: bool = False):
    """An argparse type: a finite number (an integer if ``integer``) in the interval from
    ``lo`` to ``hi``, each end open or closed; a value outside it is refused in one line."""
    interval = (f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}")

    def parse(text: str):
        try:
            number = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"not {'an integer' if integer else 'a number'}: {text!r}") from None
        if not math.isfinite(number):
            raise argparse.ArgumentTypeError(f"must be finite, got {text}")
        if (number < lo or number > hi or (lo_open and number == lo)
                or (hi_open and number == hi)):
            raise argparse.ArgumentTypeError(f"must be in {interval}, got {text}")
        return number
    return parse


# Documented bounds of the numeric flags (the trial's, checked again by TrialConfig).
MAX_DURATION_S = 600.0  # s, the longest trial (trial.MAX_DURATION_S; a test keeps them equal)
MAX_SPEED_MPS = 2.0  # m/s, the largest initial speed (trial.MAX_INITIAL_SPEED_MPS)
_duration = _real(0.0, MAX_DURATION_S, lo_open=True)
_time = _real(0.0, MAX_DURATION_S)
_speed = _real(0.0, MAX_SPEED_MPS)
_slope = _real(-45.0, 45.0, lo_open=True, hi_open=True)
_pitch_deg = _real(0.0, 90.0)
_rate = _real(0.0, 1.0)
_seed = _real(0, 2**32 - 1, integer=True)
_workers = _real(1, 1024, integer=True)


def _count(lo: int, hi: int = 1_000_000):
    return _real(lo, hi, integer=True)


def _output_file(text: str) -> str:
    """An argparse type: a file that can be written (its folder exists and is writable; it
    is not a folder). Checked before any work starts."""
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder, not a file")
    parent = path.parent
    if not parent.is_dir():
        raise argparse.ArgumentTypeError(f"cannot write {text}: folder {parent} does not exist")
    if not os.access(parent, os.W_OK):
        raise argparse.ArgumentTypeError(f"cannot write {text}: folder {parent} is not writable")
    if path.exists() and not os.access(path, os.W_OK):
        raise argparse.ArgumentTypeError(f"cannot write {text}: not writable")
    return text


def _output_dir(text: str) -> str:
    """An argparse type: a folder that exists and is writable, or can be made (its nearest
    existing ancestor is a writable folder). Checked before any work starts."""
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} exists and is not a folder")
    ancestor = path
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        raise argparse.ArgumentTypeError(f"cannot make folder {text}: {ancestor} is a file")
    if not os.access(ancestor, os.W_OK):
        raise argparse.ArgumentTypeError(f"cannot write in {ancestor}")
    return text


# An --out given as a file of these kinds is an old spelling: --out is a folder everywhere.
_FILE_SUFFIXES = (".svg", ".png", ".dot", ".pdf", ".json", ".html", ".csv", ".npz")


def _out_dir(writes: str):
    """An argparse type: an output folder (``_output_dir``) that the command writes
    ``writes`` into; a file name (the old spelling of --out for some commands) is refused
    with the new one."""
    def parse(text: str) -> str:
        if Path(text).suffix.lower() in _FILE_SUFFIXES:
            raise argparse.ArgumentTypeError(
                f"--out is a folder (this command writes {writes} in it), got the file "
                f"{text}: give --out {Path(text).parent}")
        return _output_dir(text)
    return parse


class _Retired(argparse.Action):
    """A flag (or positional) retired for a new spelling: using it stops the command in
    one line that gives the new one. Hidden from --help; absent from the parsed args."""

    def __init__(self, option_strings, dest, *, message: str, **kwargs):
        super().__init__(option_strings, dest, nargs="?", default=argparse.SUPPRESS,
                         help=argparse.SUPPRESS, **kwargs)
        self.message = message

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(self.message.format(value=values if values is not None else "..."))


def _optional_genome(p, command: str, default: str) -> None:
    """The genome of demo and bench: positional as in every command (a file or a shipped
    name), optional with ``default``; their old ``--genome G`` is a clear error."""
    p.add_argument("genome", nargs="?", default=default,
                   help=f"genome file or shipped name (default {default})")
    p.add_argument("--genome", dest="retired_genome", action=_Retired,
                   message=f"--genome is retired: the genome comes first, as in every command: "
                           f"nmcpg {command} {{value}}")


def _to_stderr(message: str) -> None:
    print(message, file=sys.stderr)


def _progress(quiet: bool):
    """A run's progress callback: lines on stderr, or None when its output is JSON."""
    return None if quiet else _to_stderr


def _command(p, plan, do) -> None:
    """Registers a sub-command as ``plan`` (args -> dict of everything its run depends on:
    typed configs, inputs, outputs) and ``do`` (that dict -> the run). A flag reaches the
    run only through the plan, so a flag that changes nothing shows there
    (tests/test_cli_flags.py walks every flag of every command through it)."""
    p.set_defaults(func=lambda args: do(plan(args)), plan=plan, run=do)


def _config_file(text: str) -> str:
    return _input_file("config file", (".yaml", ".yml"))(text)


def _input_dir(text: str) -> str:
    """An argparse type: a folder that exists."""
    if not Path(text).is_dir():
        raise argparse.ArgumentTypeError(f"folder not found: {text}")
    return text


def _input_file(kind: str, suffixes: tuple[str, ...] = ()):
    """An argparse type: a readable text file (UTF-8, no NUL bytes) of the given suffixes."""
    def parse(text: str) -> str:
        path = Path(text)
        if not path.is_file():
            raise argparse.ArgumentTypeError(
                f"{kind} not found: {text}" if not path.exists() else f"{text} is not a file")
        if suffixes and path.suffix.lower() not in suffixes:
            raise argparse.ArgumentTypeError(
                f"{kind} must be a {' or '.join(suffixes)} file, got {text}")
        try:
            data = path.read_bytes()
        except OSError as e:
            raise argparse.ArgumentTypeError(f"cannot read {kind} {text}: {e.strerror}"
                                             ) from None
        try:
            data.decode("utf-8")
            binary = b"\0" in data
        except UnicodeDecodeError:
            binary = True
        if binary:
            raise argparse.ArgumentTypeError(f"{kind} {text} is binary, not UTF-8 text")
        return text
    return parse


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2 (argparse's own status for usage errors)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _command_line() -> str:
    return "nmcpg " + " ".join(shlex.quote(a) for a in sys.argv[1:])


# ------------------------------------------------------------------------- evolve
def _add_evolve(sub):
    p = sub.add_parser("evolve", help="evolve a genome (stage 1, 2 or the monolithic baseline)",
                       description="Evolve CPG genomes with the binary GA; writes "
                                   "DIR/history.csv, DIR/checkpoint.json, DIR/champion.json.")
    p.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                   help="an EvolutionConfig as YAML (Drake's yaml_load_typed; its fitness, "
                        "scenarios, score and aggregate, is set there only); the flags "
                        "below override its fields")
    p.add_argument("--stage", choices=("1", "2", "monolithic"))
    p.add_argument("--population", type=_count(4), help="default 100, >= 4")
    p.add_argument("--generations", type=_count(1), help="default 200")
    p.add_argument("--crossover-rate", type=_rate, help="per pair, [0, 1], default 0.2")
    p.add_argument("--mutation-rate", type=_rate, help="per gene, [0, 1], default 0.1")
    p.add_argument("--elite", type=_count(0), help="default 2")
    p.add_argument("--tournament", type=_count(1), help="default 3")
    p.add_argument("--seed", type=_seed, help="default 0")
    p.add_argument("--duration", type=_duration,
                   help=f"trial length, s, (0, {MAX_DURATION_S:g}], default 30")
    p.add_argument("--evolve-base", action="store_const", const=True,
                   help="stage 2 / monolithic: evolve the stage-1 genes too (our option; "
                        "the study evolves only the stage's own genes)")
    p.add_argument("--base-mutation-rate", type=_rate,
                   help="with --evolve-base: the stage-1 genes' own mutation rate, per gene "
                        "(default: --mutation-rate)")
    _add_run_options(p)
    p.add_argument("--from", dest="from_dir", type=_input_dir,
                   help="stage-1 run folder: its last population starts stage 2 and the "
                        "monolithic baseline (required), or another stage-1 run (optional)")
    _command(p, _plan_evolve, _evolve)


def _plan_evolve(args) -> dict:
    from .evolve.evolution import EvolutionConfig
    if args.stage is None and not args.config:
        raise UsageError("give --stage (1, 2 or monolithic) or --config")
    return dict(_run_plan(args), config=_load_typed(EvolutionConfig, args),
                from_dir=args.from_dir)


def _evolve(plan) -> None:
    from .evolve.evolution import Evolution
    _run(plan, lambda evaluator: Evolution(
        plan["config"], out_dir=plan["out"], evaluator=evaluator, from_dir=plan["from_dir"],
        command=_command_line()), counted="generation")


def _run_plan(args) -> dict:
    """The plan's part that every run (evolve, refine) has: engine, folder, resume."""
    return {"workers": args.workers, "dask_scheduler": args.dask_scheduler, "out": args.out,
            "resume": args.resume, "progress": not args.no_progress}


def _run(plan, make, *, counted: str, of: str = "") -> None:
    """Runs ``make(evaluator)`` (an Evolution or a Refinement) on the engine the plan
    names, then prints its best."""
    evaluator = _evaluator(plan)
    try:
        result = make(evaluator).run(resume=plan["resume"], progress=plan["progress"])
    except ValueError as e:
        raise UsageError(str(e)) from None
    finally:
        evaluator.close()
    best = result["best"]
    print(f"best fitness {best['fitness']:.4g}{of} ({counted} {best['generation']}); wrote "
          f"{Path(plan['out']) / 'champion.json'}, {Path(plan['out']) / 'history.csv'}")


# ------------------------------------------------------------------------- refine
def _add_refine(sub):
    p = sub.add_parser("refine", help="refine an evolved genome with CMA-ES (ours)",
                       description="Refine a genome with CMA-ES on a fitness over "
                                   "scenarios (by default every level of flat ground and "
                                   "+-2, +-3.5, +-5 deg walked, each scoring time x distance "
                                   "credit, summed); writes DIR/history.csv, "
                                   "DIR/checkpoint.json, DIR/champion.json.")
    p.add_argument("genome", help="the start: a genome JSON file or a shipped genome's name")
    p.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                   help="a RefineConfig as YAML (Drake's yaml_load_typed; its fitness, "
                        "scenarios, score and aggregate, is set there only; default: flat "
                        "ground and +-2, +-3.5, +-5 deg, each level's score summed); the "
                        "flags below override its fields")
    p.add_argument("--genes", choices=("all", "1", "2", "monolithic", "feedback"),
                   help="the genes searched (default all: stage 1 and the controller's own; "
                        "feedback: the gains the start's design turns on, its gait held)")
    p.add_argument("--sigma", type=_real(0.0, 0.5, lo_open=True),
                   help="initial step, a fraction of each gene's range (default 0.03)")
    p.add_argument("--popsize", type=_count(2, 10_000),
                   help="candidates per iteration (default 12)")
    p.add_argument("--iterations", type=_count(1), help="default 100")
    p.add_argument("--seed", type=_seed, help="default 0")
    p.add_argument("--duration", type=_duration,
                   help=f"trial length, s, (0, {MAX_DURATION_S:g}], default 30")
    _add_run_options(p)
    _command(p, _plan_refine, _refine)


def _add_run_options(p) -> None:
    """The options of a run: its engine, output folder, resume and progress bar."""
    engine = p.add_mutually_exclusive_group()
    engine.add_argument("--workers", type=_workers, default=None,
                        help="local worker processes (default: one per core)")
    engine.add_argument("--dask-scheduler", metavar="ADDRESS",
                        help="evaluate on this Dask distributed scheduler instead")
    p.add_argument("--out", required=True, type=_output_dir, help="output folder")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--no-progress", action="store_true")


# The arguments of evolve and refine that are not fields of their typed config.
_RUN_ARGUMENTS = {"config", "workers", "dask_scheduler", "out", "resume", "no_progress",
                  "from_dir", "genome"}


def _load_typed(schema, args, *, others=_RUN_ARGUMENTS):
    """``schema``'s default, or the --config file's, with the flags given overriding it. A
    flag that reaches no field of ``schema`` (and is not one of the command's ``others``)
    is an error, not a silent no-op."""
    import dataclasses
    fields = {field.name for field in dataclasses.fields(schema)}
    dead = sorted(set(vars(args)) - fields - set(others)
                  - {"command", "func", "plan", "run", "analysis"})
    if dead:
        raise UsageError(f"--{dead[0].replace('_', '-')} reaches no field of "
                         f"{schema.__name__}")
    config = schema()
    if args.config:
        from .typed_config import load_typed_config
        try:
            config = load_typed_config(schema, args.config)
        except FileNotFoundError:
            raise UsageError(f"config file not found: {args.config}") from None
        except Exception as e:  # Drake's YAML reader raises several types
            raise UsageError(f"bad config file {args.config}: {e}") from None
    overrides = {field.name: getattr(args, field.name) for field in dataclasses.fields(schema)
                 if getattr(args, field.name, None) is not None}
    config = dataclasses.replace(config, **overrides)
    try:
        config.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    return config


def _evaluator(plan):
    from .evolve.evaluation import DaskEvaluator, LocalEvaluator
    if plan["dask_scheduler"]:
        try:
            return DaskEvaluator(plan["dask_scheduler"])
        except OSError as e:
            raise UsageError(f"cannot reach Dask scheduler {plan['dask_scheduler']}: {e}"
                             ) from None
    return LocalEvaluator(plan["workers"])


def _plan_refine(args) -> dict:
    from .evolve.refine import RefineConfig
    return dict(_run_plan(args), config=_load_typed(RefineConfig, args),
                genome=str(args.genome))


def _refine(plan) -> None:
    from .evolve.refine import Refinement
    config, start = plan["config"], resolve_genome(plan["genome"])
    _run(plan, lambda evaluator: Refinement(config, start=start, out_dir=plan["out"],
                                            evaluator=evaluator, start_path=plan["genome"],
                                            command=_command_line()),
         counted="iteration",
         of="" if config.best_fitness is None else f" of {config.best_fitness:g}")


# ----------------------------------------------------------------------- simulate
def _add_simulate(sub):
    p = sub.add_parser("simulate", help="walk one genome on one terrain",
                       description="Simulate one genome walking one terrain.")
    p.add_argument("genome", help="genome JSON file, or the name of a shipped genome "
                                  "(stage1, stage2, stage2_graded, monolithic, example, stage1_3d)")
    p.add_argument("--terrain", default="flat", help="flat, slope or compound")
    p.add_argument("--slope-deg", type=_slope,
                   help="--terrain slope: its angle, deg, uphill +, (-45, 45), default 5")
    p.add_argument("--segments", metavar="LEN:DEG,...",
                   help="--terrain compound: its stretches, length along the ground (m) and "
                        "angle (deg, uphill +) each, e.g. 4:0,40:5 (default: 6 m down 5 deg, "
                        "6 m flat, 12 m up 5 deg)")
    p.add_argument("--duration", type=_duration, default=30.0,
                   help=f"simulated time, s, (0, {MAX_DURATION_S:g}]")
    p.add_argument("--initial-speed", type=_speed, default=DEFAULT_INITIAL_SPEED,
                   help=f"initial speed along the ground, m/s, [0, {MAX_SPEED_MPS:g}] (the "
                        "evolution's: %(default)s)")
    p.add_argument("--fall-pitch-deg", type=_pitch_deg, default=0.0,
                   help="also a fall: the torso beyond this from the vertical, deg; "
                        "0 (default): the waist-height fall only")
    p.add_argument("--push-force", type=_real(-5000.0, 5000.0), default=0.0,
                   help="N, + forward, [-5000, 5000]")
    p.add_argument("--push-start", type=_time,
                   help="with --push-force: s, default 4.05 (the study's window)")
    p.add_argument("--push-end", type=_time, help="with --push-force: s, default 4.8")
    p.add_argument("--knockout", type=_real(1, 4, integer=True), nargs="+", default=[],
                   metavar="NM",
                   help="remove these neuromodulators (1-4)")
    p.add_argument("--base", help="planar or floating (default: the genome's own, its "
                   "numerics record's)")
    p.add_argument("--log", metavar="OUT.npz", type=_output_file,
                   help="write the logged signals here")
    p.add_argument("--meshcat-html", metavar="OUT.html", type=_output_file,
                   help="write a Meshcat replay here")
    p.add_argument("--gait", action="store_true",
                   help="also report gait metrics (steps, alternation, flight, slip)")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object (with the hip weights' modulation: the share "
                        "of the time after 5 s that a hip weight is off w_d, and their means)")
    _command(p, _plan_simulate, _simulate)


def resolve_genome(name_or_path: str):
    """A genome file path, or a shipped genome by name; returns the loaded GenomeFile."""
    from .model.genome import GenomeError, load_genome_named
    try:
        genome_file = load_genome_named(name_or_path)
        genome_file.numerics  # its numerics record is checked here, before any work
        return genome_file
    except GenomeError as e:
        raise UsageError(str(e)) from None


def parse_segments(text: str) -> list[tuple[float, float]]:
    """``LEN:DEG,LEN:DEG,...`` -> [(length m, angle deg), ...] (checked by ``Terrain``)."""
    from .model.terrain import Terrain
    try:
        segments = [tuple(float(v) for v in part.split(":")) for part in text.split(",")]
        if any(len(segment) != 2 for segment in segments):
            raise ValueError
    except ValueError:
        raise UsageError(f"--segments takes LEN:DEG,LEN:DEG,... (m and deg), got {text!r}"
                         ) from None
    try:
        Terrain(segments=segments)
    except ValueError as e:
        raise UsageError(f"--segments: {e}") from None
    return segments


def _plan_simulate(args) -> dict:
    from .model.biped import BASE_MOBILITIES
    from .model.terrain import TERRAIN_KINDS, TerrainConfig
    from .trial import PushConfig, TrialConfig
    if args.terrain not in TERRAIN_KINDS:
        raise UsageError(f"unknown terrain {args.terrain!r}; choose one of "
                         f"{', '.join(TERRAIN_KINDS)}")
    # A flag that would change nothing on the terrain or push chosen is refused.
    if args.slope_deg is not None and args.terrain != "slope":
        raise UsageError("--slope-deg needs --terrain slope")
    if args.segments is not None and args.terrain != "compound":
        raise UsageError("--segments needs --terrain compound")
    if args.push_force == 0.0 and (args.push_start, args.push_end) != (None, None):
        raise UsageError("--push-start and --push-end need --push-force")
    terrain = TerrainConfig(kind=args.terrain)
    if args.terrain == "slope":
        terrain.slope_deg = 5.0 if args.slope_deg is None else args.slope_deg
    if args.segments is not None:
        terrain.segments = parse_segments(args.segments)
    if args.base is not None and args.base not in BASE_MOBILITIES:
        raise UsageError(f"unknown base {args.base!r}; choose one of {', '.join(BASE_MOBILITIES)}")
    push = None
    if args.push_force != 0.0:
        window = PushConfig()
        push = PushConfig(force=args.push_force,
                          start=window.start if args.push_start is None else args.push_start,
                          end=window.end if args.push_end is None else args.push_end)
    trial = TrialConfig(duration=args.duration, push=push, knockout=list(args.knockout),
                        forward_velocity=args.initial_speed,
                        fall_pitch=math.radians(args.fall_pitch_deg))
    try:
        trial.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    return {"genome": str(args.genome), "terrain": terrain, "trial": trial, "base": args.base,
            "log": args.log, "meshcat_html": args.meshcat_html, "gait": args.gait,
            "json": args.json}


def _simulate(plan) -> None:
    from .builder import ControllerConfig, CpgBipedDiagram
    from .trial import TrialRunner
    genome_file = resolve_genome(plan["genome"])
    terrain, trial = plan["terrain"], plan["trial"]
    meshcat = None
    if plan["meshcat_html"]:
        from pydrake.geometry import Meshcat
        meshcat = Meshcat()
    built = CpgBipedDiagram(
        controller=genome_file.controller,
        terrain=terrain,
        numerics=(genome_file.numerics if plan["base"] is None
                  else genome_file.numerics.with_plant(base=plan["base"])),
        controller_config=ControllerConfig(
            log_period=0.01 if plan["log"] or plan["gait"] or plan["json"] else 0.0,
            fused=True),
        genome=genome_file.genome, meshcat=meshcat)
    runner = TrialRunner(built)
    if built.visualizer is not None:
        built.start_replay()
    result = runner.run(genome_file.genome, trial)
    outputs = []
    if plan["log"]:
        import numpy as np
        from .model.network import NEURON_NAMES
        np.savez_compressed(plan["log"], neuron_names=np.array(NEURON_NAMES), **result.logs)
        outputs.append(plan["log"])
    if built.visualizer is not None:
        Path(plan["meshcat_html"]).write_text(built.finish_replay(runner.context))
        outputs.append(plan["meshcat_html"])
    summary = result.summary()
    if result.logs:
        from .gait import hip_weight_modulation
        summary.update(hip_weight_modulation(result.logs, genome_file.genome))
    if plan["gait"]:
        from .gait import gait_metrics
        summary["gait"] = gait_metrics(result.logs, built)
    summary.update(genome=plan["genome"], controller=genome_file.controller,
                   terrain=terrain.kind, slope_deg=terrain.slope_deg
                   if terrain.kind == "slope" else None, knockout=list(trial.knockout),
                   outputs=outputs, initial_speed=trial.forward_velocity,
                   numerics=built.numerics.record())  # what it walked on
    if terrain.kind == "compound":
        summary["segments"] = [list(segment) for segment in terrain.segments]
    if plan["json"]:
        print(json.dumps(summary))
    else:
        status = (f"fell at {result.fall_time_s:.2f} s" if result.fell else
                  f"failed: {result.failure_reason}" if result.failed else "did not fall")
        print(f"{plan['genome']} on {terrain.kind}: {result.distance_m:.2f} m in "
              f"{result.sim_time_s:.1f} s, {status}; min waist height "
              f"{result.min_waist_height_ratio:.2f} of upright; {result.wall_time_s:.2f} s wall "
              f"({result.real_time_factor:.1f}x real time)")
        if plan["gait"]:
            g = summary["gait"]
            print(f"gait: {g['steps']} steps ({g.get('steps_left', 0)} left, "
                  f"{g.get('steps_right', 0)} right, {g.get('scuffs', 0)} scuffs), alternation "
                  f"{g.get('alternation', 0):.2f}, "
                  f"flight {g.get('flight_fraction', 0):.2f}, speed {g.get('speed_mps', 0):.2f} m/s")
        for path in outputs:
            print(f"wrote {path}")
    if result.failed:
        raise UsageError(f"simulation failed: {result.failure_reason}")


# --------------------------------------------------------------------------- demo
DEMO_TERRAINS = (("flat", 0.0), ("slope", 5.0), ("slope", -5.0), ("compound", 0.0))


def _add_demo(sub):
    p = sub.add_parser("demo", help="the main job: the shipped evolved controller on every "
                                    "terrain, with a replay, plots and the diagram",
                       description="Walk the shipped evolved genome on flat ground, +5 and -5 "
                                   "deg slopes and the compound course; write a summary, a "
                                   "Meshcat replay, a plot and the diagram.")
    _optional_genome(p, "demo", "stage2")
    p.add_argument("--duration", type=_duration, default=30.0, help="s per terrain")
    p.add_argument("--out", default="out/demo", type=_out_dir("summary.json, a replay, a "
                                                              "plot and the diagram"),
                   help="output folder (default out/demo)")
    _command(p, _plan_demo, _demo)


def _plan_demo(args) -> dict:
    return {"genome": str(args.genome), "duration": args.duration, "out": args.out}


def _demo(plan):
    from .builder import ControllerConfig, CpgBipedDiagram
    from .diagram_drawing import write_diagram
    from .gait import gait_metrics
    from .plots import plot_walk
    from .model.terrain import TerrainConfig
    from .trial import TrialConfig, TrialRunner
    from pydrake.geometry import Meshcat
    genome_file = resolve_genome(plan["genome"])
    out = Path(plan["out"])
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    meshcat = Meshcat()
    # The replay and the figure: of the compound course, or of flat ground for a genome
    # that stage 1 made (a flat-ground walker).
    shown = "flat" if str(genome_file.metadata.get("stage")) == "1" else "compound"
    for kind, slope in DEMO_TERRAINS:
        replay = kind == shown
        built = CpgBipedDiagram.from_genome_file(
            genome_file, terrain=TerrainConfig(kind=kind, slope_deg=slope),
            controller_config=ControllerConfig(log_period=0.01, fused=True),
            meshcat=meshcat if replay else None)
        if replay:
            built.start_replay()
        runner = TrialRunner(built)
        result = runner.run(genome_file.genome, TrialConfig(duration=plan["duration"]))
        label = kind if kind != "slope" else f"slope {slope:+g} deg"
        row = dict(terrain=label, **result.summary(), gait=gait_metrics(result.logs, built))
        rows.append(row)
        if replay:
            (out / f"{shown}_replay.html").write_text(built.finish_replay(runner.context))
            plot_walk(result.logs, built, out / f"{shown}_walk.png",
                      title=f"{plan['genome']} on "
                            + ("flat ground" if shown == "flat" else "the compound course"))
            write_diagram(built.diagram, out / "diagram.svg")
    summary = {"genome": plan["genome"], "controller": genome_file.controller,
               "genome_metadata": genome_file.metadata, "duration_s": plan["duration"],
               "trials": rows}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{'terrain':<16} {'distance m':>10} {'fell':>6} {'speed m/s':>9} {'steps':>6} "
          f"{'RTF':>6}")
    for row in rows:
        print(f"{row['terrain']:<16} {row['distance_m']:>10.2f} {str(row['fell']):>6} "
              f"{row['gait'].get('speed_mps', 0):>9.2f} {row['gait']['steps']:>6} "
              f"{row['real_time_factor']:>6.1f}")
    print(f"outputs in {out}/: summary.json, {shown}_replay.html (open in a browser), "
          f"{shown}_walk.png, diagram.svg")


# ------------------------------------------------------------------------ diagram
def _add_diagram(sub):
    p = sub.add_parser("diagram", help="draw the wired diagram",
                       description="Draw the Drake diagram (pydot + Graphviz).")
    p.add_argument("--out", default="out", type=_out_dir("diagram.svg (or .png, .dot)"),
                   help="output folder (default out): writes diagram.FORMAT there")
    p.add_argument("--format", choices=("svg", "png", "dot"), default="svg")
    p.add_argument("--controller", choices=("neuromodulated", "monolithic"),
                   default="neuromodulated")
    p.add_argument("--with-loggers", action="store_true", help="draw the loggers too")
    _command(p, _plan_diagram, _diagram)


def _plan_diagram(args) -> dict:
    return {"out": str(Path(args.out) / f"diagram.{args.format}"),
            "controller": args.controller, "with_loggers": args.with_loggers}


def _diagram(plan):
    from .builder import ControllerConfig, CpgBipedDiagram
    from .diagram_drawing import write_diagram
    built = CpgBipedDiagram(controller=plan["controller"], controller_config=ControllerConfig(
        log_period=0.01 if plan["with_loggers"] else 0.0))
    Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
    print(write_diagram(built.diagram, plan["out"]))


# ------------------------------------------------------------------- plot-history
def _add_plot_history(sub):
    p = sub.add_parser("plot-history", help="draw fitness over generations",
                       description="Draw fitness over generations from history.csv files "
                                   "(or run folders). Several runs of one label are drawn "
                                   "as their mean with a +-1 sd band.")
    p.add_argument("runs", nargs="+", metavar="[LABEL=]RUN",
                   help="history.csv or run folder; runs sharing a LABEL are averaged")
    p.add_argument("--column", choices=("best", "mean"), default="best")
    p.add_argument("--title", default="")
    p.add_argument("--out", default="out", type=_out_dir("history.png"),
                   help="output folder (default out): writes history.png there")
    _command(p, _plan_plot_history, _plot_history)


def _plan_plot_history(args) -> dict:
    return {"runs": list(args.runs), "column": args.column, "title": args.title,
            "out": str(Path(args.out) / "history.png")}


def _plot_history(plan):
    from .evolve.evolution import HISTORY_NAME, read_history
    from .plots import plot_histories
    groups = {}
    for spec in plan["runs"]:
        label, _, location = spec.rpartition("=")
        path = Path(location)
        if path.is_dir():
            path = path / HISTORY_NAME
        try:
            history = read_history(path)
        except FileNotFoundError:
            raise UsageError(f"history not found: {path}") from None
        except (ValueError, KeyError) as e:
            raise UsageError(f"malformed history {path}: {e}") from None
        if not history:
            raise UsageError(f"empty history: {path}")
        groups.setdefault(label or path.parent.name, []).append(history)
    Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
    plot_histories(groups, plan["out"], title=plan["title"], column=plan["column"])
    print(f"wrote {plan['out']}")


# -------------------------------------------------------------------------- bench
def _add_bench(sub):
    p = sub.add_parser("bench", help="measure where the time goes (see nmcpg_drake/bench.py)",
                       description="The project's benchmark: bare plant vs closed loop per "
                                   "plant step, a 30-s trial's real-time factor, the half-step "
                                   "trial, a generation's throughput with 1 and 2 workers, a "
                                   "per-system breakdown.")
    _optional_genome(p, "bench", "stage1")
    p.add_argument("--duration", type=_duration, default=30.0, help="trial length, s")
    p.add_argument("--generation-size", type=_count(4, 10_000), default=100)
    p.add_argument("--workers", type=_workers, nargs="+", default=[1, 2])
    p.add_argument("--repeats", type=_count(1, 100), default=3,
                   help="per-step timings repeated, the fastest kept (default 3)")
    p.add_argument("--out", type=_out_dir("results.json"),
                   help="also write the JSON to this folder's results.json")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    _command(p, _plan_bench, _bench)


def _plan_bench(args) -> dict:
    from .bench import BenchConfig
    return {"genome": str(args.genome), "json": args.json,
            "out": str(Path(args.out) / "results.json") if args.out else None,
            "config": BenchConfig(duration=args.duration, generation_size=args.generation_size,
                                  workers=tuple(args.workers), repeats=args.repeats)}


def _bench(plan):
    from .bench import run
    genome_file = resolve_genome(plan["genome"])
    quiet = plan["json"]
    result = run(config=plan["config"], genome=genome_file.genome,
                 controller=genome_file.controller,
                 progress=(lambda _: None) if quiet else _to_stderr)
    result["genome"] = plan["genome"]
    text = json.dumps(result, indent=2)
    if plan["out"]:
        from .model.genome import atomic_write_text
        Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(plan["out"], text + "\n")
    if quiet:
        print(text)
        return
    trial = result["trial"]
    print(f"chosen numerics     {result['chosen_numerics']} (reference "
          f"{result['reference_numerics']})")
    print(f"plant speed-up      x{result['plant_speedup_vs_reference']:.2f} against the "
          f"reference (closed loop x{result['trial_speedup_vs_reference']:.2f})")
    print(f"bare plant          {result['bare_plant_us_per_step']:8.1f} us/step "
          f"({result['bare_plant_real_time_factor']:.1f}x real time)")
    print(f"closed loop         {result['closed_loop_us_per_step']:8.1f} us/step "
          f"(x{result['closed_over_bare']:.2f})")
    print(f"  one system a part {result['closed_loop_parts_us_per_step']:8.1f} us/step "
          f"(x{result['closed_parts_over_bare']:.2f})")
    print(f"{plan['config'].duration:g}-s trial        {trial['wall_time_s']:8.2f} s wall, "
          f"{trial['real_time_factor']:.1f}x real time, {trial['distance_m']:.2f} m")
    half = result["half_step"]
    print(f"half time step      {half['distance_m']:8.2f} m "
          f"({100 * half['relative_difference']:.1f}% difference)")
    floating = result.get("floating_base")
    if floating is not None:
        print(f"3D trial (stage1_3d) {floating['floating']['us_per_plant_step']:7.1f} us/step, "
              f"{floating['floating']['real_time_factor']:.1f}x real time, x"
              f"{floating['floating_over_planar_us_per_step']:.2f} the planar trial's "
              f"{floating['planar']['us_per_plant_step']:.1f} us/step")
    for workers, row in result["generation"].items():
        print(f"generation, {workers} worker(s) {row['evaluations_per_s']:6.2f} evaluations/s")
    if "parallel_efficiency" in result:
        print(f"parallel efficiency {100 * result['parallel_efficiency']:8.1f} %")
    print(f"study's stage 1     {result['study_stage1_projection_h']:8.2f} h projected "
          f"({result['study_stage1_projection_workers']} workers, early-generation rate)")
    for name, fraction in result["breakdown"]["fraction"].items():
        print(f"  {name:<48} {100 * fraction:5.1f} %")
    for row in result["numerics_sweep"]:
        print(f"  {row['contact_approximation']:>8} {1000 * row['time_step_s']:.0f} ms: "
              f"{row['distance_m']:7.2f} m{' (fell)' if row['fell'] else ''}, "
              f"{row['real_time_factor']:5.1f}x real time")


# ------------------------------------------------------------------------ analyze
def _add_analyze(sub):
    p = sub.add_parser("analyze", help="analyses of an evolved gait",
                       description="Analyses of an evolved gait.")
    kinds = p.add_subparsers(dest="analysis", required=True, parser_class=_Parser)
    lc = kinds.add_parser("limit-cycle", help="Poincare return map, fixed point, Floquet "
                                              "multipliers",
                          description="Find the gait's periodic orbit (touchdown section) "
                                      "and its Floquet multipliers.")
    lc.add_argument("genome", help="genome file or shipped name")
    lc.add_argument("--terrain", dest="retired_terrain", action=_Retired,
                    message="--terrain is retired: the limit-cycle analysis is of flat "
                            "ground only (the one terrain with a cyclic forward position); "
                            "drop it")
    lc.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                    help="a LimitCycleConfig as YAML (the section and the solver); the "
                         "flags below override its fields")
    lc.add_argument("--foot", choices=("left", "right"), help="default left")
    lc.add_argument("--clearance", type=_real(0.0, 0.1),
                    help="m, the section: the foot's sole this high above the ground, "
                         "descending (just before touchdown), default 0.005")
    lc.add_argument("--settle-time", type=_duration, help="s walked first, default 20")
    lc.add_argument("--iterations", type=_count(0, 10_000), help="default 20")
    lc.add_argument("--secant-steps", type=_count(0, 10_000),
                    help="coarse secant (Broyden) steps first, default 12")
    lc.add_argument("--newton-steps", type=_count(0, 10_000),
                    help="then Newton steps, a fresh Jacobian each, default 8")
    lc.add_argument("--returns", type=_count(0, 100),
                    help="analyse the map of this many section crossings (a gait whose "
                         "pattern repeats every k strides); 0 (default): the walk's own, "
                         "found from its strides")
    lc.add_argument("--perturbation-returns", type=_count(0, 1_000),
                    help="strides each perturbation of the orbit is followed, default 10")
    lc.add_argument("--eps", type=_real(0.0, 0.1, lo_open=True),
                    help="difference step, relative to each coordinate's scale; checked at "
                         "a tenth of it (default 1e-5)")
    lc.add_argument("--figures", metavar="DIR", type=_output_dir, help="write the figures here")
    lc.add_argument("--json", action="store_true")
    _command(lc, _plan_limit_cycle, _analyze_limit_cycle)
    cv = kinds.add_parser("convergence", help="the walk at the plant step h, h/2, h/4, h/8",
                          description="Walk the genome at its plant step h and at h/2, h/4 "
                                      "and h/8, with each contact approximation that "
                                      "converges, on its own numerics and on the chosen "
                                      "ones; report each cell and whether the walk converges "
                                      "(the same outcome at h, h/2, h/4, distances within "
                                      "10 % of the h/4 one).")
    cv.add_argument("genome", help="genome file or shipped name")
    cv.add_argument("--slopes", default="0,5,-5",
                    help="comma-separated slopes, deg, uphill + (0: flat; default 0,5,-5)")
    cv.add_argument("--approximations", default="similar,sap",
                    help="comma-separated contact approximations (default similar,sap; the "
                         "genome's own is added on its own numerics)")
    cv.add_argument("--numerics", default="own,chosen",
                    help="own (the genome file's record), chosen (today's defaults), or both")
    cv.add_argument("--duration", type=_duration, default=30.0, help="s per trial")
    cv.add_argument("--figures", metavar="DIR", type=_out_dir("convergence.png"),
                    help="write the distance-against-step figure, convergence.png, here")
    cv.add_argument("--figure", dest="retired_figure", action=_Retired,
                    message="--figure is retired: give the folder, as limit-cycle does: "
                            "--figures DIR (writes DIR/convergence.png)")
    cv.add_argument("--json", action="store_true")
    _command(cv, _plan_convergence, _analyze_convergence)


def _plan_convergence(args) -> dict:
    from . import convergence
    from .experiments import parse_slopes
    try:
        config = convergence.ConvergenceConfig(
            slopes=parse_slopes(args.slopes),
            approximations=[a.strip() for a in args.approximations.split(",") if a.strip()],
            numerics=[n.strip() for n in args.numerics.split(",") if n.strip()],
            duration=args.duration)
        config.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    return {"genome": str(args.genome), "config": config, "json": args.json,
            "figure": str(Path(args.figures) / "convergence.png") if args.figures else None}


def _analyze_convergence(plan):
    from . import convergence
    genome_file = resolve_genome(plan["genome"])
    result = convergence.run(genome_file, config=plan["config"],
                             progress=_progress(plan["json"]))
    result["genome"] = plan["genome"]
    figure = plan["figure"]
    if figure:
        Path(figure).parent.mkdir(parents=True, exist_ok=True)
        convergence.plot(result, figure)
        result["figure"] = figure
    if plan["json"]:
        print(json.dumps(result))
        return
    print(convergence.table(result))
    if figure:
        print(f"wrote {figure}")


# --------------------------------------------------------------------- robustness
def _add_robustness(sub):
    p = sub.add_parser("robustness", help="the robustness suite: share of its cells walked",
                       description="Walk the genome through a fixed suite of conditions "
                                   "evolution never saw, in named families (start speeds, "
                                   "plant step, contact approximation, friction, masses, "
                                   "slopes -5..+5 deg, the compound course from five starts, "
                                   "pushes), on its own numerics; report each family's share "
                                   "walked, the overall share and the cells that fell.")
    p.add_argument("genome", help="genome file or shipped name")
    p.add_argument("--quick", action="store_true",
                   help="the first and last cell of each family only")
    p.add_argument("--workers", type=_workers, default=2, help="processes (default 2)")
    p.add_argument("--numerics", choices=("own", "chosen"), default="own",
                   help="own (default: the genome file's record) or chosen (today's defaults)")
    p.add_argument("--json", action="store_true")
    _command(p, _plan_robustness, _robustness)


def _plan_robustness(args) -> dict:
    from . import robustness
    return {"genome": str(args.genome), "json": args.json,
            "config": robustness.RobustnessConfig(quick=args.quick, workers=args.workers,
                                                  numerics=args.numerics)}


def _robustness(plan):
    from . import robustness
    genome_file = resolve_genome(plan["genome"])
    result = robustness.run(genome_file, config=plan["config"],
                            progress=_progress(plan["json"]))
    result["genome"] = plan["genome"]
    if plan["json"]:
        print(json.dumps(result, default=float))
        return
    print(robustness.table(result))
    for row in result["fell"]:
        status = (f"fell at {row['fall_time_s']:.1f} s" if row["fell"] else
                  "failed" if row["failed"] else f"{row['distance_m']:.2f} m only")
        print(f"  {row['family']}: {robustness.describe(row)}: {status}")


def _plan_limit_cycle(args) -> dict:
    from .stability.gait_cycle import LimitCycleConfig
    return {"genome": str(args.genome), "figures": args.figures, "json": args.json,
            "config": _load_typed(LimitCycleConfig, args,
                                  others={"genome", "figures", "json", "config"})}


def _analyze_limit_cycle(plan):
    from .stability.gait_cycle import analyze
    from .stability.limit_cycle import SectionNotReached
    config = plan["config"]
    genome_file = resolve_genome(plan["genome"])
    try:
        result = analyze(genome_file.genome, controller=genome_file.controller,
                         numerics=genome_file.numerics, config=config,
                         progress=_progress(plan["json"]))
    except (ValueError, SectionNotReached) as e:
        raise UsageError(str(e)) from None
    if plan["figures"]:
        from .builder import ControllerConfig, CpgBipedDiagram
        from .plots import plot_limit_cycle
        from .trial import TrialConfig, TrialRunner
        built = CpgBipedDiagram(controller=genome_file.controller,
                                numerics=genome_file.numerics,
                                controller_config=ControllerConfig(log_period=0.005, fused=True))
        logs = TrialRunner(built).run(genome_file.genome,
                                      TrialConfig(duration=config.settle_time)).logs
        result["figures"] = [str(p) for p in plot_limit_cycle(result, logs, built,
                                                              plan["figures"])]
    result["genome"] = plan["genome"]
    if plan["json"]:
        print(json.dumps(result))
        return
    print(f"period {result['period_s']:.3f} s ({result['returns']} stride(s)), step "
          f"{result['step_length_m']:.3f} m, speed {result['speed_mps']:.3f} m/s")
    print(f"fixed-point residual {result['fixed_point_residual']:.2e} (relative to the "
          f"state's scale); max |multiplier| {result['max_abs_multiplier']:.3g}")
    if not result["orbit_is_the_walk"]:
        print("the orbit found is not the walk (the robot fell or stopped while the map was "
              "iterated): not stable")
    elif not result["periodic_orbit_found"]:
        print("no periodic orbit: the residual is above 1e-3, so the multipliers are those "
              "of the return map's Jacobian near the walk, not Floquet multipliers")
    else:
        print("orbitally stable" if result["orbitally_stable"] else "not stable: a multiplier "
              "lies outside the unit circle")
        for row in result["perturbation_growth"]:
            print(f"a perturbation of {row['amplitude']:.0e} of the state's range: x "
                  f"{row['growth']:.3g} over {row['returns']} strides")


# ------------------------------------------------------------------------- report
def _add_report(sub):
    p = sub.add_parser("report", help="the study's experiments as one HTML page",
                       description="Run the study's experiments on the shipped genomes and "
                                   "write one self-contained HTML page.")
    p.add_argument("--out", default="out/report", type=_out_dir("index.html, report.json, "
                                                                "figures and replays"),
                   help="output folder (default out/report)")
    p.add_argument("retired_out_dir", nargs="?", default=argparse.SUPPRESS,
                   help=argparse.SUPPRESS)
    p.add_argument("--quick", action="store_true", help="short runs (for tests)")
    _command(p, _plan_report, _report)


def _plan_report(args) -> dict:
    if "retired_out_dir" in vars(args):
        raise UsageError(f"the output folder is --out now, as in every command: nmcpg report "
                         f"--out {args.retired_out_dir}")
    return {"out": args.out, "quick": args.quick}


def _report(plan):
    from .model.genome import GenomeError
    from .report import build
    try:
        index = build(plan["out"], quick=plan["quick"],
                      progress=_to_stderr)
    except (GenomeError, FileNotFoundError) as e:
        raise UsageError(str(e)) from None
    print(f"wrote {index}")


# --------------------------------------------------------------------------- main
def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="nmcpg", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_demo(sub)
    _add_simulate(sub)
    _add_diagram(sub)
    _add_evolve(sub)
    _add_refine(sub)
    _add_plot_history(sub)
    _add_bench(sub)
    _add_analyze(sub)
    _add_robustness(sub)
    _add_report(sub)
    return parser


def main(argv=None) -> int:
    from .parsing import join_negative_values
    parser = build_parser()
    args = parser.parse_args(join_negative_values(sys.argv[1:] if argv is None else argv))
    try:
        args.func(args)
    except UsageError as e:
        print(f"nmcpg {args.command}: error: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"nmcpg {args.command}: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
