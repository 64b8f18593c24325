"""The GA: seeded determinism, resume, worker count and engine independence, stage 2."""

import dataclasses
import json

import numpy as np
import pytest

from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.evolve.evaluation import (DaskEvaluator, FitnessTask, LocalEvaluator,
                                           SerialEvaluator, evaluate_task)
from nmcpg_drake.evolve.evolution import Evolution, EvolutionConfig, read_checkpoint, read_history
from nmcpg_drake.evolve.fitness import FitnessConfig, Scenario, stage_scenarios
from nmcpg_drake.model.genome import DesignConfig, Genome, load_genome
from tests import REPO

SMALL = dict(population=8, generations=3, duration=3.0, seed=7)


def study_task(genome: dict, *, stage=1, duration: float, **fitness) -> FitnessTask:
    """The evaluation of ``genome`` on the stage's own scenarios (the study's fitness, with
    the ``fitness`` fields changed)."""
    return FitnessTask(robot=RobotConfig(), numerics=Numerics(), genome=genome, controller="neuromodulated", duration=duration,
                       fitness=FitnessConfig(**fitness), scenarios=tuple(stage_scenarios(stage)))


def run(tmp_path, name, evaluator, resume=False, **changes):
    config = EvolutionConfig(**dict(SMALL, **changes))
    evolution = Evolution(config, out_dir=tmp_path / name, evaluator=evaluator,
                          from_dir=changes.get("from_dir") and None)
    return evolution.run(resume=resume, progress=False)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ga")
    result = run(tmp, "ref", SerialEvaluator())
    return tmp, result


def test_same_seed_same_history(tmp_path, reference):
    _, first = reference
    again = run(tmp_path, "again", SerialEvaluator())
    assert [dict(h, wall_time_s=0) for h in again["history"]] == [
        dict(h, wall_time_s=0) for h in first["history"]]
    assert again["best"]["bits"] == first["best"]["bits"]
    other = run(tmp_path, "other", SerialEvaluator(), seed=8)
    assert other["best"]["bits"] != first["best"]["bits"]


def test_outputs(reference):
    tmp, result = reference
    history = read_history(tmp / "ref" / "history.csv")
    assert [row["generation"] for row in history] == [0, 1, 2]
    assert all(row["best"] >= row["mean"] >= 0 for row in history)
    # Elitism: the best never gets worse.
    assert all(b["best"] >= a["best"] for a, b in zip(history, history[1:]))
    champion = load_genome(tmp / "ref" / "champion.json")
    assert champion.metadata["fitness"] == result["best"]["fitness"]
    assert champion.metadata["population"] == 8 and champion.metadata["seed"] == 7
    # The champion file reproduces its fitness.
    fitness, _ = evaluate_task(study_task(champion.genome.to_dict(), duration=3.0))
    assert fitness == pytest.approx(result["best"]["fitness"], abs=0)


def test_interrupted_and_resumed_equals_uninterrupted(tmp_path, reference):
    _, full = reference
    part = run(tmp_path, "split", SerialEvaluator(), generations=2)
    assert len(part["history"]) == 2
    resumed = run(tmp_path, "split", SerialEvaluator(), resume=True)
    # Identical but for wall time and the count of fresh simulations (the fitness cache of
    # earlier generations is not kept in the checkpoint).
    strip = lambda r: [dict(h, wall_time_s=0, evaluations=0) for h in r["history"]]  # noqa
    assert strip(resumed) == strip(full)
    assert resumed["best"]["bits"] == full["best"]["bits"]
    with pytest.raises(ValueError, match="already holds a run"):
        run(tmp_path, "split", SerialEvaluator())
    with pytest.raises(ValueError, match="another configuration"):
        run(tmp_path, "split", SerialEvaluator(), resume=True, seed=99)


def test_one_and_two_workers_equal(tmp_path, reference):
    _, serial = reference
    for workers in (1, 2):
        evaluator = LocalEvaluator(workers)
        try:
            result = run(tmp_path, f"w{workers}", evaluator)
        finally:
            evaluator.close()
        assert [h["best"] for h in result["history"]] == [h["best"] for h in serial["history"]]
        assert result["best"]["bits"] == serial["best"]["bits"]


