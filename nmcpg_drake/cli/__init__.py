"""The ``nmcpg`` command: simulate, draw, evolve, plot, benchmark and analyse.

One module per sub-command, each only parsing its arguments into a plan and calling the
library with it (``_common._command``); the work is the library's (``simulation``,
``demo``, ``evolve``, ``robustness``, ``support``, ...), which tests and tutorials call
directly. Every sub-command turns bad input into one line on stderr and exit status 2.
"""

from __future__ import annotations

import sys

from . import (analyze, bench, demo, diagram, evolve, plot_history, refine, report,
               robustness, simulate)
from ._common import (DEFAULT_INITIAL_SPEED, MAX_DURATION_S, MAX_SPEED_MPS,  # noqa: F401
                      UsageError, _command, _load_typed, _Parser, _Retired, resolve_genome)

# The sub-commands, in --help's order: each module's _add_<name> registers it.
_COMMANDS = ((demo, "_add_demo"), (simulate, "_add_simulate"), (diagram, "_add_diagram"),
             (evolve, "_add_evolve"), (refine, "_add_refine"),
             (plot_history, "_add_plot_history"), (bench, "_add_bench"),
             (analyze, "_add_analyze"), (robustness, "_add_robustness"),
             (report, "_add_report"))


def build_parser():
    parser = _Parser(prog="nmcpg", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for module, add in _COMMANDS:
        getattr(module, add)(sub)
    return parser


def main(argv=None) -> int:
    from ..parsing import join_negative_values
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
