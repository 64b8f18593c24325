"""``nmcpg plot-history``: fitness over generations."""

from __future__ import annotations

from pathlib import Path

from ._common import UsageError, _command, _out_dir


def _add_plot_history(sub):
    p = sub.add_parser("plot-history", help="draw fitness over generations",
                       description="Draw fitness over generations from history.csv files "
                                   "(or run folders). Several runs of one label are drawn "
                                   "as their mean with a +-1 sd band.")
    p.add_argument("runs", nargs="+", metavar="[LABEL=]RUN",
                   help="history.csv or run folder; runs sharing a LABEL are averaged")
    p.add_argument("--out", default="out", type=_out_dir("history.png"),
                   help="output folder (default out): writes history.png there")
    _command(p, _plan_plot_history, _plot_history)


def _plan_plot_history(args) -> dict:
    return {"runs": list(args.runs),
            "out": str(Path(args.out) / "history.png")}


def _plot_history(plan):
    from ..plots import plot_histories, read_history_groups
    try:
        groups = read_history_groups(plan["runs"])
    except ValueError as e:
        raise UsageError(str(e)) from None
    Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
    plot_histories(groups, plan["out"])
    print(f"wrote {plan['out']}")
