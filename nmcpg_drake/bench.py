"""The project's benchmark: where a trial's time goes, and what the GA's throughput is.

Measured in one run (nothing here is a timed test):

* bare plant: the same plant, contact model, time step and initial state driven by the
  closed loop's recorded torques through Drake's C++ systems (a zero-order-hold
  ``TrajectorySource``), no Python in the loop; microseconds per plant step;
* the same bare plant beside a Python LeafSystem whose periodic discrete update (at the
  control period) does nothing: what Drake's dispatch of one Python event costs, the floor
  under any Python controller's ``closed_over_bare``;
* full closed loop, as trials run it (the fused ``CpgController``): microseconds per plant
  step, and the ratio; the same with one LeafSystem per part, for comparison. The three
  simulations advance side by side, 0.1 s at a time in turn (``paired_step_costs``), so
  that the machine's drifting speed does not fall on one of them only;
* a 30-s flat trial of the genome: wall time and real-time factor on one core;
* the same trial at half the plant time step: distance and its relative difference;
* the shipped 3D walker's (``stage1_3d``: the floating base) 30-s flat trial on its own
  numerics beside the planar one: wall time per plant step and real-time factor of each;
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

from .model.biped import REFERENCE_ROBOT, RobotConfig, add_biped
from .model.numerics import PREVIOUS_PLANT, REFERENCE_PLANT, PlantConfig
from .model.numerics import Numerics
from .builder import ControllerConfig, CpgBipedDiagram
from .evolve.evaluation import FitnessTask, LocalEvaluator
from .evolve.fitness import FitnessConfig, Scenario
from .evolve.evolution import Evolution, EvolutionConfig
from .model.genome import Genome
from .model.terrain import Terrain, TerrainConfig
from .systems.noop_event import NoOpEvent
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


def _closed_loop(genome, controller, *, duration, robot: RobotConfig, plant: PlantConfig,
                 log_period, fused=True, repeats=1):
    """(built, runner, result) of one trial of ``robot`` on ``plant``'s numerics; with
    ``repeats`` > 1 the trial is run that many times and the result with the least wall
    time is kept (the others are identical)."""
    built = CpgBipedDiagram(controller=controller, terrain=TerrainConfig(kind="flat"),
                            robot=robot, numerics=Numerics(plant=plant),
                            controller_config=ControllerConfig(log_period=log_period,
                                                               fused=fused))
    runner = TrialRunner(built)
    result = min((runner.run(genome, TrialConfig(duration=duration)) for _ in range(repeats)),
                 key=lambda r: r.wall_time_s)
    return built, runner, result


def _bare_plant(result_logs, built, genome, *, plant: PlantConfig, noop_event=False):
    """(simulator, reset, waist_x) of the plant alone driven by a trial's recorded torques:
    ``reset()`` puts it at the trial's initial state, ``waist_x()`` reads where it is. With
    ``noop_event`` a :class:`NoOpEvent` at the control period sits beside it."""
    control_period = built.numerics.control_period
    times = result_logs["time"]
    torques = result_logs["torques"]
    builder = DiagramBuilder()
    time_step = plant.multibody.time_step
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig(kind="flat")),
                      robot=built.robot, plant_config=plant)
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
    if noop_event:
        builder.AddNamedSystem("noop_event", NoOpEvent(period=control_period))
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


def paired_step_costs(simulations: dict, *, duration, time_step=1.0, chunk=0.1,
                      repeats=1) -> dict:
    """Microseconds per ``time_step`` of simulated time (default: per simulated second)
    of each simulation, timed side by side.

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


def _closed(trial_runner, genome, duration):
    """(simulator, reset) of a closed-loop trial, for ``paired_step_costs``."""
    def reset():
        trial_runner.reset(genome, TrialConfig(duration=duration))
        trial_runner.simulator.Initialize()
    return trial_runner.simulator, reset


def _trial_row(trial) -> dict:
    return {"distance_m": trial.distance_m, "fell": trial.fell, "sim_time_s": trial.sim_time_s,
            "wall_time_s": trial.wall_time_s, "real_time_factor": trial.real_time_factor}


def _us_per_plant_step(trial, time_step: float) -> float | None:
    """A trial's wall time per plant step (us); None for a trial that simulated nothing."""
    return (trial.wall_time_s / (trial.sim_time_s / time_step) * 1e6
            if trial.sim_time_s > 0 else None)


def _cost_row(trial, time_step: float) -> dict:
    """A trial's outcome and its cost: wall time per plant step (us) and real-time factor."""
    return {**_trial_row(trial), "time_step_s": time_step,
            "us_per_plant_step": _us_per_plant_step(trial, time_step)}


