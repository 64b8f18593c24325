"""Fitness evaluation through one interface: a local process pool or a Dask cluster.

A task is a :class:`FitnessTask`: one genome, its controller and stage, the trial length and
the fitness options; evaluating it runs the stage's trials and returns ``(fitness, details)``.
Each worker process keeps one built diagram per (controller, terrain) and reuses it for every
trial, so a diagram is built once per worker. Every trial is deterministic, so the results do
not depend on the number of workers or on the engine. A trial whose simulation fails scores
0, with its reason in the details.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import math
import multiprocessing
import os
import threading
import time

import numpy as np

from ..model.genome import Genome
from ..model.terrain import TerrainConfig
from ..trial import TrialConfig, TrialRunner

# Terrains of each stage's fitness: f1 = D_flat, f2 = D_up x D_down (SPEC section 6).
STAGE_TERRAINS = {
    1: (TerrainConfig(kind="flat"),),
    2: (TerrainConfig(kind="slope", slope_deg=5.0), TerrainConfig(kind="slope", slope_deg=-5.0)),
}
STAGE_TERRAINS["monolithic"] = STAGE_TERRAINS[2]
STAGE_SLOPE_DEG = 5.0  # deg, the study's slopes


def stage_terrains(stage) -> tuple:
    """The terrains of a stage's fitness: stage 1 on flat ground; stages 2 and monolithic
    on +-5 deg (another set of terrains is the level fitness's, ``levels``)."""
    return STAGE_TERRAINS[stage]


def graded_terrains(slope_deg: float, step_deg: float) -> tuple:
    """The levels of the graded fitness: flat ground, then +-step, +-2 step, ... up to
    +-slope_deg (always included), each uphill before downhill."""
    if not 0 < step_deg <= slope_deg:
        raise ValueError(f"graded step must be in (0, {slope_deg}] deg, got {step_deg}")
    magnitudes = list(np.arange(1, int(slope_deg / step_deg + 1e-9) + 1) * step_deg)
    if slope_deg - magnitudes[-1] > 1e-9:
        magnitudes.append(slope_deg)
    levels = [TerrainConfig(kind="flat")]
    for m in magnitudes:
        levels += [TerrainConfig(kind="slope", slope_deg=float(m)),
                   TerrainConfig(kind="slope", slope_deg=-float(m))]
    return tuple(levels)


def level_terrains(levels) -> tuple:
    """The terrains of the level-sum fitness: 0 deg is flat ground, any other angle a slope
    (deg, uphill +)."""
    return tuple(TerrainConfig(kind="flat") if float(deg) == 0.0
                 else TerrainConfig(kind="slope", slope_deg=float(deg)) for deg in levels)


def trial_score(distance_m: float, time_s: float, duration: float, pass_distance: float,
                time_share: float = 0.0) -> float:
    """A graded trial's credit in [0, 1]: (time walked / duration) x (time_share + (1 -
    time_share) x the distance as a fraction of ``pass_distance``), the fractions clipped
    to [0, 1]; 1 only for a trial that lasted and went far enough. time_share in [0, 1) is
    the part of the credit that lasting alone earns (0: time x distance)."""
    time_part = min(1.0, max(0.0, time_s / duration))
    distance_part = min(1.0, max(0.0, distance_m / pass_distance))
    return time_part * (time_share + (1.0 - time_share) * distance_part)


def level_passed(trial: dict, pass_distance: float) -> bool:
    """A graded level is passed by a trial that neither failed nor fell and went at least
    ``pass_distance`` (m)."""
    return (not trial.get("failed") and not trial["fell"]
            and trial["distance_m"] >= pass_distance)


def graded_fitness(trials, *, duration: float, pass_distance: float,
                   time_share: float = 0.0) -> float:
    """The graded fitness of trials walked level by level (``graded_terrains`` order),
    each a dict with distance_m, sim_time_s, fell and failed: the number of levels passed
    before the first failure (a pass: no fall, no failure, distance >= pass_distance),
    plus that failure's ``trial_score`` (with ``time_share``). With every given level passed it adds
    1 - pass_distance / (the shortest distance), in [0, 1): how far the weakest walk went.
    """
    passed = 0
    for trial in trials:
        if trial.get("failed"):
            return float(passed)
        if not level_passed(trial, pass_distance):
            return passed + trial_score(trial["distance_m"], trial["sim_time_s"], duration,
                                        pass_distance, time_share)
        passed += 1
    return passed + 1.0 - pass_distance / min(t["distance_m"] for t in trials)


@dataclasses.dataclass(frozen=True, kw_only=True)
class FitnessTask:
    """One individual's evaluation (picklable: it travels to pool and Dask workers)."""

    genome: dict  # Genome.to_dict() of the individual
    controller: str  # "neuromodulated" or "monolithic"
    stage: object  # 1, 2 or "monolithic" (its terrains: stage_terrains)
    duration: float  # s, trial length, > 0
    fall_pitch: float = 0.0  # rad, torso beyond this from the vertical is a fall; 0: off
    recurrence_scale: float = 0.0  # 1, >= 0; 0: off (the study's fitness)
    graded_step_deg: float = 0.0  # deg, > 0: the graded fitness over graded_terrains
    #                               (5 deg, this); 0: off (the product of distances)
    pass_distance: float = 3.0  # m, > 0: a graded level's pass distance
    graded_time_share: float = 0.0  # 1, [0, 1): the part of a failed level's credit that
    #                                 lasting alone earns (trial_score's time_share)
    start_speeds: tuple = ()  # m/s, the initial speeds each terrain is walked from, the
    #                           fitness their mean; (): TrialConfig's one default speed
    start_step_angles: tuple = ()  # rad, each in (0, 0.5]: the initial hip splits each
    #                 speed is walked from too (every pair a start); (): TrialConfig's one
    levels: tuple = ()  # deg, each in [-30, 30], 0 flat ground: the level-sum fitness (ours),
    #                     the sum of every level's trial_score, all walked; (): off
    level_combine: str = "sum"  # "sum" or "product" of the levels' trial_scores
    torso_axis: str = "lateral"  # the plant's torso joint axis (biped.TORSO_AXES)
    only: tuple = ()  # level fitness only: walk just these scenarios, (start index,
    #                   level index) pairs, and return their trials (racing.py); (): all

    @property
    def starts(self) -> tuple:
        """The starts, (speed m/s, hip split rad) pairs: each step angle with each speed
        (the one default of either where none are given)."""
        default = TrialConfig()
        speeds = self.start_speeds or (default.forward_velocity,)
        angles = self.start_step_angles or (default.step_angle,)
        return tuple((float(v), float(a)) for a in angles for v in speeds)

    @property
    def scenarios(self) -> tuple:
        """Every (start index, terrain index) pair the fitness walks, in canonical order."""
        return tuple((s, k) for s in range(len(self.starts))
                     for k in range(len(self.terrains)))

    @property
    def terrains(self) -> tuple:
        if self.levels:
            return level_terrains(self.levels)
        if self.graded_step_deg > 0:
            return graded_terrains(STAGE_SLOPE_DEG, self.graded_step_deg)
        return stage_terrains(self.stage)


LEVEL_COMBINES = {"sum": sum, "product": math.prod}  # FitnessTask.level_combine

_RUNNERS: dict = {}  # per process: (controller, terrain key) -> TrialRunner


def trial_runner(controller: str, terrain: TerrainConfig, plant=None) -> TrialRunner:
    """This process's runner of unlogged trials (fused controller) on ``terrain`` with the
    ``plant`` numerics (a ``PlantConfig``; default: the current defaults, what evolution
    runs on), built on first use and reused: fitness evaluation and the analysis sweeps
    run through it."""
    from ..builder import ControllerConfig, CpgBipedDiagram
    from ..model.biped import PlantConfig
    plant = plant or PlantConfig()
    key = (controller, terrain.kind, terrain.slope_deg,
           tuple(tuple(segment) for segment in terrain.segments), terrain.friction,
           tuple(dataclasses.astuple(plant)))
    if key not in _RUNNERS:
        built = CpgBipedDiagram(controller=controller, terrain=terrain, plant_config=plant,
                                controller_config=ControllerConfig(log_period=0.0, fused=True))
        _RUNNERS[key] = TrialRunner(built)
    return _RUNNERS[key]


def evaluate_task(task: FitnessTask) -> tuple[float, dict]:
    """Fitness of one individual: the product of its (non-negative) trial distances, each
    times 1 / (1 + P / recurrence_scale) when the task gives a recurrence_scale > 0 (P the
    trial's ``recurrence``: 0 for a periodic walk, 1 for a fall), and times

    With ``graded_step_deg`` > 0 it is instead the :func:`graded_fitness` of the levels
    of :func:`graded_terrains`, walked in order until the first one not passed.

    With ``levels`` it is instead the sum of every level's :func:`trial_score` (with
    ``pass_distance`` and ``graded_time_share``): each level is walked, passed or not, so
    a level beyond a failed one still counts (the CMA-ES refinement's fitness). With
    ``level_combine`` "product" it is their product instead, in [0, 1]: a level's score
    then weighs by its ratio, so doubling the time on the worst level gains as much as
    doubling it on the best: a level is traded for another only at that ratio, never at
    par (runs/refine_prod_down shows such a trade still happens).

    With ``start_speeds`` (and ``start_step_angles``) each speed (with each hip split) is a
    start of its own: the trials above are walked from each, and the fitness is the mean of
    the starts' fitnesses (details: every trial, with its ``start_speed`` and
    ``start_step_angle``, and ``start_fitness``)."""
    if task.levels:
        keys = task.only or task.scenarios
        trials = {key: _level_trial(task, key) for key in keys}
        if task.only:
            return float("nan"), {"scenarios": [list(key) for key in keys],
                                  "trials": [trials[key] for key in keys]}
        return level_fitness(task, trials)
    if task.only:
        raise ValueError("FitnessTask.only applies to the level fitness (levels) only")
    details = {"trials": [], "start_fitness": []}
    for start in task.starts:
        fitness, trials = _evaluate_start(task, start)
        details["start_fitness"].append(fitness)
        details["trials"] += [_labelled(trial, start) for trial in trials]
    return float(np.mean(details["start_fitness"])), details


def _labelled(trial: dict, start: tuple) -> dict:
    """A trial's summary with its start: ``start_speed``, and ``start_step_angle``."""
    return dict(trial, start_speed=start[0], start_step_angle=start[1])


def _walk(task: FitnessTask, terrain: TerrainConfig, start: tuple) -> tuple[dict, bool]:
    """(trial, completed) of the task's genome on ``terrain`` from ``start`` (speed m/s,
    hip split rad): the trial's summary with its terrain's label, or, where running it
    raised (one bad individual never stops a run), a failed trial with the reason, and
    completed False."""
    from ..model.biped import PlantConfig
    try:
        runner = trial_runner(task.controller, terrain, PlantConfig(torso_axis=task.torso_axis))
        speed, step_angle = start
        result = runner.run(Genome(**task.genome), TrialConfig(
            duration=task.duration, fall_pitch=task.fall_pitch, forward_velocity=speed,
            step_angle=step_angle))
    except Exception as e:
        return {"terrain": terrain.kind, "failed": True,
                "failure_reason": f"{type(e).__name__}: {e}"}, False
    return dict(result.summary(), terrain=f"{terrain.kind} {terrain.slope_deg:+g}"), True


def _level_trial(task: FitnessTask, key) -> dict:
    """The trial of one scenario of a level fitness: start ``key[0]``, level ``key[1]``."""
    start = task.starts[key[0]]
    return _labelled(_walk(task, task.terrains[key[1]], start)[0], start)


def level_score(task: FitnessTask, trial: dict) -> float:
    """A level trial's score in [0, 1] (:func:`trial_score`; 0 for a failed simulation)."""
    if trial.get("failed"):
        return 0.0
    return trial_score(trial["distance_m"], trial["sim_time_s"], task.duration,
                       task.pass_distance, task.graded_time_share)


def level_start_values(task: FitnessTask, trials: dict) -> tuple[list, list]:
    """Per start, the lowest and highest fitness its levels can still give, from the
    ``trials`` walked so far ((start, level) -> trial): every unwalked level counted at
    score 0 (low) and 1 (high). A start whose levels are all walked, or (product) one
    with a level that scored 0, has both equal to its fitness."""
    combine = LEVEL_COMBINES[task.level_combine]
    lows, highs = [], []
    for s in range(len(task.starts)):
        scores = [level_score(task, trials[(s, k)]) for k in range(len(task.terrains))
                  if (s, k) in trials]
        unwalked = len(task.terrains) - len(scores)
        known = combine(scores)
        if unwalked == 0 or (task.level_combine == "product" and 0.0 in scores):
            lows.append(float(known))
            highs.append(float(known))
        elif task.level_combine == "sum":
            lows.append(float(known))
            highs.append(float(known + unwalked))
        else:
            lows.append(0.0)
            highs.append(float(known))
    return lows, highs


def level_fitness(task: FitnessTask, trials: dict) -> tuple[float, dict]:
    """(fitness, details) of a level fitness from its scenarios' trials ((start, level) ->
    trial): each start's levels combined (sum or product of :func:`level_score`), the
    fitness the mean over starts. Exact once :func:`level_start_values` agree (every
    scenario walked, or a product's zero); the one computation full evaluation and
    racing share."""
    lows, highs = level_start_values(task, trials)
    if lows != highs:
        raise ValueError("the level fitness is not yet decided by these trials")
    details = {"trials": [trials[key] for key in task.scenarios if key in trials],
               "start_fitness": lows}
    return float(np.mean(lows)), details


def _evaluate_start(task: FitnessTask, start: tuple) -> tuple[float, list]:
    """(fitness, trials) of one start, (speed, hip split) (see :func:`evaluate_task`)."""
    fitness = 1.0
    trials = []
    duration = task.duration
    graded = task.graded_step_deg > 0
    for terrain in task.terrains:
        trial, completed = _walk(task, terrain, start)
        trials.append(trial)
        if not completed:
            if graded:
                break
            return 0.0, trials
        if graded:
            if not level_passed(trial, task.pass_distance):
                break
            continue
        fitness *= max(0.0, trial["distance_m"]) if not trial["failed"] else 0.0
        if task.recurrence_scale > 0:
            fitness /= 1.0 + trial["recurrence"] / task.recurrence_scale
    if graded:
        fitness = graded_fitness(trials, duration=duration, pass_distance=task.pass_distance,
                                 time_share=task.graded_time_share)
    return float(fitness), trials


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
