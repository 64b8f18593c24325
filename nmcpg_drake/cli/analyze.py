"""``nmcpg analyze``: limit cycle, convergence and support of an evolved gait."""

from __future__ import annotations

import json
from pathlib import Path

from ._common import (UsageError, _command, _config_file, _count, _duration, _load_typed,
                      _out_dir, _output_dir, _Parser, _progress, _real, _Retired,
                      resolve_genome)


def _add_analyze(sub):
    p = sub.add_parser("analyze", help="analyses of an evolved gait",
                       description="Analyses of an evolved gait.")
    kinds = p.add_subparsers(dest="analysis", required=True, parser_class=_Parser)
    lc = kinds.add_parser("limit-cycle", help="Poincare return map, fixed point, Floquet "
                                              "multipliers",
                          description="Find the gait's periodic orbit (touchdown section) "
                                      "and its Floquet multipliers.")
    lc.add_argument("genome", help="genome file or shipped name")
    lc.add_argument("--terrain", dest="retired_terrain", action=_Retired,
                    message="--terrain is retired: the limit-cycle analysis is of flat "
                            "ground only (the one terrain with a cyclic forward position); "
                            "drop it")
    lc.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                    help="a LimitCycleConfig as YAML (the section and the solver); the "
                         "flags below override its fields")
    lc.add_argument("--foot", choices=("left", "right"), help="default left")
    lc.add_argument("--clearance", type=_real(0.0, 0.1),
                    help="m, the section: the foot's sole this high above the ground, "
                         "descending (just before touchdown), default 0.005")
    lc.add_argument("--settle-time", type=_duration, help="s walked first, default 20")
    lc.add_argument("--iterations", type=_count(0, 10_000), help="default 20")
    lc.add_argument("--secant-steps", type=_count(0, 10_000),
                    help="coarse secant (Broyden) steps first, default 12")
    lc.add_argument("--newton-steps", type=_count(0, 10_000),
                    help="then Newton steps, a fresh Jacobian each, default 8")
    lc.add_argument("--returns", type=_count(0, 100),
                    help="analyse the map of this many section crossings (a gait whose "
                         "pattern repeats every k strides); 0 (default): the walk's own, "
                         "found from its strides")
    lc.add_argument("--eps", type=_real(0.0, 0.1, lo_open=True),
                    help="difference step, relative to each coordinate's scale; checked at "
                         "a tenth of it (default 1e-5)")
    lc.add_argument("--figures", metavar="DIR", type=_output_dir, help="write the figures here")
    lc.add_argument("--json", action="store_true")
    _command(lc, _plan_limit_cycle, _analyze_limit_cycle)
    cv = kinds.add_parser("convergence", help="the walk at the plant step h, h/2, h/4, h/8",
                          description="Walk the genome at its plant step h and at h/2, h/4 "
                                      "and h/8, with each contact approximation that "
                                      "converges, on its own numerics and on the chosen "
                                      "ones; report each cell and whether the walk converges "
                                      "(the same outcome at h, h/2, h/4, distances within "
                                      "10 % of the h/4 one).")
    cv.add_argument("genome", help="genome file or shipped name")
    cv.add_argument("--slopes", default="0,5,-5",
                    help="comma-separated slopes, deg, uphill + (0: flat; default 0,5,-5)")
    cv.add_argument("--approximations", default="similar,sap",
                    help="comma-separated contact approximations (default similar,sap; the "
                         "genome's own is added on its own numerics)")
    cv.add_argument("--numerics", default="own,chosen",
                    help="own (the genome file's record), chosen (today's defaults), or both")
    cv.add_argument("--duration", type=_duration, default=30.0, help="s per trial")
    cv.add_argument("--figures", metavar="DIR", type=_out_dir("convergence.png"),
                    help="write the distance-against-step figure, convergence.png, here")
    cv.add_argument("--figure", dest="retired_figure", action=_Retired,
                    message="--figure is retired: give the folder, as limit-cycle does: "
                            "--figures DIR (writes DIR/convergence.png)")
    cv.add_argument("--json", action="store_true")
    _command(cv, _plan_convergence, _analyze_convergence)
    from ..model.biped import SOLE_LAYOUTS
    sp = kinds.add_parser("support", help="the push and slope the rigid robot stands",
                          description="What a foot allows: the push (N, at the waist, "
                                      "0.75 s) and the slope (deg) the robot stands held "
                                      "rigid on its feet (every joint at 0, no stepping), "
                                      "beside the static bounds of a rigid body tipping "
                                      "about its sole's edge.")
    sp.add_argument("genome", nargs="?",
                    help="genome file or shipped name: probe its feet on its numerics' "
                         "plant; default the chosen robot and plant")
    sp.add_argument("--sole-contacts", choices=sorted(SOLE_LAYOUTS),
                    help="probe this foot instead")
    sp.add_argument("--json", action="store_true")
    _command(sp, _plan_support, _analyze_support)


