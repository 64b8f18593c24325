"""``nmcpg diagram``: draw the wired diagram."""

from __future__ import annotations

from pathlib import Path

from ._common import _command, _out_dir


def _add_diagram(sub):
    p = sub.add_parser("diagram", help="draw the wired diagram",
                       description="Draw the Drake diagram (pydot + Graphviz).")
    p.add_argument("--out", default="out", type=_out_dir("diagram.svg (or .png, .dot)"),
                   help="output folder (default out): writes diagram.FORMAT there")
    p.add_argument("--format", choices=("svg", "png", "dot"), default="svg")
    p.add_argument("--controller", choices=("neuromodulated", "monolithic"),
                   default="neuromodulated")
    _command(p, _plan_diagram, _diagram)


def _plan_diagram(args) -> dict:
    return {"out": str(Path(args.out) / f"diagram.{args.format}"),
            "controller": args.controller}


def _diagram(plan):
    from ..builder import ControllerConfig, CpgBipedDiagram
    from ..diagram_drawing import write_diagram
    built = CpgBipedDiagram(controller=plan["controller"],
                            controller_config=ControllerConfig(log_period=0.0))
    Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
    print(write_diagram(built.diagram, plan["out"]))
