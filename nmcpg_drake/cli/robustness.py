"""``nmcpg robustness``: the robustness suite."""

from __future__ import annotations

import json

from ._common import _command, _progress, _workers, resolve_genome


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
    from .. import robustness
    return {"genome": str(args.genome), "json": args.json,
            "config": robustness.RobustnessConfig(quick=args.quick, workers=args.workers,
                                                  numerics=args.numerics)}


def _robustness(plan):
    from .. import robustness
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
