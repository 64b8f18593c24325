"""``nmcpg refine``: CMA-ES refinement of an evolved genome (ours)."""

from __future__ import annotations

from ._common import (MAX_DURATION_S, _add_run_options, _command, _command_line,
                      _config_file, _count, _duration, _load_typed, _real, _run, _run_plan,
                      _seed, resolve_genome)


def _add_refine(sub):
    p = sub.add_parser("refine", help="refine an evolved genome with CMA-ES (ours)",
                       description="Refine a genome with CMA-ES on a fitness over "
                                   "scenarios (by default every level of flat ground and "
                                   "+-2, +-3.5, +-5 deg walked, each scoring time x distance "
                                   "credit, summed); writes DIR/history.csv, "
                                   "DIR/checkpoint.json, DIR/champion.json.")
    p.add_argument("genome", help="the start: a genome JSON file or a shipped genome's name")
    p.add_argument("--config", metavar="FILE.yaml", type=_config_file,
                   help="a RefineConfig as YAML (Drake's yaml_load_typed; its fitness, "
                        "scenarios, score and aggregate, is set there only; default: flat "
                        "ground and +-2, +-3.5, +-5 deg, each level's score summed); the "
                        "flags below override its fields")
    p.add_argument("--genes", choices=("all", "1", "2", "monolithic", "gait"),
                   help="the genes searched (default all: stage 1 and the controller's own; "
                        "gait: stage 1's but the gains the start's design turns on, those "
                        "held)")
    p.add_argument("--sigma", type=_real(0.0, 0.5, lo_open=True),
                   help="initial step, a fraction of each gene's range (default 0.03)")
    p.add_argument("--popsize", type=_count(2, 10_000),
                   help="candidates per iteration (default 12)")
    p.add_argument("--iterations", type=_count(1), help="default 100")
    p.add_argument("--seed", type=_seed, help="default 0")
    p.add_argument("--duration", type=_duration,
                   help=f"trial length, s, (0, {MAX_DURATION_S:g}], default 30")
    _add_run_options(p)
    _command(p, _plan_refine, _refine)


def _plan_refine(args) -> dict:
    from ..evolve.refine import RefineConfig
    return dict(_run_plan(args), config=_load_typed(RefineConfig, args),
                genome=str(args.genome))


def _refine(plan) -> None:
    from ..evolve.refine import Refinement
    config, start = plan["config"], resolve_genome(plan["genome"])
    _run(plan, lambda evaluator: Refinement(config, start=start, out_dir=plan["out"],
                                            evaluator=evaluator, start_path=plan["genome"],
                                            command=_command_line()),
         counted="iteration",
         of="" if config.best_fitness is None else f" of {config.best_fitness:g}")