def _floating_base_row(genome, controller, planar: PlantConfig,
                       config: BenchConfig) -> dict | None:
    """The shipped 3D walker's trial on its own numerics beside the planar trial (the
    bench genome's on the chosen numerics), each built once, run once to warm and then
    ``config.repeats`` times in turn with no logging, so that the machine's drifting speed
    falls on both alike: each row is its fastest run, the ratio of their costs per plant
    step the median of the pairs'; None where no 3D walker is shipped."""
    from .experiments import shipped
    from .resources import models_dir
    if not (models_dir() / "genomes" / "stage1_3d.json").exists():
        return None
    genome_file = shipped("stage1_3d")
    plant = genome_file.numerics.plant
    trial = TrialConfig(duration=config.duration)
    sides = {"planar": (genome, controller, RobotConfig(), planar),
             "floating": (genome_file.genome, genome_file.controller, genome_file.robot,
                          plant)}
    runners = {label: _closed_loop(g, c, duration=config.duration, robot=robot, plant=p,
                                   log_period=0.0)[1]
               for label, (g, c, robot, p) in sides.items()}
    runs = {label: [] for label in sides}
    for _ in range(config.repeats):
        for label, runner in runners.items():
            runs[label].append(runner.run(sides[label][0], trial))
    steps = {label: side[3].multibody.time_step for label, side in sides.items()}
    rows = {label: _cost_row(min(runs[label], key=lambda r: r.wall_time_s), steps[label])
            for label in sides}
    rows["floating"].update(genome="stage1_3d", robot=genome_file.robot.record(),
                            numerics=plant.record())
    costs = {label: [_us_per_plant_step(r, steps[label]) for r in runs[label]]
             for label in sides}
    pairs = [f / p for p, f in zip(costs["planar"], costs["floating"]) if p and f]
    rows["floating_over_planar_pairs"] = pairs
    rows["floating_over_planar_us_per_step"] = float(np.median(pairs)) if pairs else None
    return rows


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
    """The benchmark: the bare plant and the closed loop timed side by side on every
    numerics, the accuracy checks, the per-system breakdown and a generation's throughput."""
    out, sims = _build_side_by_side(config=config, genome=genome, controller=controller,
                                    progress=progress)
    _time_side_by_side(out, sims, config=config, progress=progress)
    _accuracy(out, sims, genome=genome, controller=controller, config=config,
              progress=progress)
    progress("per-system breakdown ...")
    out["breakdown"] = per_system_breakdown(sims["chosen_runner"], genome,
                                            min(config.duration, 10.0))
    out.update(_generation_throughput(config, progress=progress))
    return out


_CHOSEN = PlantConfig()  # the chosen numerics (today's defaults)
_LABELLED = (("reference", REFERENCE_ROBOT, REFERENCE_PLANT),  # (label, robot, numerics)
             ("previous", RobotConfig(), PREVIOUS_PLANT), ("chosen", RobotConfig(), _CHOSEN))


def _build_side_by_side(*, config: BenchConfig, genome: Genome, controller: str,
                        progress) -> tuple[dict, dict]:
    """The record's head and every simulation to time: the closed loop (fused and parts)
    and the bare plant replaying its torques, on each numerics."""
    chosen = _CHOSEN
    out = {"genome_controller": controller, "duration_s": config.duration,
           "repeats": config.repeats,
           **{f"{label}_{kind}": part.record() for label, robot, plant in _LABELLED
              for kind, part in (("robot", robot), ("numerics", plant))}}
    log_period = Numerics().control_period
    simulations, built_by, logged_by, trial_by, bare_x_by = {}, {}, {}, {}, {}
    for label, robot, plant in _LABELLED:
        progress(f"closed loop on the {label} numerics, logging torques ...")
        built, _, logged = _closed_loop(genome, controller, duration=config.duration,
                                        robot=robot, plant=plant, log_period=log_period)
        _, runner, trial = _closed_loop(genome, controller, duration=config.duration,
                                        robot=robot, plant=plant, log_period=0.0,
                                        repeats=config.repeats)
        built_by[label], logged_by[label], trial_by[label] = built, logged, trial
        if label == "chosen":
            chosen_runner = runner
        bare_simulator, bare_reset, bare_x = _bare_plant(logged.logs, built, genome,
                                                         plant=plant)
        simulations[f"bare_{label}"] = (bare_simulator, bare_reset)
        if label == "chosen":
            simulations["noop_event_chosen"] = _bare_plant(logged.logs, built, genome,
                                                           plant=plant, noop_event=True)[:2]
        simulations[f"fused_{label}"] = _closed(runner, genome, config.duration)
        bare_x_by[label] = bare_x
    _, parts_runner, parts = _closed_loop(genome, controller, duration=config.duration,
                                          robot=RobotConfig(), plant=chosen, log_period=0.0,
                                          fused=False)
    simulations["parts_chosen"] = _closed(parts_runner, genome, config.duration)
    return out, {"simulations": simulations, "built_by": built_by, "logged_by": logged_by,
                 "trial_by": trial_by, "bare_x_by": bare_x_by,
                 "chosen_runner": chosen_runner, "parts": parts, "log_period": log_period}


