"""The ``nmcpg`` command: simulate, draw, evolve, plot, benchmark and analyse.

Every sub-command turns bad input into one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path


class UsageError(Exception):
    """Bad input: printed as one line, exit status 2."""


def _positive(value: str) -> float:
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {value!r}") from None
    if not number > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {value}")
    return number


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
    p.add_argument("--stage", choices=("1", "2", "monolithic"), required=True)
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--generations", type=int, default=200)
    p.add_argument("--crossover-rate", type=float, default=0.2)
    p.add_argument("--mutation-rate", type=float, default=0.1)
    p.add_argument("--elite", type=int, default=2)
    p.add_argument("--tournament", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--duration", type=_positive, default=30.0, help="trial length, s")
    engine = p.add_mutually_exclusive_group()
    engine.add_argument("--workers", type=int, default=None,
                        help="local worker processes (default: one per core)")
    engine.add_argument("--dask-scheduler", metavar="ADDRESS",
                        help="evaluate on this Dask distributed scheduler instead")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--from", dest="from_dir", help="stage-1 run folder (stages 2, monolithic)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_evolve)


def _evolve(args):
    from .evaluation import DaskEvaluator, LocalEvaluator
    from .evolution import Evolution, EvolutionConfig
    config = EvolutionConfig(stage=args.stage, population=args.population,
                             generations=args.generations, crossover_rate=args.crossover_rate,
                             mutation_rate=args.mutation_rate, elite=args.elite,
                             tournament=args.tournament, seed=args.seed, duration=args.duration)
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers must be >= 1, got {args.workers}")
    try:
        config.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    if args.dask_scheduler:
        try:
            evaluator = DaskEvaluator(args.dask_scheduler)
        except OSError as e:
            raise UsageError(f"cannot reach Dask scheduler {args.dask_scheduler}: {e}") from None
    else:
        evaluator = LocalEvaluator(args.workers)
    try:
        evolution = Evolution(config, out_dir=args.out, evaluator=evaluator,
                              from_dir=args.from_dir, command=_command_line())
        result = evolution.run(resume=args.resume, progress=not args.no_progress)
    except ValueError as e:
        raise UsageError(str(e)) from None
    finally:
        evaluator.close()
    print(f"best fitness {result['best']['fitness']:.4g} (generation "
          f"{result['best']['generation']}); wrote {Path(args.out) / 'champion.json'}, "
          f"{Path(args.out) / 'history.csv'}")


# --------------------------------------------------------------------------- main
def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="nmcpg", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _add_evolve(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        args.func(args)
    except UsageError as e:
        print(f"nmcpg {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"nmcpg {args.command}: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
