"""CMA-ES refinement: the level-sum fitness by hand, seeded determinism, resume, workers,
candidates on the chromosome grid, bad configuration."""

import dataclasses
import json

import numpy as np
import pytest

from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.evolve.evaluation import (FitnessTask, LocalEvaluator, SerialEvaluator,
                                           evaluate_task, trial_runner)
from nmcpg_drake.evolve.fitness import FitnessConfig, Scenario, ScenarioDraw, trial_score
from nmcpg_drake.model.chromosome import quantize
from nmcpg_drake.model.genome import GenomeFile, load_genome_named, stage_genes
from nmcpg_drake.evolve.evolution import read_checkpoint
from nmcpg_drake.evolve.refine import RefineConfig, Refinement, refined_genes
from nmcpg_drake.trial import TrialConfig
from tests import REPO

def levels_fitness(levels, *, aggregate="sum", time_share=0.5) -> FitnessConfig:
    """Each slope of ``levels`` a scenario, the level score (3 m), ``aggregate``."""
    return FitnessConfig(scenarios=[Scenario(slope_deg=d) for d in levels], score="level",
                         aggregate=aggregate, time_share=time_share)


SMALL = dict(popsize=4, iterations=3, duration=1.5, fitness=levels_fitness([0.0, -5.0]),
             seed=5)


@pytest.fixture(scope="module")
def start():
    return load_genome_named("stage2_graded")  # falls on +5 deg: a failed level


def run(tmp_path, name, start, evaluator=None, resume=False, **changes):
    config = RefineConfig(**dict(SMALL, **changes))
    dut = Refinement(config, start=start, out_dir=tmp_path / name,
                     evaluator=evaluator or SerialEvaluator())
    return dut, dut.run(resume=resume, progress=False)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, start):
    tmp = tmp_path_factory.mktemp("refine")
    return tmp, run(tmp, "ref", start)[1]


def strip_time(history):
    return [dict(h, wall_time_s=0) for h in history]


@pytest.mark.parametrize("combine", ["sum", "product"])
def test_level_fitness_by_hand(start, combine):
    """Every level is walked, a failed one included, and each adds (or multiplies in) its
    trial_score."""
    levels = [5.0, 0.0, -5.0]
    dut = RefineConfig(fitness=levels_fitness(levels, aggregate=combine))
    task = FitnessTask(robot=RobotConfig(), numerics=Numerics(), genome=start.genome.to_dict(), controller="neuromodulated",
                       duration=4.0, fitness=dut.fitness, scenarios=tuple(dut.fitness.scenarios))
    fitness, details = evaluate_task(task)
    assert [t["terrain"] for t in details["trials"]] == ["slope +5", "flat +0", "slope -5"]
    scores = []
    for scenario in dut.fitness.scenarios:
        terrain = scenario.terrain()
        r = trial_runner("neuromodulated", terrain, RobotConfig(), Numerics()).run(start.genome, TrialConfig(duration=4.0))
        time_part = min(1.0, r.sim_time_s / 4.0)
        scores.append(time_part * (0.5 + 0.5 * min(1.0, max(0.0, r.distance_m) / 3.0)))
    expected = sum(scores) if combine == "sum" else scores[0] * scores[1] * scores[2]
    assert fitness == pytest.approx(expected, rel=1e-12)
    # stage2_graded falls on +5 deg within 4 s and walks flat ground: the fitness is
    # neither 0 nor the maximum, and the +5 level's fall still let -5 count.
    assert details["trials"][0]["fell"] and not details["trials"][1]["fell"]
    assert 0.0 < scores[0] < 0.5 and scores[1] > 0.5
    if combine == "sum":
        assert 1.0 < fitness < 3.0
    else:
        assert 0.0 < fitness < scores[0]
    assert trial_score(3.0, 4.0, 4.0, 3.0, 0.5) == 1.0