def test_dask_local_cluster_equals_process_pool(tmp_path, reference):
    distributed = pytest.importorskip("distributed")
    _, serial = reference
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        evaluator = DaskEvaluator(cluster.scheduler_address)
        try:
            result = run(tmp_path, "dask", evaluator)
        finally:
            evaluator.close()
    assert [h["best"] for h in result["history"]] == [h["best"] for h in serial["history"]]
    assert result["best"]["bits"] == serial["best"]["bits"]


def test_failed_trial_scores_zero_with_reason():
    # A genome whose values are outside the ranges cannot even be built: scored 0, reason kept.
    values = Genome().to_dict()
    values["tau_r"] = -1.0
    fitness, details = evaluate_task(study_task(values, duration=1.0))
    assert fitness == 0.0
    assert "tau_r" in details["trials"][0]["failure_reason"]


def test_scenarios_fitness_is_its_aggregate_of_each_scenarios_trial():
    from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
    from nmcpg_drake.model.terrain import TerrainConfig
    from nmcpg_drake.trial import PushConfig, TrialConfig, TrialRunner
    walker = load_genome(REPO / "models" / "genomes" / "stage1.json").genome
    # A push early enough to act before any fall on the default numerics.
    scenarios = (Scenario(speed=0.2, step_angle=0.15), Scenario(speed=0.45),
                 Scenario(speed=0.3, push_force=-40.0, push_window=[0.5, 1.0]))
    task = FitnessTask(robot=RobotConfig(), numerics=Numerics(), genome=walker.to_dict(), controller="neuromodulated", duration=6.0,
                       fitness=FitnessConfig(aggregate="mean"), scenarios=scenarios)
    fitness, details = evaluate_task(task)
    # The oracle: each scenario walked by a trial runner of its own.
    runner = TrialRunner(CpgBipedDiagram(controller="neuromodulated",
                                         terrain=TerrainConfig(kind="flat"),
                                         controller_config=ControllerConfig(fused=True)))
    configs = [TrialConfig(duration=6.0, forward_velocity=0.2, step_angle=0.15),
               TrialConfig(duration=6.0, forward_velocity=0.45),
               TrialConfig(duration=6.0, push=PushConfig(force=-40.0, start=0.5, end=1.0))]
    distances = [runner.run(walker, c).distance_m for c in configs]
    assert len(set(distances)) == 3
    unpushed = runner.run(walker, TrialConfig(duration=6.0)).distance_m
    assert unpushed != distances[2]  # the push acts
    assert details["scores"] == [max(0.0, d) for d in distances]
    assert fitness == pytest.approx(sum(max(0.0, d) for d in distances) / 3, rel=1e-15)
    assert [(t["start_speed"], t["start_step_angle"], t["push_force"])
            for t in details["trials"]] == [(0.2, 0.15, 0.0), (0.45, 0.2, 0.0), (0.3, 0.2, -40.0)]
    # The product, and the minimum, of the same trials.
    for aggregate, expected in (("product", np.prod(details["scores"])),
                                ("min", min(details["scores"]))):
        value, _ = evaluate_task(dataclasses.replace(
            task, fitness=FitnessConfig(aggregate=aggregate)))
        assert value == pytest.approx(expected, rel=1e-15)


def test_stage2_and_monolithic_start_from_stage1(tmp_path, reference):
    tmp, _ = reference
    stage1 = read_checkpoint(tmp / "ref")
    for stage in ("2", "monolithic"):
        config = EvolutionConfig(stage=stage, population=4, generations=2, duration=1.0, seed=1)
        evolution = Evolution(config, out_dir=tmp_path / stage, evaluator=SerialEvaluator(),
                              from_dir=tmp / "ref")
        evolution.run(progress=False)
        state = read_checkpoint(tmp_path / stage)
        n1 = len(stage1["population"][0])
        # Only the stage's own genes evolve: every individual's stage-1 bits come from
        # stage 1's last population.
        assert {ind[:n1] for ind in state["population"]} <= set(stage1["population"])
        champion = json.loads((tmp_path / stage / "champion.json").read_text())
        assert champion["controller"] == (
            "monolithic" if stage == "monolithic" else "neuromodulated")


