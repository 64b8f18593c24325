"""Fitness evaluation through one interface: a local process pool or a Dask cluster.

A task is a :class:`FitnessTask`: one genome, its controller, the trial length, the fitness
(:mod:`.fitness`) and the scenarios it walks; evaluating it returns ``(fitness, details)``.
Each worker process keeps one built diagram per (controller, terrain) and reuses it for every
trial, so a diagram is built once per worker. Every trial is deterministic, so the results do
not depend on the number of workers or on the engine. A trial whose simulation fails scores
0, with its reason in the details.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import multiprocessing
import os
import threading
import time

from .fitness import FitnessConfig, Scenario
from ..model.biped import RobotConfig
from ..model.genome import Genome
from ..model.numerics import Numerics
from ..model.terrain import TerrainConfig
from ..trial import TrialRunner

@dataclasses.dataclass(frozen=True, kw_only=True)
class FitnessTask:
    """One individual's evaluation (picklable: it travels to pool and Dask workers)."""

    genome: dict  # Genome.to_dict() of the individual
    controller: str  # "neuromodulated" or "monolithic"
    duration: float  # s, trial length, > 0
    fitness: FitnessConfig  # the score and aggregate (its scenarios are resolved below)
    scenarios: tuple  # the Scenarios walked, in order (FitnessConfig.generation_scenarios)
    robot: RobotConfig  # the robot walked (a run's, or a start genome's own)
    numerics: Numerics  # what the trials run on, plant and controller (a run's, or a start
    #                 genome's own): both named by the caller, never defaulted


_RUNNERS: dict = {}  # per process: (controller, terrain, robot, numerics) -> TrialRunner


def trial_runner(controller: str, terrain: TerrainConfig, robot: RobotConfig,
                 numerics: Numerics) -> TrialRunner:
    """This process's runner of unlogged trials (fused controller) of ``robot`` on
    ``terrain`` with ``numerics`` (the caller's: a genome file's own, a run's), built on
    first use and reused: fitness evaluation and the analysis sweeps run through it."""
    from ..builder import ControllerConfig, CpgBipedDiagram
    key = (controller, terrain.kind, terrain.slope_deg,
           tuple(tuple(segment) for segment in terrain.segments), terrain.friction,
           robot.key(), numerics.key())
    if key not in _RUNNERS:
        built = CpgBipedDiagram(controller=controller, terrain=terrain, robot=robot,
                                numerics=numerics,
                                controller_config=ControllerConfig(log_period=0.0, fused=True))
        _RUNNERS[key] = TrialRunner(built)
    return _RUNNERS[key]


def evaluate_task(task: FitnessTask) -> tuple[float, dict]:
    """(fitness, details) of one individual: its scenarios walked in order, each trial
    scored and the scores aggregated (:class:`.fitness.FitnessConfig`). A product or a
    minimum stops at the first score 0, which decides it. Details: ``trials`` (each
    trial's summary with its scenario's fields) and their ``scores``."""
    trials, scores = [], []
    for scenario in task.scenarios:
        trials.append(_walk(task, scenario))
        scores.append(task.fitness.trial_score(trials[-1], task.duration))
        if task.fitness.decided_early(scores[-1]):
            break
    scores = task.fitness.agreed(task.scenarios, trials, scores)
    return task.fitness.combine(scores), {"trials": trials, "scores": scores}


def _walk(task: FitnessTask, scenario: Scenario) -> dict:
    """The trial of the task's genome in ``scenario``: its summary, labelled with the
    terrain and the scenario's fields, or, where running it raised (one bad individual
    never stops a run), a failed trial with the reason."""
    terrain = scenario.terrain()
    label = dict(scenario.label(), terrain=(
        terrain.kind if scenario.segments else f"{terrain.kind} {terrain.slope_deg:+g}"))
    try:
        runner = trial_runner(task.controller, terrain, task.robot,
                              scenario.numerics(task.numerics))
        result = runner.run(Genome(**task.genome),
                            scenario.trial(task.duration, task.fitness.stall_window))
    except Exception as e:
        return dict(label, failed=True, failure_reason=f"{type(e).__name__}: {e}")
    return dict(result.summary(), **label)


def _exit_with_parent() -> None:
    """Pool-worker initializer: a worker whose parent has gone (a killed run) exits instead
    of finishing the trials already queued to it."""
    parent = os.getppid()

    def watch():
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, daemon=True).start()


class LocalEvaluator:
    """A process pool of ``workers`` processes (default: one per core)."""

    def __init__(self, workers: int | None = None, *, function=evaluate_task):
        self.workers = workers or os.cpu_count() or 1
        self.function = function  # module-level, picklable: (task) -> (fitness, details)
        self._pool = None

    def _make_pool(self):
        context = multiprocessing.get_context("spawn")
        return concurrent.futures.ProcessPoolExecutor(self.workers, mp_context=context,
                                                      initializer=_exit_with_parent)

    def map(self, tasks) -> list:
        tasks = list(tasks)
        results = [None] * len(tasks)
        pending = list(range(len(tasks)))
        for _attempt in range(3):
            if self._pool is None:
                self._pool = self._make_pool()
            futures = {self._pool.submit(self.function, tasks[i]): i for i in pending}
            lost = []
            for future in concurrent.futures.as_completed(futures):
                i = futures[future]
                try:
                    results[i] = future.result()
                except concurrent.futures.process.BrokenProcessPool:
                    lost.append(i)
            if not lost:
                return results
            # A worker died: its trials are rerun on a fresh pool.
            self._pool.shutdown(cancel_futures=True)
            self._pool = None
            pending = sorted(lost)
        for i in pending:
            results[i] = (0.0, {"trials": [], "failure_reason": "worker lost three times"})
        return results

    def close(self):
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


class DaskEvaluator:
    """Evaluation on a Dask distributed cluster (``scheduler`` address or a Client)."""

    def __init__(self, scheduler):
        from distributed import Client
        self._own = not isinstance(scheduler, Client)
        self.client = Client(scheduler) if self._own else scheduler

    def map(self, tasks) -> list:
        futures = self.client.map(evaluate_task, list(tasks), pure=False, retries=2)
        return self.client.gather(futures)

    def close(self):
        if self._own:
            self.client.close()


@dataclasses.dataclass
class SerialEvaluator:
    """In-process evaluation (tests, debugging)."""

    def map(self, tasks) -> list:
        return [evaluate_task(task) for task in tasks]

    def close(self):
        pass
