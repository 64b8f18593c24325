"""``nmcpg demo``: the main job, the shipped evolved controller on every terrain."""

from __future__ import annotations

from ._common import _command, _duration, _optional_genome, _out_dir, resolve_genome

DEMO_TERRAINS = (("flat", 0.0), ("slope", 5.0), ("slope", -5.0), ("compound", 0.0))


def _add_demo(sub):
    p = sub.add_parser("demo", help="the main job: the shipped evolved controller on every "
                                    "terrain, with a replay, plots and the diagram",
                       description="Walk the shipped evolved genome on flat ground, +5 and -5 "
                                   "deg slopes and the compound course; write a summary, a "
                                   "Meshcat replay, a plot and the diagram.")
    _optional_genome(p, "demo", "stage1")
    p.add_argument("--duration", type=_duration, default=30.0, help="s per terrain")
    p.add_argument("--out", default="out/demo", type=_out_dir("summary.json, a replay, a "
                                                              "plot and the diagram"),
                   help="output folder (default out/demo)")
    _command(p, _plan_demo, _demo)


def _plan_demo(args) -> dict:
    return {"genome": str(args.genome), "duration": args.duration, "out": args.out}


def _demo(plan):
    from .. import demo
    summary = demo.run(resolve_genome(plan["genome"]), name=plan["genome"],
                       duration=plan["duration"], out=plan["out"])
    print(demo.table(summary))
