"""The project's benchmark: where a trial's time goes, and what the GA's throughput is.

Measured in one run (nothing here is a timed test):

* bare plant: the same plant, contact model, time step and initial state driven by the
  closed loop's recorded torques through Drake's C++ systems (a zero-order-hold
  ``TrajectorySource``), no Python in the loop; microseconds per plant step;
* full closed loop, as trials run it (the fused ``CpgController``): microseconds per plant
  step, and the ratio; the same with one LeafSystem per part, for comparison. The three
  simulations advance side by side, 0.1 s at a time in turn (``paired_step_costs``), so
  that the machine's drifting speed does not fall on one of them only;
* a 30-s flat trial of the genome: wall time and real-time factor on one core;
* the same trial at half the plant time step: distance and its relative difference;
* one generation of early stage 1 (random genomes: many falls, early stops) with 1 and 2
  workers: evaluations/s and parallel efficiency;
* a per-system breakdown of one trial (cProfile of the Python callbacks; the rest is Drake's
  C++: the plant's discrete step, contact, the framework);
* the same trial with each discrete contact approximation (lagged, sap, similar, tamsi) at
  1, 2 and 4 ms: cost per plant step and the distance walked (the gait was evolved with the
  defaults, so the others show how much it depends on them).
"""

from __future__ import annotations

import cProfile
import dataclasses
import os
import pstats
import tempfile
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from .model.biped import PlantConfig, add_biped
from .builder import ControllerConfig, CpgBipedDiagram
from .evolve.evaluation import FitnessTask, LocalEvaluator
from .evolve.evolution import Evolution, EvolutionConfig
from .model.genome import Genome
from .model.terrain import Terrain, TerrainConfig
from .trial import TrialConfig, TrialRunner, initial_joint_angles

CALLBACK_MODULES = {"cpg_controller.py": "CpgController (fused: its own code)",
                    "matsuoka.py": "MatsuokaCpg", "hip_feedback.py": "HipFeedback",
                    "incline_sensor.py": "InclineSensor", "diffuser.py": "NeuromodulatorDiffuser",
                    "receptor_synapses.py": "ReceptorSynapses",
                    "actuator.py": "AntagonisticActuator", "_params.py": "parameter look-ups"}


STUDY_EVALUATIONS = 100 * 200  # the study's stage 1: population x generations


@dataclasses.dataclass(kw_only=True)
class BenchConfig:
    duration: float = 30.0  # s, simulated time of the trials
    generation_size: int = 100  # individuals in the throughput generation
    workers: tuple = (1, 2)  # worker counts for the throughput generation
    seed: int = 0
    repeats: int = 3  # timings of the per-step costs repeated, the fastest kept, >= 1


def _closed_loop(genome, controller, *, duration, time_step, log_period,
                 contact_approximation=PlantConfig().contact_approximation, fused=True,
                 repeats=1):
    """(built, runner, result) of one trial; with ``repeats`` > 1 the trial is run that many
    times and the result with the least wall time is kept (the others are identical)."""
    built = CpgBipedDiagram(controller=controller, terrain=TerrainConfig(kind="flat"),
                            plant_config=PlantConfig(
                                time_step=time_step,
                                contact_approximation=contact_approximation),
                            controller_config=ControllerConfig(log_period=log_period,
                                                               fused=fused))
    runner = TrialRunner(built)
    result = min((runner.run(genome, TrialConfig(duration=duration)) for _ in range(repeats)),
                 key=lambda r: r.wall_time_s)
    return built, runner, result