def test_evolve_base_changes_the_stage1_genes_too(tmp_path, reference):
    tmp, _ = reference
    stage1 = read_checkpoint(tmp / "ref")
    n1 = len(stage1["population"][0])
    config = EvolutionConfig(stage="2", population=8, generations=3, duration=0.5, seed=2,
                             mutation_rate=1.0, evolve_base=True)
    Evolution(config, out_dir=tmp_path / "base", evaluator=SerialEvaluator(),
              from_dir=tmp / "ref").run(progress=False)
    state = read_checkpoint(tmp_path / "base")
    # With every gene mutated in every child, stage-1 bits no stage-1 individual had.
    assert not {ind[:n1] for ind in state["population"]} <= set(stage1["population"])
    assert state["config"]["evolve_base"] is True


def test_base_mutation_rate_applies_to_the_stage1_genes(tmp_path, reference):
    import numpy as np
    from nmcpg_drake.model.chromosome import chromosome_length
    from nmcpg_drake.model.genome import stage_genes
    tmp, _ = reference
    base = dict(stage="2", population=8, crossover_rate=0.0, mutation_rate=1.0,
                evolve_base=True, elite=0)

    def children(**changes):
        evolution = Evolution(EvolutionConfig(**dict(base, **changes)), out_dir=tmp_path,
                              evaluator=SerialEvaluator(), from_dir=tmp / "ref")
        parents = np.random.default_rng(1).integers(0, 2, size=(8, evolution.length),
                                                    dtype=np.uint8)
        fitness = np.arange(8.0)
        return evolution, parents, evolution._next_generation(
            np.random.default_rng(2), parents, fitness)

    # Unset, it is mutation_rate: the same children as that rate given explicitly.
    _, _, default = children()
    _, _, explicit = children(base_mutation_rate=1.0)
    np.testing.assert_array_equal(default, explicit)
    # At 0 every child keeps a parent's stage-1 bits (no crossover here) and, at rate 1,
    # differs from that parent by exactly one bit in each of its NM genes.
    evolution, parents, kids = children(base_mutation_rate=0.0)
    n1 = chromosome_length(stage_genes(1))
    assert evolution.n_base == n1
    for kid in kids:
        parent = next(p for p in parents if (p[:n1] == kid[:n1]).all())
        for start, stop, rate in evolution.gene_slices:
            if start >= n1:
                assert rate == 1.0 and int(np.sum(parent[start:stop] != kid[start:stop])) == 1


def test_a_run_with_stance_feedback_reads_a_seed_without_it_gene_by_gene(tmp_path, reference):
    """A stage-1 run whose design turns the stance feedback on, seeded from a run without
    it: each seed's genes as they were, the three gains it lacks at 0 (its walk unchanged);
    then the gains evolve."""
    from nmcpg_drake.evolve.evolution import _str_to_bits
    from nmcpg_drake.model.chromosome import decode
    from nmcpg_drake.model.genome import stage_genes
    tmp, _ = reference
    stage1 = read_checkpoint(tmp / "ref")
    config = EvolutionConfig(population=8, generations=2, duration=0.5, seed=4,
                             mutation_rate=1.0, design=DesignConfig(stance_feedback=1))
    evolution = Evolution(config, out_dir=tmp_path / "stance", evaluator=SerialEvaluator(),
                          from_dir=tmp / "ref")
    assert evolution.names == stage_genes(1) + ("stance_hip", "stance_knee", "stance_ankle")
    seeded = evolution._initial_population(np.random.default_rng(0))
    old = {tuple(decode(_str_to_bits(b), stage_genes(1), base=Genome()).to_dict().items())
           for b in stage1["population"]}
    for bits in seeded:
        genome = evolution.genome(bits)
        assert genome.stance_feedback == 1
        assert (genome.stance_hip, genome.stance_knee, genome.stance_ankle) == (0, 0, 0)
        assert tuple(genome.replace(stance_feedback=0).to_dict().items()) in old
    evolution.run(progress=False)
    state = read_checkpoint(tmp_path / "stance")
    gains = {(g.stance_hip, g.stance_knee, g.stance_ankle) for g in
             (evolution.genome(_str_to_bits(b)) for b in state["population"])}
    assert gains != {(0.0, 0.0, 0.0)}  # mutation reaches the new genes


