"""CMA-ES refinement of an evolved genome (ours, beyond the study).

The binary GA (:mod:`.evolution`) explores; it is poor at the last, fine steps. Its
mutation flips one bit of a gene, so a child differs from its parent by a jump anywhere from
one level to half of the gene's range, and an evolved gait loses its slope levels to almost
any one such jump (docs/research-log.md, "Evolution"). CMA-ES (Hansen's ``cma`` package)
searches the neighbourhood of a genome instead. It samples candidates from a normal
distribution about a mean and adapts that distribution's shape and size to the successful steps.

Scheme (documented choices):

* Search space: the chosen genes (``genes``), each scaled to [0, 1] over its range, with
  the range as CMA-ES's bounds. Every candidate is rounded to the nearest chromosome level
  (``bits`` per gene) before it is walked, so a refined genome is still a chromosome of the
  GA's. The other genes, and the discrete ``signal``, keep the start genome's values.
  ``feedback`` searches only the gains the start's design turns on (stance, sway: the
  genes that ``need`` a design choice), its evolved gait held: small
  signed gains that the GA's bit flips reach and undo in one jump.
* Start: the mean is the start genome; ``sigma`` is the initial step, as a fraction of
  each gene's range.
* Fitness: a fitness over scenarios (:class:`.fitness.FitnessConfig`, ``fitness``). The
  default walks flat ground and +-2, +-3.5, +-5 deg, each scoring (time walked /
  duration) x (0.5 + 0.5 x the distance as a fraction of 3 m), and sums the scores (a
  genome that passes every level scores 7). With "product" a genome that passes every
  scenario scores 1, and a loss on one is paid for only by a larger ratio of gain on
  another (CMA-ES ranks, so the product is the sum of the scores' logarithms). With a
  draw, every iteration's candidates walk that iteration's draw, and the iteration's
  best candidate walks the validation scenarios, on which the champion is chosen.
  CMA-ES minimises, so it is told the negated fitness.
* One seeded ``numpy.random.Generator`` draws CMA-ES's samples, so a seed fixes the
  result. Fitness is cached by rounded genome (trials are deterministic), for one
  iteration under a draw.
* After every iteration an atomically written JSON checkpoint holds the strategy's whole
  state (pickled, base64), its generator's state and the history. ``resume`` continues from
  it to exactly the result of an uninterrupted run. ``iterations`` may be raised on resume
  to extend a finished run.

Outputs in the run folder: ``checkpoint.json``, ``history.csv`` (per iteration: best, mean
and sd of the candidates' fitness, wall time, fresh evaluations, sigma) and
``champion.json`` (the best genome so far, with its trials and the command in its metadata).
"""


import base64
import dataclasses
import json
import math
import pickle
import time
from pathlib import Path

import numpy as np

from .evaluation import FitnessTask
from .fitness import FitnessConfig, Scenario
from ..model.biped import RobotConfig
from ..model.numerics import Numerics
from ..model.chromosome import quantize
from ..model.genome import (BITS_PER_GENE, INTEGER_GENES, Genome, GenomeFile,
                            atomic_write_text, gene_range, read_parameters, save_genome,
                            stage_genes)
from .evolution import (CHAMPION_NAME, CHECKPOINT_NAME, VALIDATION_FIELDS, _git_commit,
                        evaluate_cached, open_checkpoint, progress_bar, run_setup,
                        write_history)
from .run_folder import config_record

REFINE_FIELDS = ("generation", "best", "mean", "std", "wall_time_s", "evaluations", "sigma")
GENE_SETS = ("all", "1", "2", "monolithic", "gait")
DEFAULT_LEVELS = (0.0, 2.0, -2.0, 3.5, -3.5, 5.0, -5.0)  # deg, the default fitness's slopes


