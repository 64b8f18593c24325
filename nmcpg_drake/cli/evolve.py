"""``nmcpg evolve``: the binary GA, stage 1, 2 or the monolithic baseline."""

from __future__ import annotations

from ._common import (MAX_DURATION_S, UsageError, _add_run_options, _command, _command_line,
                      _config_file, _count, _duration, _input_dir, _load_typed, _rate, _run,
                      _run_plan, _seed)


def _add_evolve(sub):
    p = sub.add_parser("evolve", help="evolve a genome (stage 1, 2 or the monolithic baseline)",
                       description="Evolve CPG genomes with the binary GA; writes "
                                   "DIR/history.csv, DIR/checkpoint.json, DIR/champion.json.")
    p.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                   help="an EvolutionConfig as YAML (Drake's yaml_load_typed; its fitness, "
                        "scenarios, score and aggregate, is set there only); the flags "
                        "below override its fields")
    p.add_argument("--stage", choices=("1", "2", "monolithic"))
    p.add_argument("--population", type=_count(4), help="default 100, >= 4")
    p.add_argument("--generations", type=_count(1), help="default 200")
    p.add_argument("--crossover-rate", type=_rate, help="per pair, [0, 1], default 0.2")
    p.add_argument("--mutation-rate", type=_rate, help="per gene, [0, 1], default 0.1")
    p.add_argument("--elite", type=_count(0), help="default 2")
    p.add_argument("--tournament", type=_count(1), help="default 3")
    p.add_argument("--seed", type=_seed, help="default 0")
    p.add_argument("--duration", type=_duration,
                   help=f"trial length, s, (0, {MAX_DURATION_S:g}], default 30")
    p.add_argument("--evolve-base", action="store_const", const=True,
                   help="stage 2 / monolithic: evolve the stage-1 genes too (our option; "
                        "the study evolves only the stage's own genes)")
    p.add_argument("--base-mutation-rate", type=_rate,
                   help="with --evolve-base: the stage-1 genes' own mutation rate, per gene "
                        "(default: --mutation-rate)")
    _add_run_options(p)
    p.add_argument("--from", dest="from_dir", type=_input_dir,
                   help="stage-1 run folder: its last population starts stage 2 and the "
                        "monolithic baseline (required), or another stage-1 run (optional)")
    _command(p, _plan_evolve, _evolve)


def _plan_evolve(args) -> dict:
    from ..evolve.evolution import EvolutionConfig
    if args.stage is None and not args.config:
        raise UsageError("give --stage (1, 2 or monolithic) or --config")
    return dict(_run_plan(args), config=_load_typed(EvolutionConfig, args),
                from_dir=args.from_dir)


def _evolve(plan) -> None:
    from ..evolve.evolution import Evolution
    _run(plan, lambda evaluator: Evolution(
        plan["config"], out_dir=plan["out"], evaluator=evaluator, from_dir=plan["from_dir"],
        command=_command_line()), counted="generation")