def _bare_plant(result_logs, built, genome, *, time_step):
    """(simulator, reset, waist_x) of the plant alone driven by a trial's recorded torques:
    ``reset()`` puts it at the trial's initial state, ``waist_x()`` reads where it is."""
    control_period = built.controller_config.control_period
    times = result_logs["time"]
    torques = result_logs["torques"]
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig(kind="flat")),
                      config=PlantConfig(time_step=time_step))
    # Torques change only at control updates: a zero-order hold reproduces them exactly.
    # The logger samples at t_k = k P before that instant's update, so sample k holds the
    # torque the plant used at its steps in (t_{k-1}, t_k]. Each break sits half a plant
    # step after t_{k-1}, between two plant steps: a break on a step's time would leave
    # the segment that step reads to rounding (it did, and the replay left the closed loop
    # after 2 s).
    breaks = np.concatenate([[0.0], times[1:] - control_period + time_step / 2,
                             [times[-1] + time_step / 2]])
    source = builder.AddSystem(TrajectorySource(PiecewisePolynomial.ZeroOrderHold(
        breaks, np.hstack([torques, torques[:, -1:]]))))
    builder.Connect(source.get_output_port(), biped.plant.get_actuation_input_port())
    builder.ExportInput(biped.plant.get_applied_spatial_force_input_port(), "push")
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()

    def reset():
        diagram.SetDefaultContext(context)
        context.SetTime(0.0)
        diagram.get_input_port(0).FixValue(context, [])
        biped.set_joint_impedance(context, stiffness=built.params_for(genome).stiffness,
                                  damping=[j.default_damping() for j in biped.joints])
        biped.set_pose(context, joint_angles=initial_joint_angles(TrialConfig()),
                       forward_velocity=TrialConfig().forward_velocity)
        simulator.Initialize()

    def waist_x():
        q = biped.plant.GetPositions(biped.plant.GetMyContextFromRoot(context))
        return float(biped.base_xz(q)[0])

    return simulator, reset, waist_x


def paired_step_costs(simulations: dict, *, duration, time_step, chunk=0.1,
                      repeats=1) -> dict:
    """Microseconds per plant step of each simulation, timed side by side.

    ``simulations`` maps a name to ``(simulator, reset)``. All of them advance together,
    ``chunk`` seconds of simulated time at a time, in turn, so a change in the machine's
    speed (this one's drifts by up to 1.5x within minutes) falls on all alike and their
    ratios stay meaningful. Each total is the least over ``repeats`` runs.
    """
    best = {name: np.inf for name in simulations}
    stops = np.append(np.arange(chunk, duration, chunk), duration)
    for _ in range(repeats):
        total = dict.fromkeys(simulations, 0.0)
        for _, reset in simulations.values():
            reset()
        for i, t in enumerate(stops):
            names = list(simulations)
            names = names[i % len(names):] + names[:i % len(names)]
            for name in names:
                simulator = simulations[name][0]
                start = time.perf_counter()
                simulator.AdvanceTo(t)
                total[name] += time.perf_counter() - start
        for name in simulations:
            best[name] = min(best[name], total[name])
    steps = duration / time_step
    return {name: wall / steps * 1e6 for name, wall in best.items()}


def per_system_breakdown(runner, genome, duration) -> dict:
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.enable()
    runner.run(genome, TrialConfig(duration=duration))
    profile.disable()
    wall = time.perf_counter() - start
    stats = pstats.Stats(profile)
    seconds = {name: 0.0 for name in CALLBACK_MODULES.values()}
    for (filename, _line, _func), (_cc, _nc, tottime, _ct, _callers) in stats.stats.items():
        base = os.path.basename(filename)
        if base in CALLBACK_MODULES and "nmcpg_drake" in filename:
            seconds[CALLBACK_MODULES[base]] += tottime
    python = sum(seconds.values())
    seconds["Drake C++ (plant, contact, framework), numpy and the compiled kernels"] = max(wall - python, 0.0)
    return {"profiled_wall_s": wall,
            "fraction": {name: value / wall for name, value in seconds.items()}}


