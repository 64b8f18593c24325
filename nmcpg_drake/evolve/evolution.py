"""A binary genetic algorithm for the CPG genome, in two stages (SPEC section 6).

Scheme (documented choices; the study gives only its rates):

* Chromosome: the bits of the stage's genes (``chromosome.encode``, Gray code). Stage 1 evolves
  the CPG circuit, from random bits or, given ``from_dir``, from another stage-1 run's last
  population (to go on under a changed fitness; any stage may be seeded so from a run of
  its own stage); stage 2 and the monolithic baseline start from stage 1's last
  population, carry each individual's stage-1 bits unchanged and evolve only their own
  genes (the NM genes, or signal / w_e / w_f). With ``evolve_base`` (our option, not the
  study's) they evolve the stage-1 genes too, so the gait itself can change with the
  slope fitness.
* Selection: the ``elite`` best individuals are copied unchanged; every other child comes
  from two parents each picked by a tournament of ``tournament`` individuals drawn at
  random (the fittest wins; ties go to the lower index).
* Crossover: with probability ``crossover_rate`` per pair of parents, two-point crossover on
  the evolved bits; otherwise the children copy their parents.
* Mutation: every evolved gene of every child, with probability ``mutation_rate``, has one
  of its bits (chosen at random) flipped; with ``evolve_base``, the stage-1 genes may have
  a rate of their own, ``base_mutation_rate`` (ours: an evolved gait can lose its levels to
  any one mutation of its stage-1 genes, while the few NM genes still want searching).
* One ``numpy.random.Generator`` seeded from ``seed`` drives all of it, so a seed fixes the
  result. Fitness is cached by chromosome within a run (trials are deterministic), or
  within a generation when the fitness draws its scenarios anew each generation.
* Fitness: a :class:`.fitness.FitnessConfig`, scenarios, score and aggregate (the study's
  by default). The champion is the fittest individual of the run, or, with validation
  scenarios, the best on them of every generation's elites.
* After every generation an atomically written JSON checkpoint holds the population, its
  fitness, the generator's state and the history; ``resume`` continues from it to exactly
  the result of an uninterrupted run (``generations`` may be raised on resume, to extend a
  finished run: the result equals a run started with the larger number).
"""


import dataclasses
import json
import time
from pathlib import Path

import numpy as np

from .evaluation import FitnessTask
from .fitness import FitnessConfig
from .run_folder import (CHAMPION_NAME, CHECKPOINT_NAME, HISTORY_COLUMNS,  # noqa: F401
                         HISTORY_NAME, _as_json, _bits_to_str, _git_commit,
                         _str_to_bits, config_record, open_checkpoint, progress_bar,
                         read_checkpoint, read_history, write_history)
from ..model.biped import RobotConfig
from ..model.numerics import Numerics
from ..model.chromosome import chromosome_length, decode, encode
from ..model.genome import (BITS_PER_GENE, DesignConfig, Genome, atomic_write_text,
                            load_genome, save_genome, stage_genes)

STAGES = ("1", "2", "monolithic")
HISTORY_FIELDS = ("generation", "best", "mean", "std", "wall_time_s", "evaluations")
# With validation scenarios, the best of the generation's elites on them (the champion's
# choice: the best over generations).
VALIDATION_FIELDS = ("validation",)


