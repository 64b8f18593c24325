"""``nmcpg report``: the study's experiments as one HTML page."""

from __future__ import annotations

import argparse

from ._common import UsageError, _command, _input_dir, _out_dir, _to_stderr


def _add_report(sub):
    p = sub.add_parser("report", help="the study's experiments as one HTML page",
                       description="Run the study's experiments on the shipped genomes and "
                                   "write one self-contained HTML page.")
    p.add_argument("--out", default="out/report", type=_out_dir("index.html, report.json, "
                                                                "figures and replays"),
                   help="output folder (default out/report)")
    p.add_argument("retired_out_dir", nargs="?", default=argparse.SUPPRESS,
                   help=argparse.SUPPRESS)
    p.add_argument("--comparison", metavar="DIR", type=_input_dir,
                   help="the neuromodulated-vs-monolithic runs to compare "
                        "(DIR/{neuromodulated,monolithic}_*/history.csv, as the README's "
                        "command names them); without it the section says so")
    p.add_argument("--quick", action="store_true", help="short runs (for tests)")
    _command(p, _plan_report, _report)


def _plan_report(args) -> dict:
    if "retired_out_dir" in vars(args):
        raise UsageError(f"the output folder is --out now, as in every command: nmcpg report "
                         f"--out {args.retired_out_dir}")
    return {"out": args.out, "quick": args.quick, "comparison": args.comparison}


def _report(plan):
    from ..model.genome import GenomeError
    from ..report import build
    try:
        index = build(plan["out"], comparison=plan["comparison"], quick=plan["quick"],
                      progress=_to_stderr)
    except (GenomeError, FileNotFoundError) as e:
        raise UsageError(str(e)) from None
    print(f"wrote {index}")