def test_stage1_seeded_from_another_run_with_recurrence_fitness(tmp_path, reference):
    tmp, _ = reference
    stage1 = read_checkpoint(tmp / "ref")
    config = EvolutionConfig(population=8, generations=1, duration=1.0, seed=4,
                             fitness=FitnessConfig(recurrence_scale=0.01))
    Evolution(config, out_dir=tmp_path / "seeded", evaluator=SerialEvaluator(),
              from_dir=tmp / "ref").run(progress=False)
    state = read_checkpoint(tmp_path / "seeded")
    # Generation 0 is the other run's last population (best first), the elite kept.
    best_first = [b for _, b in sorted(zip(stage1["fitness"], stage1["population"]),
                                       key=lambda z: -z[0])]
    assert set(state["population"][:2]) <= set(best_first)
    # 1-s trials are too short for a recurrence: P = 1, so each distance is divided by 101.
    plain = evaluate_task(study_task(Genome().to_dict(), duration=1.0))[0]
    scaled = evaluate_task(study_task(Genome().to_dict(), duration=1.0,
                                      recurrence_scale=0.01))[0]
    assert scaled == pytest.approx(plain / 101.0)


@pytest.mark.parametrize("field, off, on", [("survival_exponent", 0.0, 2.0),
                                            ("include_flat", False, True),
                                            ("slope_deg", 5.0, 2.0),
                                            ("levels", [], [0.0, 5.0]),
                                            ("start_speeds", [], [0.25, 0.35]),
                                            ("recurrence_scale", 0.0, 0.01),
                                            ("fall_pitch_deg", 0.0, 30.0)])
def test_a_checkpoint_with_a_retired_option_names_the_commit_to_resume_it_at(
        tmp_path, reference, field, off, on):
    """No compatibility path for options since retired: off or on, the resume stops in
    one line naming the commit that wrote the checkpoint (where the option still reads)."""
    tmp, _ = reference
    import shutil
    for value in (off, on):
        run = tmp_path / f"retired_{value}"
        shutil.copytree(tmp / "ref", run)
        state = json.loads((run / "checkpoint.json").read_text())
        state["config"][field] = value
        state["commits"] = ["0123456789abcdef"]
        (run / "checkpoint.json").write_text(json.dumps(state))
        evolution = Evolution(EvolutionConfig(**dict(SMALL, generations=4)), out_dir=run,
                              evaluator=SerialEvaluator())
        with pytest.raises(ValueError, match=f"written with {field}, options since retired; "
                                             f"resume it at commit 0123456"):
            evolution.run(resume=True, progress=False)


def test_stage_scenarios_are_the_studys():
    assert [s.slope_deg for s in stage_scenarios(2)] == [5.0, -5.0]
    assert [s.slope_deg for s in stage_scenarios("monolithic")] == [5.0, -5.0]
    assert stage_scenarios(1) == [Scenario()]
    assert Scenario().speed == 0.3 and Scenario().step_angle == 0.2  # TrialConfig's start
    assert FitnessConfig().generation_scenarios(2, 0, 0) == tuple(stage_scenarios(2))


def test_resume_reads_a_checkpoint_without_the_newer_fields(tmp_path, reference):
    tmp, first = reference
    import shutil
    shutil.copytree(tmp / "ref", tmp_path / "old")
    state = json.loads((tmp_path / "old" / "checkpoint.json").read_text())
    for field in ("evolve_base", "base_mutation_rate", "fitness", "numerics"):
        state["config"].pop(field)
    (tmp_path / "old" / "checkpoint.json").write_text(json.dumps(state))
    config = EvolutionConfig(**dict(SMALL, generations=4))
    Evolution(config, out_dir=tmp_path / "old", evaluator=SerialEvaluator()).run(
        resume=True, progress=False)
    assert len(read_history(tmp_path / "old" / "history.csv")) == 4


