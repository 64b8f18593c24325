"""``nmcpg bench``: where the time goes (``nmcpg_drake.bench``)."""

from __future__ import annotations

import json
from pathlib import Path

from ._common import (_command, _count, _duration, _optional_genome, _out_dir, _to_stderr,
                      _workers, resolve_genome)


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
    from ..bench import BenchConfig
    return {"genome": str(args.genome), "json": args.json,
            "out": str(Path(args.out) / "results.json") if args.out else None,
            "config": BenchConfig(duration=args.duration, generation_size=args.generation_size,
                                  workers=tuple(args.workers), repeats=args.repeats)}


def _bench(plan):
    from ..bench import run
    genome_file = resolve_genome(plan["genome"])
    quiet = plan["json"]
    result = run(config=plan["config"], genome=genome_file.genome,
                 controller=genome_file.controller,
                 progress=(lambda _: None) if quiet else _to_stderr)
    result["genome"] = plan["genome"]
    text = json.dumps(result, indent=2)
    if plan["out"]:
        from ..model.genome import atomic_write_text
        Path(plan["out"]).parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(plan["out"], text + "\n")
    if quiet:
        print(text)
        return
    from ..bench import text
    print(text(result, duration=plan["config"].duration))