@dataclasses.dataclass(kw_only=True)
class EvolutionConfig:
    """One evolution run (typed config)."""

    stage: str = "1"  # one of STAGES
    population: int = 100  # individuals, >= 4
    generations: int = 200  # generations, >= 1
    crossover_rate: float = 0.2  # per pair of parents, [0, 1]
    mutation_rate: float = 0.1  # per evolved gene of a child, [0, 1]
    elite: int = 2  # best individuals copied unchanged, [0, population)
    tournament: int = 3  # tournament size, >= 1
    seed: int = 0
    bits: int = BITS_PER_GENE  # bits per gene
    duration: float = 30.0  # s, trial length
    evolve_base: bool = False  # stage 2 / monolithic: also evolve the stage-1 genes (ours;
    #                            the study evolves only the stage's own genes)
    base_mutation_rate: float = -1.0  # per stage-1 gene of a child with evolve_base, [0, 1];
    #                                   < 0: mutation_rate, as every other gene
    fitness: FitnessConfig = dataclasses.field(default_factory=FitnessConfig)  # its
    #                 scenarios, score and aggregate (fitness.py); the default is the
    #                 study's fitness of the stage
    robot: RobotConfig | None = None  # the robot walked (model.biped.RobotConfig; e.g.
    #                 {torso_axis: forward}, the study's torso); None: with the numerics,
    #                 the start's (numerics None), else the chosen robot (RobotConfig())
    numerics: Numerics | None = None  # what every trial runs on, plant and controller
    #                 (model.numerics); None: the start's, the ``from_dir`` run's
    #                 champion's record, or the chosen numerics (Numerics()) for a run
    #                 from random bits
    design: DesignConfig = dataclasses.field(default_factory=DesignConfig)  # the design
    #                 switches no stage evolves, held by every individual (genome.DesignConfig:
    #                 receptor_site_34, hip_feedback_frame, stance_feedback,
    #                 roll_feedback, pitch_feedback; the study's circuit by default).
    #                 stance_feedback 1 adds the stance gains to stage 1's genes;
    #                 roll_feedback 1 adds the sway gains; pitch_feedback 1 the ankles'
    #                 gain, 2 the speed's three as well

    def validate(self) -> None:
        if self.stage not in STAGES:
            raise ValueError(f"unknown stage {self.stage!r}; choose one of {', '.join(STAGES)}")
        if self.population < 4:
            raise ValueError(f"population must be >= 4, got {self.population}")
        if self.generations < 1:
            raise ValueError(f"generations must be >= 1, got {self.generations}")
        for name in ("crossover_rate", "mutation_rate"):
            if not 0 <= getattr(self, name) <= 1:
                raise ValueError(f"{name} must be in [0, 1], got {getattr(self, name)}")
        if not 0 <= self.elite < self.population:
            raise ValueError(f"elite must be in [0, population), got {self.elite}")
        if self.tournament < 1:
            raise ValueError(f"tournament must be >= 1, got {self.tournament}")
        if not self.duration > 0:
            raise ValueError(f"duration must be > 0 s, got {self.duration}")
        if self.evolve_base and self.stage == "1":
            raise ValueError("evolve_base applies to stage 2 and monolithic runs only")
        if self.base_mutation_rate >= 0:
            if self.base_mutation_rate > 1:
                raise ValueError(f"base_mutation_rate must be in [0, 1] (or < 0: "
                                 f"mutation_rate), got {self.base_mutation_rate}")
            if not self.evolve_base:
                raise ValueError("base_mutation_rate applies with evolve_base only")
        self.fitness.validate()
        self.design.validate()
        if self.robot is not None:
            self.robot.validate()
        if self.numerics is not None:
            self.numerics.validate()

    @property
    def stage_key(self):
        return 1 if self.stage == "1" else (2 if self.stage == "2" else "monolithic")

    @property
    def controller(self) -> str:
        return "monolithic" if self.stage == "monolithic" else "neuromodulated"


