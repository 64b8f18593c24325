"""What every ``nmcpg`` sub-command shares: argument types that refuse bad input in one
line, the plan-then-run registration, genome and config loading, and the run options.
"""

from __future__ import annotations

import argparse
import math
import os
import shlex
import sys
import tempfile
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
    # Permissions can pass (root passes them all) where the file system still refuses
    # (/proc, a read-only mount): write a scratch file where the folder will be made, now,
    # before any work, and leave nothing behind.
    try:
        with tempfile.NamedTemporaryFile(dir=ancestor):
            pass
    except OSError as e:
        raise argparse.ArgumentTypeError(f"cannot write in {ancestor}: {e.strerror}") from None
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
        from ..typed_config import load_typed_config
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
    from ..evolve.evaluation import DaskEvaluator, LocalEvaluator
    if plan["dask_scheduler"]:
        try:
            return DaskEvaluator(plan["dask_scheduler"])
        except OSError as e:
            raise UsageError(f"cannot reach Dask scheduler {plan['dask_scheduler']}: {e}"
                             ) from None
    return LocalEvaluator(plan["workers"])




def resolve_genome(name_or_path: str):
    """A genome file path, or a shipped genome by name; returns the loaded GenomeFile."""
    from ..model.genome import GenomeError, load_genome_named
    try:
        genome_file = load_genome_named(name_or_path)
        genome_file.numerics  # its numerics record is checked here, before any work
        return genome_file
    except GenomeError as e:
        raise UsageError(str(e)) from None


def parse_segments(text: str) -> list[tuple[float, float]]:
    """``LEN:DEG,LEN:DEG,...`` -> [(length m, angle deg), ...] (checked by ``Terrain``)."""
    from ..model.terrain import Terrain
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