def test_resume_reads_a_checkpoint_with_the_robot_inside_the_numerics(tmp_path):
    """A run written before the robot was its own (its feet in the numerics' plant, the
    step and contact approximation under their old names; its champion's record the same
    mix) resumes under today's config with the robot apart, on the same robot; another
    robot is another configuration."""
    from nmcpg_drake.model.numerics import Numerics
    long_foot = RobotConfig(sole_contacts="long_quarter")
    config = EvolutionConfig(**dict(SMALL, generations=2), robot=long_foot,
                             numerics=Numerics())
    Evolution(config, out_dir=tmp_path, evaluator=SerialEvaluator()).run(progress=False)
    state = json.loads((tmp_path / "checkpoint.json").read_text())
    plant = state["config"]["numerics"]["plant"]
    multibody = plant.pop("multibody")
    plant.update(time_step=multibody["time_step"],
                 contact_approximation=multibody["discrete_contact_approximation"],
                 stiction_tolerance=multibody["stiction_tolerance"],
                 **state["config"].pop("robot"))
    (tmp_path / "checkpoint.json").write_text(json.dumps(state))
    champion = json.loads((tmp_path / "champion.json").read_text())
    metadata = champion["metadata"]
    metadata["numerics"].update(metadata.pop("robot"))
    (tmp_path / "champion.json").write_text(json.dumps(champion))
    assert load_genome(tmp_path / "champion.json").robot == long_foot
    Evolution(dataclasses.replace(config, generations=3), out_dir=tmp_path,
              evaluator=SerialEvaluator()).run(resume=True, progress=False)
    assert len(read_history(tmp_path / "history.csv")) == 3
    resumed = load_genome(tmp_path / "champion.json")
    assert resumed.robot == long_foot and resumed.metadata["robot"] == long_foot.record()
    with pytest.raises(ValueError, match="written with another configuration"):
        Evolution(dataclasses.replace(config, generations=4, robot=RobotConfig()),
                  out_dir=tmp_path, evaluator=SerialEvaluator()).run(resume=True,
                                                                     progress=False)


def test_resume_reads_scenarios_written_before_a_scenario_field_was_added(tmp_path):
    # A run on fixed scenarios whose checkpoint lacks a field Scenario gained since
    # (segments): it resumes, the field read as its default.
    config = EvolutionConfig(**dict(SMALL, generations=2), fitness=FitnessConfig(
        scenarios=[Scenario(slope_deg=1.0), Scenario(speed=0.25)], score="level"))
    Evolution(config, out_dir=tmp_path, evaluator=SerialEvaluator()).run(progress=False)
    state = json.loads((tmp_path / "checkpoint.json").read_text())
    for scenario in state["config"]["fitness"]["scenarios"]:
        scenario.pop("segments")
    (tmp_path / "checkpoint.json").write_text(json.dumps(state))
    longer = dataclasses.replace(config, generations=3)
    Evolution(longer, out_dir=tmp_path, evaluator=SerialEvaluator()).run(
        resume=True, progress=False)
    assert len(read_history(tmp_path / "history.csv")) == 3
    # Another scenario is another configuration.
    other = dataclasses.replace(longer, fitness=dataclasses.replace(
        config.fitness, scenarios=[Scenario(slope_deg=2.0), Scenario(speed=0.25)]))
    with pytest.raises(ValueError, match="written with another configuration"):
        Evolution(other, out_dir=tmp_path, evaluator=SerialEvaluator()).run(
            resume=True, progress=False)