class Evolution:
    """Runs (or resumes) one evolution into an output folder."""

    def __init__(self, config: EvolutionConfig, *, out_dir, evaluator, from_dir=None,
                 command: str = ""):
        config.validate()
        self.config = config
        self.out_dir = Path(out_dir)
        self.evaluator = evaluator
        self.command = command
        self.base_names = () if config.stage == "1" else stage_genes(1, config.design)
        self.evolved_names = stage_genes(config.stage_key, config.design)
        self.names = self.base_names + self.evolved_names
        self.n_base = chromosome_length(self.base_names, config.bits)
        self.length = chromosome_length(self.names, config.bits)
        # The bits that crossover and mutation change: the stage's own genes, or all of
        # them with evolve_base. Bit ranges of each such gene (for mutation).
        self.mutable_start = 0 if config.evolve_base else self.n_base
        self.gene_slices = []  # (start, stop, mutation rate) of each mutable gene
        position = self.mutable_start
        for name in self.names if config.evolve_base else self.evolved_names:
            width = chromosome_length((name,), config.bits)
            rate = config.mutation_rate
            if name in self.base_names and config.base_mutation_rate >= 0:
                rate = config.base_mutation_rate
            self.gene_slices.append((position, position + width, rate))
            position += width
        self.from_dir = Path(from_dir) if from_dir is not None else None
        if config.stage != "1" and self.from_dir is None:
            raise ValueError(f"stage {config.stage} starts from a stage-1 run: give from_dir")
        self.robot, self.numerics, self.numerics_from = self._setup()
        # Fitness by chromosome: for the whole run, or, with a draw, for one generation
        # (its scenarios); the validation's for the whole run.
        self._cache: dict[bytes, tuple[float, dict]] = {}
        self._validation_cache: dict[bytes, tuple[float, dict]] = {}
        self._commits = [_git_commit()]  # the code a run started (and each resume) with
        self.scenarios = ()  # the scenarios of the generation being evaluated

    def _setup(self) -> tuple[RobotConfig, Numerics, str]:
        start = None
        if self.from_dir is not None and (self.from_dir / CHAMPION_NAME).exists():
            start = (load_genome(self.from_dir / CHAMPION_NAME), str(self.from_dir /
                                                                    CHAMPION_NAME))
        return run_setup(self.config.robot, self.config.numerics, self.out_dir, start)

    # ------------------------------------------------------------------ genomes
    def genome(self, bits) -> Genome:
        return decode(bits, self.names, base=Genome(**self.config.design.record()),
                      bits=self.config.bits)

    def _initial_population(self, rng) -> np.ndarray:
        n, cfg = self.config.population, self.config
        evolved = rng.integers(0, 2, size=(n, self.length - self.n_base), dtype=np.uint8)
        if cfg.stage == "1" and self.from_dir is None:
            return evolved
        checkpoint = read_checkpoint(self.from_dir)
        seed_stage = checkpoint["config"]["stage"]
        if seed_stage not in ("1", cfg.stage):
            raise ValueError(f"{self.from_dir} is neither a stage-1 run nor a stage-"
                             f"{cfg.stage} one")
        if checkpoint["config"]["bits"] != cfg.bits:
            raise ValueError(f"{self.from_dir} used a different number of bits per gene")
        base = np.array([_str_to_bits(b) for b in checkpoint["population"]])
        # The seed's genes (those of its stage and design: a run without a design choice
        # that this one makes lacks the genes it brings), read into this run's: a gene the
        # seed lacks takes this design's default (the stance gains' 0, which leaves the
        # seed's walk as it was).
        seed_design = checkpoint["config"].get("design") or {}
        seed_names = stage_genes(1, seed_design)
        names = self.base_names if seed_stage != cfg.stage else self.names
        if seed_stage == cfg.stage and cfg.stage != "1":
            seed_names += stage_genes(cfg.stage_key, seed_design)
        if (base.shape[1] == chromosome_length(seed_names, cfg.bits)
                and seed_names != names):
            design = Genome(**cfg.design.record())
            base = np.array([encode(decode(c, seed_names, base=design, bits=cfg.bits), names,
                                    cfg.bits) for c in base])
        expected = self.n_base if seed_stage != cfg.stage else self.length
        if base.shape[1] != expected:
            raise ValueError(f"{self.from_dir}'s chromosomes have {base.shape[1]} bits where "
                             f"this build's genome needs {expected} (genes were added since)")
        fitness = np.array(checkpoint["fitness"])
        # Its last population, best first, recycled if this population is larger.
        order = np.argsort(-fitness, kind="stable")
        base = base[np.resize(order, n)]
        if seed_stage == cfg.stage:  # a run of this stage seeded with another's population
            return base
        return np.concatenate([base, evolved], axis=1)

    # --------------------------------------------------------------- operators
    def _tournament(self, rng, fitness) -> int:
        picks = rng.integers(0, len(fitness), size=self.config.tournament)
        return int(min(picks, key=lambda i: (-fitness[i], i)))

    def _next_generation(self, rng, population, fitness) -> np.ndarray:
        """The next population: the elites, then children of tournament winners."""
        cfg = self.config
        order = np.argsort(-fitness, kind="stable")
        children = [population[i].copy() for i in order[:cfg.elite]]
        while len(children) < cfg.population:
            a_i = self._tournament(rng, fitness)
            b_i = self._tournament(rng, fitness)
            a, b = population[a_i].copy(), population[b_i].copy()
            if rng.random() < cfg.crossover_rate:
                lo, hi = sorted(rng.integers(self.mutable_start, self.length + 1, size=2))
                a[lo:hi], b[lo:hi] = b[lo:hi].copy(), a[lo:hi].copy()
            for child in (a, b):
                for start, stop, rate in self.gene_slices:
                    if rng.random() < rate:
                        child[rng.integers(start, stop)] ^= 1
                if len(children) < cfg.population:
                    children.append(child)
        return np.array(children, dtype=np.uint8)

    # -------------------------------------------------------------- evaluation
    def _task(self, ind, scenarios=None) -> FitnessTask:
        """The evaluation of ``ind`` on ``scenarios`` (default: this generation's)."""
        cfg = self.config
        return FitnessTask(
            genome=self.genome(ind).to_dict(), controller=cfg.controller,
            duration=cfg.duration, fitness=cfg.fitness,
            scenarios=self.scenarios if scenarios is None else tuple(scenarios),
            robot=self.robot, numerics=self.numerics)

    def _validation(self, population, fitness) -> tuple[float, int, dict]:
        """(value, index, details) of the best of this generation's elites (its
        ``elite`` fittest, at least one) on the validation scenarios."""
        cfg = self.config
        top = np.argsort(-fitness, kind="stable")[:max(1, cfg.elite)]
        values, details, _ = evaluate_cached(
            self.evaluator, self._validation_cache, [bytes(population[i]) for i in top],
            [population[i] for i in top],
            lambda ind: self._task(ind, cfg.fitness.validation))
        j = int(np.argmax(values))
        return float(values[j]), int(top[j]), details[j]

    def _evaluate(self, population) -> tuple[np.ndarray, list, int]:
        """(fitness, details, fresh simulations) of a population, every individual in
        full."""
        return evaluate_cached(self.evaluator, self._cache,
                               [bytes(ind) for ind in population], population, self._task)

    def begin_generation(self, generation: int) -> None:
        """Sets the scenarios ``generation`` walks; a draw's new ones void the cache."""
        cfg = self.config
        self.scenarios = cfg.fitness.generation_scenarios(cfg.stage_key, cfg.seed, generation)
        if cfg.fitness.draw.count:
            self._cache = {}

    # --------------------------------------------------------------------- run
    def run(self, *, resume: bool = False, progress: bool = True) -> dict:
        cfg = self.config
        state = open_checkpoint(self.out_dir, cfg, resume=resume, extend="generations")
        if state is not None:
            rng = np.random.default_rng()
            rng.bit_generator.state = state["rng_state"]
            population = np.array([_str_to_bits(b) for b in state["population"]])
            if population.shape[1] != self.length:
                raise ValueError(
                    f"--resume: {self.out_dir}'s chromosomes have {population.shape[1]} bits, "
                    f"this build's stage-{cfg.stage} genome {self.length} (genes were added "
                    f"since); resume it with the commit in its history")
            fitness = np.array(state["fitness"])
            history = state["history"]
            best = state["best"]
            generation = state["generation"]
            self._commits = state.get("commits", []) + self._commits
            # Fitness is deterministic: the last population's exact scores seed the cache
            # (in a run raced before racing was retired, an undecided value is an upper
            # bound, not a score: its tournaments were decided all the same), unless the
            # next generation draws other scenarios.
            exact = state.get("exact", [True] * len(fitness))
            for ind, value, is_exact in zip(population, fitness, exact):
                if is_exact and not cfg.fitness.draw.count:
                    self._cache.setdefault(bytes(ind), (float(value), {}))
        else:
            rng = np.random.default_rng(cfg.seed)
            population = self._initial_population(rng)
            history, best, generation = [], None, -1
        bar = progress_bar(progress, total=cfg.generations, initial=generation + 1,
                           unit="gen", desc=f"stage {cfg.stage}")
        try:
            while generation + 1 < cfg.generations:
                generation += 1
                if generation > 0:
                    population = self._next_generation(rng, population, fitness)
                start = time.perf_counter()
                self.begin_generation(generation)
                counts = {}
                fitness, details, evaluations = self._evaluate(population)
                exact = np.ones(len(population), dtype=bool)
                i = int(np.argmax(fitness))
                value, chosen = float(fitness[i]), details[i]
                if cfg.fitness.validation:
                    value, i, chosen = self._validation(population, fitness)
                    counts["validation"] = value
                wall = time.perf_counter() - start
                if best is None or value > best["fitness"]:
                    best = {"fitness": value, "generation": generation,
                            "bits": _bits_to_str(population[i]), "details": chosen}
                history.append({"generation": generation, "best": float(fitness.max()),
                                "mean": float(fitness.mean()), "std": float(fitness.std()),
                                "wall_time_s": round(wall, 3), "evaluations": evaluations,
                                **counts})
                self._write(generation, population, fitness, rng, history, best, exact)
                if bar is not None:
                    bar.set_postfix(best=f"{fitness.max():.3g}", mean=f"{fitness.mean():.3g}",
                                    evals_per_s=f"{evaluations / max(wall, 1e-9):.2f}")
                    bar.update(1)
        finally:
            if bar is not None:
                bar.close()
        return {"best": best, "history": history}

    def _write(self, generation, population, fitness, rng, history, best, exact) -> None:
        cfg = self.config
        state = {"config": config_record(self.config), "generation": generation,
                 "population": [_bits_to_str(ind) for ind in population],
                 "fitness": [float(f) for f in fitness],
                 "exact": [bool(e) for e in exact], "rng_state": rng.bit_generator.state,
                 "history": history, "best": best, "commits": self._commits,
                 "from_dir": str(self.from_dir) if self.from_dir else None}
        atomic_write_text(self.out_dir / CHECKPOINT_NAME, json.dumps(state))
        write_history(self.out_dir, history,
                      HISTORY_FIELDS + (VALIDATION_FIELDS if cfg.fitness.validation else ()))
        metadata = {"command": self.command, "stage": cfg.stage, "seed": cfg.seed,
                    "population": cfg.population, "generations": cfg.generations,
                    "generations_done": generation + 1, "crossover_rate": cfg.crossover_rate,
                    "mutation_rate": cfg.mutation_rate, "trial_duration_s": cfg.duration,
                    "fitness": best["fitness"], "found_in_generation": best["generation"],
                    "trials": best["details"].get("trials", []),
                    "scores": best["details"].get("scores", []),
                    "chosen_on": "validation" if cfg.fitness.validation else "fitness",
                    "commit": self._commits[0],
                    "resumed_at_commits": self._commits[1:], "config": config_record(cfg),
                    "from": str(self.from_dir) if self.from_dir else None,
                    "robot": self.robot.record(), "numerics": self.numerics.record(),
                    "numerics_from": self.numerics_from}
        save_genome(self.out_dir / CHAMPION_NAME, self.genome(_str_to_bits(best["bits"])),
                    controller=cfg.controller, metadata=metadata)