def _plan_support(args) -> dict:
    import dataclasses

    from ..model.biped import RobotConfig
    from ..model.numerics import PlantConfig
    genome_file = resolve_genome(args.genome) if args.genome is not None else None
    robot = genome_file.robot if genome_file else RobotConfig()
    plant = genome_file.numerics.plant if genome_file else PlantConfig()
    if args.sole_contacts is not None:
        robot = dataclasses.replace(robot, sole_contacts=args.sole_contacts)
    return {"robot": robot, "plant": plant, "json": args.json}


def _analyze_support(plan):
    from .. import support
    try:
        result = support.support_capacity(plan["robot"], plan["plant"])
    except ValueError as e:
        raise UsageError(str(e)) from None
    print(json.dumps(result) if plan["json"] else support.text(result))


def _plan_convergence(args) -> dict:
    from .. import convergence
    from ..experiments import parse_slopes
    try:
        config = convergence.ConvergenceConfig(
            slopes=parse_slopes(args.slopes),
            approximations=[a.strip() for a in args.approximations.split(",") if a.strip()],
            numerics=[n.strip() for n in args.numerics.split(",") if n.strip()],
            duration=args.duration)
        config.validate()
    except ValueError as e:
        raise UsageError(str(e)) from None
    return {"genome": str(args.genome), "config": config, "json": args.json,
            "figure": str(Path(args.figures) / "convergence.png") if args.figures else None}


def _analyze_convergence(plan):
    from .. import convergence
    genome_file = resolve_genome(plan["genome"])
    result = convergence.run(genome_file, config=plan["config"],
                             progress=_progress(plan["json"]))
    result["genome"] = plan["genome"]
    figure = plan["figure"]
    if figure:
        Path(figure).parent.mkdir(parents=True, exist_ok=True)
        convergence.plot(result, figure)
        result["figure"] = figure
    if plan["json"]:
        print(json.dumps(result))
        return
    print(convergence.table(result))
    if figure:
        print(f"wrote {figure}")


def _plan_limit_cycle(args) -> dict:
    from ..stability.gait_cycle import LimitCycleConfig
    return {"genome": str(args.genome), "figures": args.figures, "json": args.json,
            "config": _load_typed(LimitCycleConfig, args,
                                  others={"genome", "figures", "json", "config"})}


def _analyze_limit_cycle(plan):
    from ..stability.gait_cycle import analyze, text
    from ..stability.limit_cycle import SectionNotReached
    config = plan["config"]
    genome_file = resolve_genome(plan["genome"])
    try:
        result = analyze(genome_file.genome, controller=genome_file.controller,
                         robot=genome_file.robot, numerics=genome_file.numerics,
                         config=config,
                         progress=_progress(plan["json"]))
    except (ValueError, SectionNotReached) as e:
        raise UsageError(str(e)) from None
    if plan["figures"]:
        from ..plots import limit_cycle_figures
        result["figures"] = limit_cycle_figures(result, genome_file,
                                                settle_time=config.settle_time,
                                                out_dir=plan["figures"])
    result["genome"] = plan["genome"]
    print(json.dumps(result) if plan["json"] else text(result))
