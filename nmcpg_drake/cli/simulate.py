"""``nmcpg simulate``: one genome walking one terrain."""

from __future__ import annotations

import json

from ._common import (DEFAULT_INITIAL_SPEED, MAX_DURATION_S, MAX_SPEED_MPS, UsageError,
                      _command, _duration, _output_file, _real, _slope, _speed,
                      _time, parse_segments, resolve_genome)


def _add_simulate(sub):
    p = sub.add_parser("simulate", help="walk one genome on one terrain",
                       description="Simulate one genome walking one terrain.")
    p.add_argument("genome", help="genome JSON file, or the name of a shipped genome "
                                  "(stage1, stage2, stage2_graded, monolithic, example, "
                                  "stage1_3d)")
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


def _plan_simulate(args) -> dict:
    from ..model.biped import BASE_MOBILITIES
    from ..model.terrain import TERRAIN_KINDS, TerrainConfig
    from ..trial import PushConfig, TrialConfig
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
                        forward_velocity=args.initial_speed)
    try:
        trial.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    return {"genome": str(args.genome), "terrain": terrain, "trial": trial, "base": args.base,
            "log": args.log, "meshcat_html": args.meshcat_html, "gait": args.gait,
            "json": args.json}


def _simulate(plan) -> None:
    from ..simulation import simulate, text
    result, summary = simulate(
        resolve_genome(plan["genome"]), name=plan["genome"], terrain=plan["terrain"],
        trial=plan["trial"], base=plan["base"], log=plan["log"],
        meshcat_html=plan["meshcat_html"], gait=plan["gait"], logged=plan["json"])
    print(json.dumps(summary) if plan["json"] else text(result, summary))
    if result.failed:
        raise UsageError(f"simulation failed: {result.failure_reason}")