@dataclasses.dataclass(kw_only=True)
class RefineConfig:
    """A CMA-ES refinement (typed config, ``yaml_load_typed``)."""

    genes: str = "all"  # one of GENE_SETS: "all" = the stage-1 genes and the controller's
    #                     own (NM genes, or w_e / w_f); "1", "2" or "monolithic": that set;
    #                     "gait": the stage-1 genes but the feedback gains the start's
    #                     design turns on (stance, sway, load), those held
    sigma: float = 0.03  # 1, initial step as a fraction of each gene's range, (0, 0.5]
    popsize: int = 12  # candidates per iteration, >= 4
    iterations: int = 100  # CMA-ES iterations, >= 1
    seed: int = 0
    bits: int = BITS_PER_GENE  # bits per gene: candidates are rounded to its levels
    duration: float = 30.0  # s, trial length, > 0
    fitness: FitnessConfig = dataclasses.field(default_factory=lambda: FitnessConfig(
        scenarios=[Scenario(slope_deg=d) for d in DEFAULT_LEVELS], score="level",
        aggregate="sum", time_share=0.5))  # the scenarios, score and aggregate (fitness.py)
    robot: RobotConfig | None = None  # the robot walked (model.biped.RobotConfig); None:
    #                 with the numerics, the start genome's (numerics None), else the
    #                 chosen robot
    numerics: Numerics | None = None  # what every trial runs on (model.numerics); None:
    #                 the start genome's own (its file's record)

    @property
    def best_fitness(self) -> float | None:
        """The fitness of a genome that passes every scenario of an iteration (None for
        the unbounded distance score)."""
        fitness = self.fitness
        if not fitness.bounded:
            return None
        if fitness.aggregate == "sum":
            return float(len(fitness.generation_scenarios(2, 0, 0)))
        return 1.0

    def validate(self) -> None:
        if self.genes not in GENE_SETS:
            raise ValueError(f"genes must be one of {', '.join(GENE_SETS)}, got "
                             f"{self.genes!r}")
        if not (math.isfinite(self.sigma) and 0 < self.sigma <= 0.5):
            raise ValueError(f"sigma must be in (0, 0.5], got {self.sigma}")
        if self.popsize < 4:
            raise ValueError(f"popsize must be >= 4, got {self.popsize}")
        if self.iterations < 1:
            raise ValueError(f"iterations must be >= 1, got {self.iterations}")
        if not 2 <= self.bits <= 16:
            raise ValueError(f"bits must be in [2, 16], got {self.bits}")
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"duration must be > 0 s, got {self.duration}")
        self.fitness.validate()
        if self.robot is not None:
            self.robot.validate()
        if self.numerics is not None:
            self.numerics.validate()


def refined_genes(genes: str, controller: str, design=None) -> tuple[str, ...]:
    """Names of the genes a refinement searches (never the integer ones, ``signal`` and
    ``incline_source``), in the start genome's ``design`` (``genome.stage_genes``)."""
    own = "monolithic" if controller == "monolithic" else 2
    if genes == "gait":  # the gains a design choice turns on held
        return tuple(n for n in stage_genes(1, design) if n not in INTEGER_GENES
                     and Genome.__dataclass_fields__[n].metadata["needs"] is None)
    key = {"all": None, "1": 1, "2": 2, "monolithic": "monolithic"}[genes]
    names = (stage_genes(1, design) + stage_genes(own, design) if key is None
             else stage_genes(key, design))
    return tuple(n for n in names if n not in INTEGER_GENES)


class _Normal:
    """CMA-ES's ``randn`` option, drawn from a seeded Generator (picklable, so the
    strategy's pickle carries the generator's state)."""

    def __init__(self, seed: int):
        self.rng = np.random.default_rng(seed)

    def __call__(self, *shape):
        return self.rng.standard_normal(shape)