def test_bad_config_raises():
    with pytest.raises(ValueError, match="population must be >= 4"):
        EvolutionConfig(population=2).validate()
    with pytest.raises(ValueError, match="crossover_rate must be in"):
        EvolutionConfig(crossover_rate=1.5).validate()
    with pytest.raises(ValueError, match="unknown stage"):
        EvolutionConfig(stage="3").validate()
    with pytest.raises(ValueError, match="evolve_base applies to stage 2"):
        EvolutionConfig(stage="1", evolve_base=True).validate()
    with pytest.raises(ValueError, match="recurrence_scale must be >= 0"):
        EvolutionConfig(fitness=FitnessConfig(recurrence_scale=-1.0)).validate()
    with pytest.raises(ValueError, match=r"scenario slope_deg must be in \[-30, 30\] deg"):
        EvolutionConfig(fitness=FitnessConfig(scenarios=[Scenario(slope_deg=45.0)])).validate()
    with pytest.raises(ValueError, match="base_mutation_rate must be in"):
        EvolutionConfig(stage="2", evolve_base=True, base_mutation_rate=1.5).validate()
    with pytest.raises(ValueError, match="base_mutation_rate applies with evolve_base only"):
        EvolutionConfig(stage="2", base_mutation_rate=0.01).validate()


def test_lost_worker_trials_are_rerun(tmp_path):
    from tests._dying_worker import die_once
    evaluator = LocalEvaluator(2, function=die_once)
    try:
        tasks = [(str(tmp_path / "marker"), v) for v in (1.0, 2.0, 3.0, 4.0)]
        results = evaluator.map(tasks)
    finally:
        evaluator.close()
    assert [r[0] for r in results] == [1.0, 2.0, 3.0, 4.0]
    assert (tmp_path / "marker").read_text() == "died"