def test_refine_walks_the_start_genome_on_its_own_numerics_as_simulate_does(tmp_path):
    """``nmcpg refine FILE``: the start genome's fitness is its trial exactly as ``nmcpg
    simulate FILE`` walks it (on the file's own numerics, here 2 ms and "lagged", not
    today's), and the champion records the numerics it was evaluated on, and whence."""
    import json
    import subprocess
    import sys
    path = REPO / "tests" / "data" / "walker.json"
    walker = load_genome_named(str(path))
    from nmcpg_drake.model.numerics import Numerics
    assert walker.numerics != Numerics()  # not the chosen ones
    config = tmp_path / "refine.yaml"
    config.write_text("popsize: 4\niterations: 1\nduration: 2.0\nsigma: 0.01\nnumerics: start\n"
                      "fitness: {scenarios: [{speed: 0.3}], score: distance, time_share: 0.0}\n")
    cli = [sys.executable, "-m", "nmcpg_drake.cli"]
    out = subprocess.run(cli + ["refine", str(path), "--config", str(config), "--out",
                                str(tmp_path / "r"), "--workers", "1", "--no-progress"],
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr
    state = read_checkpoint(tmp_path / "r")
    champion = load_genome_named(str(tmp_path / "r" / "champion.json"))
    assert champion.numerics == walker.numerics
    assert champion.metadata["numerics_from"] == f"start: {path}"
    simulated = subprocess.run(cli + ["simulate", str(path), "--duration", "2", "--json"],
                               capture_output=True, text=True, timeout=900)
    assert simulated.returncode == 0, simulated.stderr
    walked = json.loads(simulated.stdout)
    assert walked["numerics"] == walker.numerics.record()
    # The start genome is CMA-ES's mean at iteration 0: evaluated through the same task.
    refinement = Refinement(RefineConfig(popsize=4, iterations=1, duration=2.0,
                                         fitness=FitnessConfig(scenarios=[Scenario()])),
                            start=walker, out_dir=tmp_path / "again",
                            evaluator=SerialEvaluator(), start_path=str(path))
    refinement.begin_iteration(0)
    value, details = evaluate_task(refinement._task(walker.genome))
    assert details["trials"][0]["distance_m"] == walked["distance_m"]
    assert value == max(0.0, walked["distance_m"])
    assert state["config"]["numerics"] is None


def test_best_fitness_is_every_level_passed():
    assert RefineConfig(fitness=levels_fitness([0.0, 5.0, -5.0])).best_fitness == 3.0
    assert RefineConfig(fitness=levels_fitness([0.0, 5.0, -5.0], aggregate="product")
                        ).best_fitness == 1.0
    assert RefineConfig().best_fitness == 7.0  # the default: seven levels, summed
    assert RefineConfig(fitness=FitnessConfig()).best_fitness is None  # distance: unbounded


def test_levels_are_scenarios_on_their_terrains():
    flat, up = [s.terrain() for s in levels_fitness([0, 3.5]).scenarios]
    assert flat.kind == "flat" and (up.kind, up.slope_deg) == ("slope", 3.5)


def test_a_drawn_refinement_walks_each_iterations_draw_and_chooses_on_validation(
        tmp_path, start):
    fitness = FitnessConfig(draw=ScenarioDraw(count=2, slope_deg=[-5.0, 5.0]),
                            validation=[Scenario(slope_deg=2.0)], score="level",
                            aggregate="product", time_share=0.5)
    dut, result = run(tmp_path, "drawn", start, fitness=fitness, iterations=2)
    champion = load_genome_named(str(tmp_path / "drawn" / "champion.json"))
    assert champion.metadata["chosen_on"] == "validation"
    assert [t["slope_deg"] for t in champion.metadata["trials"]] == [2.0]
    # The oracle: the champion walked on the validation scenario by itself.
    value, _ = evaluate_task(FitnessTask(genome=champion.genome.to_dict(),
                                         controller="neuromodulated", duration=1.5,
                                         fitness=fitness, scenarios=(Scenario(slope_deg=2.0),),
                                         robot=champion.robot, numerics=champion.numerics))
    assert champion.metadata["fitness"] == value == result["best"]["fitness"]
    assert max(h["validation"] for h in result["history"]) == value
    # Each iteration walked its own draw: the last one's are in the details of its trials.
    assert dut.scenarios == tuple(fitness.draw.scenarios(5, 1))


def test_refined_genes_by_controller():
    # CMA-ES searches real genes only: the integer incline_source keeps the start's value.
    nm_genes = tuple(n for n in stage_genes(2) if n != "incline_source")
    assert refined_genes("all", "neuromodulated") == stage_genes(1) + nm_genes
    assert refined_genes("2", "neuromodulated") == nm_genes
    assert "signal" not in refined_genes("all", "monolithic")
    # The baseline refines the incline neuron's real genes too: it reads through it.
    assert set(refined_genes("all", "monolithic")) == set(stage_genes(1)) | {
        "tau_incline", "incline_offset", "w_e", "w_f"}
    # "gait": stage 1's genes but the gains a design choice turns on, held.
    gait = stage_genes(1)
    assert refined_genes("gait", "neuromodulated") == gait
    for design in ({"stance_feedback": 1}, {"stance_feedback": 1, "roll_feedback": 2},
                   {"pitch_feedback": 1}):
        assert refined_genes("gait", "neuromodulated", design) == gait
        assert len(refined_genes("1", "neuromodulated", design)) > len(gait)
    assert "stance_torso" in refined_genes("1", "neuromodulated", {"roll_feedback": 2})


def test_same_seed_same_history(tmp_path, start, reference):
    _, first = reference
    _, again = run(tmp_path, "again", start)
    assert strip_time(again["history"]) == strip_time(first["history"])
    assert again["best"]["genome"] == first["best"]["genome"]
    _, other = run(tmp_path, "other", start, seed=6)
    assert other["best"]["genome"] != first["best"]["genome"]


def test_outputs_and_candidates_on_the_chromosome_grid(tmp_path, start, reference):
    tmp, result = reference
    history = result["history"]
    assert [h["generation"] for h in history] == [0, 1, 2]
    assert all(h["evaluations"] <= 4 and h["best"] >= h["mean"] for h in history)
    assert all(0 < h["sigma"] for h in history)
    champion = load_genome_named(str(tmp / "ref" / "champion.json"))
    assert champion.metadata["fitness"] == result["best"]["fitness"]
    # The champion reproduces its fitness and is a chromosome of the GA's.
    names = refined_genes("all", "neuromodulated")
    assert quantize(champion.genome, names) == champion.genome
    fitness, _ = evaluate_task(FitnessTask(
        genome=champion.genome.to_dict(), controller="neuromodulated", duration=1.5,
        fitness=SMALL["fitness"], scenarios=tuple(SMALL["fitness"].scenarios),
        robot=champion.robot, numerics=champion.numerics))  # its start's own, recorded
    assert fitness == result["best"]["fitness"]
    # It differs from the start, in the searched genes only.
    start_values = start.genome.to_dict()
    changed = {k for k, v in champion.genome.to_dict().items() if v != start_values[k]}
    assert changed and changed <= set(names)


def test_genes_outside_the_set_keep_the_start(tmp_path, start):
    dut, result = run(tmp_path, "nm", start, genes="2", iterations=1)
    best = result["best"]["genome"]
    for name in stage_genes(1) + ("incline_source",):
        assert best[name] == getattr(start.genome, name)
    assert dut.names == tuple(n for n in stage_genes(2) if n != "incline_source")
    x = dut.to_unit(start.genome)
    assert np.all((0 <= x) & (x <= 1))
    # to_unit and genome() invert each other on the grid.
    assert dut.genome(x) == quantize(start.genome, dut.names)


def test_interrupted_and_resumed_equals_uninterrupted(tmp_path, start, reference):
    _, full = reference
    run(tmp_path, "split", start, iterations=2)
    state = read_checkpoint(tmp_path / "split")
    assert state["iteration"] == 1
    _, resumed = run(tmp_path, "split", start, resume=True)
    assert strip_time(resumed["history"]) == strip_time(full["history"])
    for key in ("fitness", "generation", "genome"):
        assert resumed["best"][key] == full["best"][key]
    with pytest.raises(ValueError, match="already holds a run"):
        run(tmp_path, "split", start)
    with pytest.raises(ValueError, match="another configuration"):
        run(tmp_path, "split", start, resume=True, sigma=0.1)
    other = GenomeFile(genome=start.genome.replace(tau_r=0.05), controller="neuromodulated")
    with pytest.raises(ValueError, match="another start genome"):
        run(tmp_path, "split", other, resume=True)


def test_a_checkpoint_written_before_a_gene_was_retired_resumes(tmp_path, start, reference):
    """A checkpoint's best genome reads as a genome file's genes do: one retired since,
    at a value where it did nothing, is dropped, and the run resumes as it would have."""
    _, full = reference
    run(tmp_path, "old", start, iterations=2)
    path = tmp_path / "old" / "checkpoint.json"
    state = json.loads(path.read_text())
    state["best"]["genome"]["hip_vertical_share"] = 0.0  # retired with the blended frame
    path.write_text(json.dumps(state))
    _, resumed = run(tmp_path, "old", start, resume=True)
    assert strip_time(resumed["history"]) == strip_time(full["history"])
    assert resumed["best"]["genome"] == full["best"]["genome"]


def test_one_and_two_workers_equal(tmp_path, start, reference):
    _, serial = reference
    for workers in (1, 2):
        evaluator = LocalEvaluator(workers)
        try:
            _, result = run(tmp_path, f"w{workers}", start, evaluator)
        finally:
            evaluator.close()
        assert strip_time(result["history"]) == strip_time(serial["history"])


@pytest.mark.parametrize("change, message", [
    (dict(genes="3"), "genes must be one of"),
    (dict(sigma=0.0), "sigma must be in"),
    (dict(sigma=0.9), "sigma must be in"),
    (dict(popsize=3), "popsize must be >= 4"),
    (dict(iterations=0), "iterations must be >= 1"),
    (dict(fitness=levels_fitness([0.0, 40.0])), r"scenario slope_deg must be in \[-30, 30\]"),
    (dict(fitness=levels_fitness([float("nan")])), "scenario slope_deg must be in"),
    (dict(fitness=levels_fitness([0.0], time_share=1.0)), "time_share must be in"),
    (dict(fitness=levels_fitness([0.0], aggregate="median")), "unknown fitness aggregate"),
    (dict(duration=-1.0), "duration must be > 0"),
])
def test_bad_config_raises(change, message):
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(RefineConfig(), **change).validate()