def evaluate_cached(evaluator, cache: dict, keys, items, task
                    ) -> tuple[np.ndarray, list, int]:
    """(fitness, details, fresh evaluations) of ``items``, each known by its key in
    ``keys``: only the keys not in ``cache`` are evaluated, each once, as ``task(item)``
    on ``evaluator``, and their results are added to ``cache`` (trials are deterministic)."""
    todo = {}
    for key, item in zip(keys, items):
        if key not in cache and key not in todo:
            todo[key] = task(item)
    for key, result in zip(todo, evaluator.map(list(todo.values()))):
        cache[key] = result
    results = [cache[key] for key in keys]
    return np.array([r[0] for r in results]), [r[1] for r in results], len(todo)


def run_setup(robot, numerics, out_dir, start) -> tuple[RobotConfig, Numerics, str]:
    """(robot, numerics, where the numerics came from) of a run (evolution or refinement)
    into ``out_dir``: the config's ``numerics`` where given (and its ``robot``, or the
    chosen robot); else, resuming, the run's own (its champion's records: what it was
    evaluated on so far); else the start's (``start``: a (GenomeFile, label) pair, or
    None), else the chosen ones (a run from random bits). A robot the config names is
    walked whatever the numerics' source."""
    if numerics is not None:
        return robot or RobotConfig(), numerics, "config"
    own = Path(out_dir) / CHAMPION_NAME
    if own.exists():
        recorded = load_genome(own)
        return (robot or recorded.robot, recorded.numerics,
                recorded.metadata.get("numerics_from", "the run's own record"))
    if start is not None:
        genome_file, label = start
        return robot or genome_file.robot, genome_file.numerics, f"start: {label}"
    return robot or RobotConfig(), Numerics(), "chosen"