def test_workers_exit_when_the_run_is_killed(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time
    pid_file = tmp_path / "worker.pid"
    code = ("from nmcpg_drake.evolve.evaluation import LocalEvaluator\n"
            "from tests._dying_worker import report_pid_and_sleep\n"
            f"LocalEvaluator(1, function=report_pid_and_sleep).map([{str(pid_file)!r}])\n")
    run = subprocess.Popen([sys.executable, "-c", code],
                           cwd=REPO)
    try:
        deadline = time.monotonic() + 60
        while not pid_file.exists() or not pid_file.read_text():
            assert time.monotonic() < deadline, "the worker never started"
            time.sleep(0.1)
        worker = int(pid_file.read_text())
        run.send_signal(signal.SIGKILL)  # the run dies mid-trial
        run.wait()
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            try:
                os.kill(worker, 0)
            except ProcessLookupError:
                return  # the orphaned worker has exited
            time.sleep(0.2)
        os.kill(worker, signal.SIGKILL)
        raise AssertionError("the worker outlived its killed run by 10 s")
    finally:
        run.kill()


def test_a_runs_numerics_are_the_plant_and_controller_its_fitness_walks(tmp_path):
    """A run's numerics (the config's, e.g. the study's torso axis and a longer control
    period) reach its trials and its champion's record, which reads back the same."""
    from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
    from nmcpg_drake.model.numerics import Numerics
    from nmcpg_drake.trial import TrialConfig, TrialRunner
    stage1 = load_genome(REPO / "models" / "genomes" / "stage1.json").genome.to_dict()
    task = study_task(stage1, duration=3.0)
    forward_robot = RobotConfig(torso_axis="forward")
    other = Numerics(control_period=0.01, cpg_substeps=5)
    lateral, details = evaluate_task(task)
    forward, forward_details = evaluate_task(dataclasses.replace(task, robot=forward_robot,
                                                                 numerics=other))
    # The oracle: the same trial walked by hand on each.
    for robot, numerics, fitness, trials in (
            (RobotConfig(), Numerics(), lateral, details),
            (forward_robot, other, forward, forward_details)):
        built = CpgBipedDiagram(robot=robot, numerics=numerics,
                                controller_config=ControllerConfig(fused=True, log_period=0))
        assert built.systems["controller"]._period == numerics.control_period
        result = TrialRunner(built).run(Genome(**stage1), TrialConfig(duration=3.0))
        assert fitness == pytest.approx(max(0.0, result.distance_m), rel=1e-12)
        assert trials["trials"][0]["distance_m"] == result.distance_m
    assert details["trials"][0]["distance_m"] != forward_details["trials"][0]["distance_m"]
    config = EvolutionConfig(population=4, generations=1, duration=0.5, seed=3,
                             robot=forward_robot, numerics=other)
    Evolution(config, out_dir=tmp_path / "forward", evaluator=SerialEvaluator()).run(
        progress=False)
    champion = load_genome(tmp_path / "forward" / "champion.json")
    assert champion.numerics == other and champion.metadata["numerics_from"] == "config"
    assert champion.robot == forward_robot
    # Seeded from that run with no numerics of its own: the start's, said so.
    seeded = EvolutionConfig(population=4, generations=1, duration=0.5, seed=4)
    Evolution(seeded, out_dir=tmp_path / "seeded", evaluator=SerialEvaluator(),
              from_dir=tmp_path / "forward").run(progress=False)
    champion = load_genome(tmp_path / "seeded" / "champion.json")
    assert champion.numerics == other and champion.robot == forward_robot
    assert champion.metadata["numerics_from"] == f"start: {tmp_path / 'forward' / 'champion.json'}"
    # From random bits: the chosen numerics.
    Evolution(dataclasses.replace(seeded, seed=5), out_dir=tmp_path / "fresh",
              evaluator=SerialEvaluator()).run(progress=False)
    champion = load_genome(tmp_path / "fresh" / "champion.json")
    assert champion.numerics == Numerics() and champion.metadata["numerics_from"] == "chosen"
    assert champion.robot == RobotConfig()
    # Chosen numerics with a robot of its own, from that start: its robot, not the start's.
    Evolution(dataclasses.replace(seeded, seed=6, numerics=Numerics(),
                                  robot=RobotConfig(sole_contacts="long_quarter")),
              out_dir=tmp_path / "long", evaluator=SerialEvaluator(),
              from_dir=tmp_path / "forward").run(progress=False)
    champion = load_genome(tmp_path / "long" / "champion.json")
    assert champion.robot == RobotConfig(sole_contacts="long_quarter")
    assert champion.numerics == Numerics()
    with pytest.raises(ValueError, match="unknown torso_axis 'up'"):
        EvolutionConfig(robot=RobotConfig(torso_axis="up")).validate()
    with pytest.raises(ValueError, match="control_period must be in"):
        EvolutionConfig(numerics=Numerics(control_period=0.5)).validate()


def test_a_runs_design_choices_are_held_by_every_individual(tmp_path):
    """EvolutionConfig.design: fields no stage evolves, the same in every individual (and
    its champion), whatever the chromosome."""
    config = EvolutionConfig(population=4, generations=1, duration=0.3, seed=2,
                             design=DesignConfig(hip_feedback_frame=1))
    dut = Evolution(config, out_dir=tmp_path / "run", evaluator=SerialEvaluator())
    rng = np.random.default_rng(0)
    for bits in rng.integers(0, 2, size=(3, dut.length), dtype=np.uint8):
        assert dut.genome(bits).hip_feedback_frame == 1
    dut.run(progress=False)
    assert load_genome(tmp_path / "run" / "champion.json").genome.hip_feedback_frame == 1
    with pytest.raises(ValueError, match="design: hip_feedback_frame must be one of 0, 1"):
        EvolutionConfig(design=DesignConfig(hip_feedback_frame=3)).validate()
    # The champion's file records the design beside the genes, read back the same.
    document = json.loads((tmp_path / "run" / "champion.json").read_text())
    assert document["design"] == DesignConfig(hip_feedback_frame=1).record()
    assert "hip_feedback_frame" not in document["parameters"]
    assert load_genome(tmp_path / "run" / "champion.json").design == config.design


@pytest.mark.parametrize("path", sorted((REPO / "configs").glob("*.yaml")), ids=lambda p: p.name)
def test_every_kept_config_loads_as_a_typed_config(path):
    """Each config in configs/ is an EvolutionConfig or a RefineConfig of this build (a
    retired field in one fails here, not when someone reruns it), read as the CLI reads
    it (over its base, its numerics said)."""
    from nmcpg_drake.evolve.refine import RefineConfig
    from nmcpg_drake.typed_config import load_typed_config
    errors = []
    for schema in (EvolutionConfig, RefineConfig):
        try:
            config = load_typed_config(schema, path)
            config.validate()
            return
        except Exception as e:  # Drake's YAML reader raises several types
            errors.append(f"{schema.__name__}: {e}")
    raise AssertionError(f"{path.name}: " + "; ".join(errors))