def run(*, config: BenchConfig, genome: Genome, controller: str = "neuromodulated",
        progress=print) -> dict:
    out = {"genome_controller": controller, "duration_s": config.duration,
           "repeats": config.repeats}
    time_step = PlantConfig().time_step
    progress("closed loop, logging torques ...")
    built, _, logged = _closed_loop(genome, controller, duration=config.duration,
                                    time_step=time_step,
                                    log_period=ControllerConfig().control_period)
    progress("closed loop, no logging ...")
    _, runner, trial = _closed_loop(genome, controller, duration=config.duration,
                                    time_step=time_step, log_period=0.0,
                                    repeats=config.repeats)
    _, parts_runner, parts = _closed_loop(genome, controller, duration=config.duration,
                                          time_step=time_step, log_period=0.0, fused=False)
    progress("closed loop (fused and parts) against the bare plant, side by side ...")
    bare_simulator, bare_reset, bare_x = _bare_plant(logged.logs, built, genome,
                                                     time_step=time_step)

    def closed(trial_runner):
        def reset():
            trial_runner.reset(genome, TrialConfig(duration=config.duration))
            trial_runner.simulator.Initialize()
        return trial_runner.simulator, reset

    # The log's last sample holds the last torque known for the whole of its period.
    replay_duration = float(logged.logs["time"][-1])
    costs = paired_step_costs({"bare": (bare_simulator, bare_reset), "fused": closed(runner),
                               "parts": closed(parts_runner)},
                              duration=replay_duration, time_step=time_step,
                              repeats=config.repeats)
    bare_us, closed_us, parts_us = costs["bare"], costs["fused"], costs["parts"]
    # The replay is the same simulation: it ends where the closed loop ended.
    out["bare_plant_replay_x_m"] = bare_x()
    out["closed_loop_x_m"] = float(built.biped.base_xz(logged.logs["plant_state"][:, -1])[0])
    out["plant_time_step_s"] = time_step
    out["bare_plant_us_per_step"] = bare_us
    out["bare_plant_real_time_factor"] = time_step / (bare_us * 1e-6)  # no Python at all
    out["closed_loop_us_per_step"] = closed_us
    out["closed_over_bare"] = closed_us / bare_us
    out["closed_loop_parts_us_per_step"] = parts_us
    out["closed_parts_over_bare"] = parts_us / bare_us
    out["parts_trial_distance_m"] = parts.distance_m  # bit-identical to the fused trial
    out["trial"] = {"distance_m": trial.distance_m, "fell": trial.fell,
                    "sim_time_s": trial.sim_time_s, "wall_time_s": trial.wall_time_s,
                    "real_time_factor": trial.real_time_factor}
    progress("half time step ...")
    _, _, half = _closed_loop(genome, controller, duration=config.duration,
                              time_step=time_step / 2, log_period=0.0)
    out["half_step"] = {"time_step_s": time_step / 2, "distance_m": half.distance_m,
                        "fell": half.fell,
                        "relative_difference": abs(half.distance_m - trial.distance_m)
                        / max(abs(trial.distance_m), 1e-9)}
    progress("contact approximations and time steps ...")
    sweep = []
    for approximation in ("lagged", "sap", "similar", "tamsi"):
        for step in (0.001, 0.002, 0.004):
            _, _, r = _closed_loop(genome, controller, duration=config.duration,
                                   time_step=step, log_period=0.0,
                                   contact_approximation=approximation)
            sweep.append({"contact_approximation": approximation, "time_step_s": step,
                          "distance_m": r.distance_m, "fell": r.fell, "failed": r.failed,
                          "real_time_factor": r.real_time_factor,
                          "us_per_plant_step": r.wall_time_s / (r.sim_time_s / step) * 1e6
                          if r.sim_time_s > 0 else None})
    out["numerics_sweep"] = sweep
    progress("per-system breakdown ...")
    out["breakdown"] = per_system_breakdown(runner, genome, min(config.duration, 10.0))
    throughput = {}
    for workers in config.workers:
        progress(f"one early stage-1 generation, {workers} worker(s) ...")
        evaluator = LocalEvaluator(workers)
        scratch = tempfile.TemporaryDirectory(prefix=f"nmcpg_bench_{workers}_")
        try:
            warm = FitnessTask(genome=Genome().to_dict(), controller="neuromodulated", stage=1,
                               duration=0.1)
            evaluator.map([warm] * workers)  # each worker builds its diagram first
            evolution = Evolution(EvolutionConfig(population=config.generation_size,
                                                  generations=1, seed=config.seed,
                                                  duration=config.duration),
                                  out_dir=scratch.name, evaluator=evaluator)
            start = time.perf_counter()
            population = evolution._initial_population(np.random.default_rng(config.seed))
            fitness, _, evaluations = evolution._evaluate(population)
            wall = time.perf_counter() - start
        finally:
            evaluator.close()
            scratch.cleanup()
        throughput[workers] = {"evaluations": evaluations, "wall_s": wall,
                               "evaluations_per_s": evaluations / wall,
                               "mean_fitness": float(np.mean(fitness))}
    out["generation"] = throughput
    if 1 in throughput and len(throughput) > 1:
        top = max(throughput)
        out["parallel_efficiency"] = (throughput[top]["evaluations_per_s"]
                                      / (top * throughput[1]["evaluations_per_s"]))
    # The study's stage 1 (100 x 200 evaluations) at this generation's rate with the most
    # workers measured: an early-generation rate (later individuals walk longer).
    top = max(throughput)
    out["study_stage1_projection_h"] = (STUDY_EVALUATIONS / throughput[top]["evaluations_per_s"]
                                        / 3600.0)
    out["study_stage1_projection_workers"] = top
    return out