class Refinement:
    """Runs (or resumes) one CMA-ES refinement of ``start`` into an output folder."""

    def __init__(self, config: RefineConfig, *, start: GenomeFile, out_dir, evaluator,
                 start_path: str = "", command: str = ""):
        config.validate()
        self.config = config
        self.start = start
        self.out_dir = Path(out_dir)
        self.evaluator = evaluator
        self.start_path = str(start_path)
        self.command = command
        self.names = refined_genes(config.genes, start.controller, start.genome)
        self.robot, self.numerics, self.numerics_from = run_setup(
            config.robot, config.numerics, out_dir, (start, start_path or "the start genome"))
        self._ranges = np.array([gene_range(n) for n in self.names], dtype=float)
        self._cache: dict[tuple, tuple[float, dict]] = {}
        self._validation_cache: dict[tuple, tuple[float, dict]] = {}
        self.scenarios = ()  # the scenarios of the iteration being evaluated
        self._commits = [_git_commit()]

    # ------------------------------------------------------------------ genomes
    def to_unit(self, genome: Genome) -> np.ndarray:
        lo, hi = self._ranges.T
        values = np.array([getattr(genome, n) for n in self.names], dtype=float)
        return (values - lo) / (hi - lo)

    def genome(self, x) -> Genome:
        """The start genome with the searched genes at ``x`` (unit-scaled), rounded to the
        chromosome's levels."""
        lo, hi = self._ranges.T
        values = lo + np.clip(np.asarray(x, dtype=float), 0.0, 1.0) * (hi - lo)
        genome = self.start.genome.replace(**{n: float(v) for n, v in zip(self.names, values)})
        return quantize(genome, self.names, self.config.bits)

    def _key(self, genome: Genome) -> tuple:
        return tuple(getattr(genome, n) for n in self.names)

    # -------------------------------------------------------------- evaluation
    def _task(self, genome: Genome, scenarios=None) -> FitnessTask:
        """The evaluation of ``genome`` on ``scenarios`` (default: this iteration's)."""
        cfg = self.config
        return FitnessTask(genome=genome.to_dict(), controller=self.start.controller,
                           duration=cfg.duration, fitness=cfg.fitness,
                           scenarios=self.scenarios if scenarios is None else tuple(scenarios),
                           robot=self.robot, numerics=self.numerics)

    def begin_iteration(self, iteration: int) -> None:
        """Sets the scenarios ``iteration`` walks; a draw's new ones void the cache."""
        fitness = self.config.fitness
        self.scenarios = fitness.generation_scenarios(2, self.config.seed, iteration)
        if fitness.draw.count:
            self._cache = {}

    def _evaluate(self, genomes) -> tuple[np.ndarray, list, int]:
        return evaluate_cached(self.evaluator, self._cache, [self._key(g) for g in genomes],
                               genomes, self._task)

    def _validation(self, genome: Genome) -> tuple[float, dict]:
        """(value, details) of ``genome`` on the validation scenarios."""
        values, details, _ = evaluate_cached(
            self.evaluator, self._validation_cache, [self._key(genome)], [genome],
            lambda g: self._task(g, self.config.fitness.validation))
        return float(values[0]), details[0]

    def _strategy(self):
        import cma
        cfg = self.config
        start = self.to_unit(quantize(self.start.genome, self.names, cfg.bits))
        options = {"bounds": [0.0, 1.0], "popsize": cfg.popsize, "randn": _Normal(cfg.seed),
                   "seed": np.nan, "verbose": -9, "verb_log": 0, "verb_disp": 0,
                   "verb_filenameprefix": str(self.out_dir / ".cma-"),
                   "CMA_mirrors": 0, "tolfun": 0, "tolx": 0, "tolflatfitness": math.inf,
                   "tolfunhist": 0, "tolstagnation": math.inf, "maxiter": math.inf}
        return cma.CMAEvolutionStrategy(np.clip(start, 0.0, 1.0), cfg.sigma, options)

    # --------------------------------------------------------------------- run
    def run(self, *, resume: bool = False, progress: bool = True) -> dict:
        cfg = self.config
        state = open_checkpoint(self.out_dir, cfg, resume=resume, extend="iterations")
        if state is not None:
            if "strategy" not in state:
                raise ValueError(f"--resume: {self.out_dir} holds no refinement")
            if read_parameters(state["start"]) != self.start.genome.to_dict():
                raise ValueError(f"--resume: {self.out_dir} refines another start genome")
            es = pickle.loads(base64.b64decode(state["strategy"]))
            if es.N != len(self.names):
                raise ValueError(f"--resume: {self.out_dir} searched {es.N} genes, this build "
                                 f"{len(self.names)} (genes were added since); resume it "
                                 f"with the commit in its history")
            history, best, iteration = state["history"], state["best"], state["iteration"]
            if best is not None:  # read as a file's genes: one retired since dropped
                best = {**best, "genome": read_parameters(best["genome"])}
            self._commits = state.get("commits", []) + self._commits
        else:
            es = self._strategy()
            history, best, iteration = [], None, -1
        bar = progress_bar(progress, total=cfg.iterations, initial=iteration + 1, unit="it",
                           desc="refine")
        try:
            while iteration + 1 < cfg.iterations:
                iteration += 1
                start = time.perf_counter()
                candidates = es.ask()
                genomes = [self.genome(x) for x in candidates]
                self.begin_iteration(iteration)
                fitness, details, evaluations = self._evaluate(genomes)
                es.tell(candidates, [-f for f in fitness])
                i = int(np.argmax(fitness))
                value, chosen, extra = float(fitness[i]), details[i], {}
                if cfg.fitness.validation:
                    value, chosen = self._validation(genomes[i])
                    extra["validation"] = value
                wall = time.perf_counter() - start
                if best is None or value > best["fitness"]:
                    best = {"fitness": value, "generation": iteration,
                            "genome": genomes[i].to_dict(), "details": chosen}
                history.append({"generation": iteration, "best": float(fitness.max()),
                                "mean": float(fitness.mean()), "std": float(fitness.std()),
                                "wall_time_s": round(wall, 3), "evaluations": evaluations,
                                "sigma": float(es.sigma), **extra})
                self._write(iteration, es, history, best)
                if bar is not None:
                    bar.set_postfix(best=f"{best['fitness']:.3g}",
                                    mean=f"{fitness.mean():.3g}", sigma=f"{es.sigma:.3g}")
                    bar.update(1)
        finally:
            if bar is not None:
                bar.close()
        return {"best": best, "history": history}

    def _write(self, iteration, es, history, best) -> None:
        cfg = self.config
        state = {"config": config_record(cfg), "iteration": iteration,
                 "start": self.start.genome.to_dict(), "start_path": self.start_path,
                 "strategy": base64.b64encode(pickle.dumps(es)).decode("ascii"),
                 "history": history, "best": best, "commits": self._commits}
        atomic_write_text(self.out_dir / CHECKPOINT_NAME, json.dumps(state))
        write_history(self.out_dir, history, REFINE_FIELDS
                      + (VALIDATION_FIELDS if cfg.fitness.validation else ()))
        metadata = {"command": self.command, "method": "CMA-ES refinement (nmcpg refine)",
                    "from": self.start_path, "seed": cfg.seed, "popsize": cfg.popsize,
                    "iterations": cfg.iterations, "iterations_done": iteration + 1,
                    "trial_duration_s": cfg.duration, "fitness": best["fitness"],
                    "found_in_generation": best["generation"],
                    "trials": best["details"].get("trials", []),
                    "scores": best["details"].get("scores", []),
                    "chosen_on": "validation" if cfg.fitness.validation else "fitness",
                    "commit": self._commits[0], "resumed_at_commits": self._commits[1:],
                    "config": config_record(cfg),
                    "robot": self.robot.record(), "numerics": self.numerics.record(),
                    "numerics_from": self.numerics_from}
        save_genome(self.out_dir / CHAMPION_NAME, Genome(**best["genome"]),
                    controller=self.start.controller, metadata=metadata)