def _time_side_by_side(out: dict, sims: dict, *, config: BenchConfig, progress) -> None:
    """Times the simulations side by side and records the ratios (us per simulated s)."""
    simulations, logged_by, labelled = sims["simulations"], sims["logged_by"], _LABELLED
    built_by, trial_by, bare_x_by = sims["built_by"], sims["trial_by"], sims["bare_x_by"]
    log_period, parts, chosen = sims["log_period"], sims["parts"], _CHOSEN
    progress("bare plants and closed loops, every numerics, side by side ...")
    # The log's last sample holds the last torque known for the whole of its period.
    replay_duration = min(float(logged_by[k].logs["time"][-1]) for k, _, _ in labelled)
    per_second = paired_step_costs(simulations, duration=replay_duration,
                                   repeats=config.repeats)  # us per simulated second
    out["plant_speedup_vs_reference"] = (per_second["bare_reference"]
                                         / per_second["bare_chosen"])
    out["trial_speedup_vs_reference"] = (per_second["fused_reference"]
                                         / per_second["fused_chosen"])
    # The chosen numerics' cost per simulated second against the previous ones' (> 1: the
    # chosen are cheaper), the bare plant and the closed loop.
    out["plant_speedup_vs_previous"] = per_second["bare_previous"] / per_second["bare_chosen"]
    out["trial_speedup_vs_previous"] = (per_second["fused_previous"]
                                        / per_second["fused_chosen"])
    out["us_per_simulated_s"] = {key: value for key, value in per_second.items()}
    # Drake's dispatch of one Python event (a no-op periodic discrete update) beside the
    # bare plant: per event, and as the floor under the closed loop's ratio.
    events_per_s = 1.0 / log_period
    out["python_event_us"] = (per_second["noop_event_chosen"]
                              - per_second["bare_chosen"]) / events_per_s
    out["python_event_floor_over_bare"] = (per_second["noop_event_chosen"]
                                           / per_second["bare_chosen"])
    out["closed_loop_update_us"] = (per_second["fused_chosen"]
                                    - per_second["noop_event_chosen"]) / events_per_s
    for label, _, plant in labelled:
        steps = 1.0 / plant.multibody.time_step  # plant steps per simulated second
        logged = logged_by[label]
        out[label] = {
            "plant_time_step_s": plant.multibody.time_step,
            "bare_plant_us_per_step": per_second[f"bare_{label}"] / steps,
            "bare_plant_real_time_factor": 1e6 / per_second[f"bare_{label}"],
            "closed_loop_us_per_step": per_second[f"fused_{label}"] / steps,
            "closed_over_bare": per_second[f"fused_{label}"] / per_second[f"bare_{label}"],
            # The replay is the same simulation: it ends where the closed loop ended.
            "bare_plant_replay_x_m": bare_x_by[label](),
            "closed_loop_x_m": float(built_by[label].biped.base_xz(
                logged.logs["plant_state"][:, -1])[0]),
            "trial": _trial_row(trial_by[label])}
    # The chosen numerics' figures at the top level, as before.
    top = out["chosen"]
    for key in ("bare_plant_us_per_step", "bare_plant_real_time_factor",
                "closed_loop_us_per_step", "closed_over_bare", "bare_plant_replay_x_m",
                "closed_loop_x_m", "trial"):
        out[key] = top[key]
    out["plant_time_step_s"] = chosen.multibody.time_step
    out["closed_loop_parts_us_per_step"] = (per_second["parts_chosen"]
                                            * chosen.multibody.time_step)
    out["closed_parts_over_bare"] = per_second["parts_chosen"] / per_second["bare_chosen"]
    out["parts_trial_distance_m"] = parts.distance_m  # bit-identical to the fused trial


def _accuracy(out: dict, sims: dict, *, genome: Genome, controller: str,
              config: BenchConfig, progress) -> None:
    """The chosen trial at half the step, the 3D walker's, and the numerics sweep."""
    trial_by, chosen = sims["trial_by"], _CHOSEN
    trial = trial_by["chosen"]
    progress("half time step ...")
    h = chosen.multibody.time_step
    _, _, half = _closed_loop(genome, controller, duration=config.duration,
                              robot=RobotConfig(), plant=chosen.replace(time_step=h / 2),
                              log_period=0.0)
    out["half_step"] = {"time_step_s": h / 2, "distance_m": half.distance_m,
                        "fell": half.fell,
                        "relative_difference": abs(half.distance_m - trial.distance_m)
                        / max(abs(trial.distance_m), 1e-9)}
    progress("the 3D walker's trial ...")
    out["floating_base"] = _floating_base_row(genome, controller, chosen, config)
    progress("contact approximations and time steps ...")
    sweep = []
    for approximation in ("lagged", "sap", "similar"):  # TAMSI is deprecated in Drake 1.51
        for step in (0.001, 0.002, 0.004):
            plant = chosen.replace(time_step=step, discrete_contact_approximation=approximation)
            _, _, r = _closed_loop(genome, controller, duration=config.duration,
                                   robot=RobotConfig(), plant=plant, log_period=0.0)
            sweep.append({"contact_approximation": approximation, "time_step_s": step,
                          "sole_contacts": RobotConfig().sole_contacts,
                          "distance_m": r.distance_m, "fell": r.fell, "failed": r.failed,
                          "real_time_factor": r.real_time_factor,
                          "us_per_plant_step": _us_per_plant_step(r, step)})
    out["numerics_sweep"] = sweep


def _generation_throughput(config: BenchConfig, *, progress) -> dict:
    """One early stage-1 generation's evaluations per second on each worker count, the
    parallel efficiency and the study's stage 1 projected at that rate."""
    out, throughput = {}, {}
    for workers in config.workers:
        progress(f"one early stage-1 generation, {workers} worker(s) ...")
        evaluator = LocalEvaluator(workers)
        scratch = tempfile.TemporaryDirectory(prefix=f"nmcpg_bench_{workers}_")
        try:
            warm = FitnessTask(robot=RobotConfig(), numerics=Numerics(),
                               genome=Genome().to_dict(),
                               controller="neuromodulated", duration=0.1,
                               fitness=FitnessConfig(), scenarios=(Scenario(),))
            evaluator.map([warm] * workers)  # each worker builds its diagram first
            evolution = Evolution(EvolutionConfig(population=config.generation_size,
                                                  generations=1, seed=config.seed,
                                                  duration=config.duration),
                                  out_dir=scratch.name, evaluator=evaluator)
            start = time.perf_counter()
            population = evolution._initial_population(np.random.default_rng(config.seed))
            evolution.begin_generation(0)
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


def text(result: dict, *, duration: float) -> str:
    """The benchmark's result as plain-text lines (``nmcpg bench`` without ``--json``)."""
    lines = []
    trial = result["trial"]
    lines.append(f"chosen numerics     {result['chosen_numerics']} (reference "
                 f"{result['reference_numerics']})")
    lines.append(f"plant speed-up      x{result['plant_speedup_vs_reference']:.2f} against the "
                 f"reference (closed loop x{result['trial_speedup_vs_reference']:.2f})")
    lines.append(f"bare plant          {result['bare_plant_us_per_step']:8.1f} us/step "
                 f"({result['bare_plant_real_time_factor']:.1f}x real time)")
    lines.append(f"closed loop         {result['closed_loop_us_per_step']:8.1f} us/step "
                 f"(x{result['closed_over_bare']:.2f})")
    lines.append(f"  one system a part {result['closed_loop_parts_us_per_step']:8.1f} us/step "
                 f"(x{result['closed_parts_over_bare']:.2f})")
    lines.append(f"{duration:g}-s trial        {trial['wall_time_s']:8.2f} s wall, "
                 f"{trial['real_time_factor']:.1f}x real time, {trial['distance_m']:.2f} m")
    half = result["half_step"]
    lines.append(f"half time step      {half['distance_m']:8.2f} m "
                 f"({100 * half['relative_difference']:.1f}% difference)")
    floating = result.get("floating_base")
    if floating is not None:
        lines.append(f"3D trial (stage1_3d) "
                     f"{floating['floating']['us_per_plant_step']:7.1f} us/step, "
                     f"{floating['floating']['real_time_factor']:.1f}x real time, x"
                     f"{floating['floating_over_planar_us_per_step']:.2f} (in turn) the "
                     f"planar trial's {floating['planar']['us_per_plant_step']:.1f} us/step")
    for workers, row in result["generation"].items():
        lines.append(f"generation, {workers} worker(s) {row['evaluations_per_s']:6.2f} "
                     "evaluations/s")
    if "parallel_efficiency" in result:
        lines.append(f"parallel efficiency {100 * result['parallel_efficiency']:8.1f} %")
    lines.append(f"study's stage 1     {result['study_stage1_projection_h']:8.2f} h projected "
                 f"({result['study_stage1_projection_workers']} workers, early-generation rate)")
    for name, fraction in result["breakdown"]["fraction"].items():
        lines.append(f"  {name:<48} {100 * fraction:5.1f} %")
    for row in result["numerics_sweep"]:
        lines.append(f"  {row['contact_approximation']:>8} {1000 * row['time_step_s']:.0f} ms: "
                     f"{row['distance_m']:7.2f} m{' (fell)' if row['fell'] else ''}, "
                     f"{row['real_time_factor']:5.1f}x real time")
    return "\n".join(lines)
