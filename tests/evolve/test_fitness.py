"""The fitness over scenarios (nmcpg_drake/evolve/fitness.py): scores, aggregates and draws
by hand, and an evolution whose scenarios are drawn anew each generation."""

import dataclasses
import json

import numpy as np
import pytest

from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.evolve.evaluation import FitnessTask, SerialEvaluator, evaluate_task
from nmcpg_drake.evolve.evolution import Evolution, EvolutionConfig, read_history
from nmcpg_drake.evolve.fitness import (FitnessConfig, Scenario, ScenarioDraw, step_agreement,
                                        sway_credit, trial_score)
from nmcpg_drake.model.genome import load_genome
from tests import REPO


def _trial(distance, time, recurrence=1.0, failed=False):
    return {"distance_m": distance, "sim_time_s": time, "fell": time < 10.0,
            "failed": failed, "recurrence": recurrence}


def test_trial_scores_by_hand():
    # The study's distance, never below 0.
    dut = FitnessConfig()
    assert dut.trial_score(_trial(2.5, 10.0), 10.0) == 2.5
    assert dut.trial_score(_trial(-0.4, 3.0), 10.0) == 0.0
    assert dut.trial_score(_trial(2.5, 10.0, failed=True), 10.0) == 0.0
    # Time x distance credit: (5 / 10) x (0.2 + 0.8 x 1.5 / 3) = 0.3; capped at 1.
    dut = FitnessConfig(score="level", pass_distance=3.0, time_share=0.2)
    assert dut.trial_score(_trial(1.5, 5.0), 10.0) == pytest.approx(0.3, rel=1e-15)
    assert dut.trial_score(_trial(9.0, 10.0), 10.0) == 1.0
    assert trial_score(-1.0, 5.0, 10.0, 3.0, 0.2) == pytest.approx(0.1, rel=1e-15)
    # Divided by 1 + P / scale: P = 0.02, scale 0.01 -> / 3.
    dut = FitnessConfig(recurrence_scale=0.01)
    assert dut.trial_score(_trial(3.0, 10.0, recurrence=0.02), 10.0) == pytest.approx(1.0)


def test_the_walk_score_is_the_level_score_times_the_walk_credit():
    walk = dict(_trial(1.5, 5.0), flight_share=0.05, step_length_m=0.3)
    level = FitnessConfig(score="level", pass_distance=3.0)
    dut = FitnessConfig(score="walk", pass_distance=3.0)
    assert dut.bounded
    assert dut.trial_score(walk, 10.0) == level.trial_score(walk, 10.0) == 0.25
    # A hop-shuffle: flight 0.325 and 12.5-cm steps, credit 0.5 x 0.5; 7-cm steps, none.
    shuffle = dict(walk, flight_share=0.325, step_length_m=0.125)
    assert dut.trial_score(dict(walk, step_length_m=0.07), 10.0) == 0.0
    assert dut.trial_score(shuffle, 10.0) == pytest.approx(0.25 * 0.25)
    assert dut.trial_score(dict(walk, failed=True), 10.0) == 0.0
    # In 3D also times the heading credit: full within 20 deg, half at 55, none from 90.
    for drift, credit in ((0.0, 1.0), (20.0, 1.0), (55.0, 0.5), (90.0, 0.0), (120.0, 0.0)):
        assert dut.trial_score(dict(walk, heading_drift_deg=drift), 10.0) == (
            pytest.approx(0.25 * credit))
    assert not FitnessConfig(score="distance").bounded


def test_aggregates_and_early_decision_by_hand():
    scores = [0.5, 0.2, 0.8]
    expected = {"product": 0.08, "mean": 0.5, "sum": 1.5, "min": 0.2}
    for aggregate, value in expected.items():
        assert FitnessConfig(aggregate=aggregate).combine(scores) == pytest.approx(value)
    assert FitnessConfig(aggregate="product").decided_early(0.0)
    assert FitnessConfig(aggregate="min").decided_early(0.0)
    assert not FitnessConfig(aggregate="mean").decided_early(0.0)
    assert not FitnessConfig(aggregate="product").decided_early(0.1)


def test_the_step_agreement_by_hand():
    """Full credit while the distances differ by at most the tolerance x the reference's
    (at least pass_distance), none at twice it; only the scaled scenarios are scaled, each
    by its own reference, and a failed trial agrees with nothing."""
    reference = _trial(20.0, 10.0)
    for distance, credit in ((20.0, 1.0), (21.0, 1.0), (19.0, 1.0), (18.5, 0.5),
                             (22.0, 0.0), (10.0, 0.0)):
        assert step_agreement(_trial(distance, 10.0), reference, 0.05, 6.0) == (
            pytest.approx(credit, abs=1e-12))
    # A short reference: the share is of pass_distance, 0.45 / 6 = 0.075 -> 0.5.
    assert step_agreement(_trial(1.45, 10.0), _trial(1.0, 10.0), 0.05, 6.0) == (
        pytest.approx(0.5))
    assert step_agreement(_trial(20.0, 10.0, failed=True), reference, 0.05, 6.0) == 0.0
    assert step_agreement(reference, _trial(20.0, 10.0, failed=True), 0.05, 6.0) == 0.0
    scenarios = [Scenario(speed=0.25), Scenario(speed=0.3), Scenario(speed=0.3, step_scale=0.5),
                 Scenario(speed=0.25, step_scale=0.25)]
    trials = [_trial(10.0, 10.0), _trial(20.0, 10.0), _trial(18.5, 10.0), _trial(10.0, 10.0)]
    dut = FitnessConfig(step_agreement=0.05, scenarios=scenarios)
    dut.validate()
    assert dut.agreed(scenarios, trials, [0.9, 0.8, 0.7, 0.6]) == pytest.approx(
        [0.9, 0.8, 0.35, 0.6])
    assert [t.get("step_agreement") for t in trials] == pytest.approx([None, None, 0.5, 1.0])
    # Off, or the reference not walked (a product decided early): the scores as they were.
    assert FitnessConfig().agreed(scenarios, trials, [0.9, 0.8, 0.7, 0.6]) == [0.9, 0.8, 0.7,
                                                                                0.6]
    assert dut.agreed(scenarios[2:], trials[2:3], [0.7]) == [0.7]


def test_the_sway_credit_by_hand():
    """Full credit while the sway's period is within the tolerance x the stride's, none at
    twice it; none without a sway or a stride on the floating base, full on the planar
    one; through trial_score, each score times it."""
    walk = dict(_trial(9.0, 10.0), roll_amplitude_deg=8.0, stride_period_s=0.4)
    for sway, credit in ((0.4, 1.0), (0.42, 1.0), (0.38, 1.0), (0.43, 0.5), (0.37, 0.5),
                         (0.44, 0.0), (1.9, 0.0), (None, 0.0)):
        assert sway_credit(dict(walk, sway_period_s=sway), 0.05) == pytest.approx(
            credit, abs=1e-12)
    assert sway_credit(dict(walk, sway_period_s=0.4, stride_period_s=None), 0.05) == 0.0
    assert sway_credit(_trial(9.0, 10.0), 0.05) == 1.0  # the planar base: no roll
    dut = FitnessConfig(score="level", pass_distance=3.0, sway_agreement=0.05)
    assert dut.trial_score(dict(walk, sway_period_s=0.43), 10.0) == pytest.approx(0.5)
    assert FitnessConfig(score="level", pass_distance=3.0).trial_score(
        dict(walk, sway_period_s=0.43), 10.0) == 1.0


def test_a_draw_is_fixed_by_seed_and_generation_and_within_its_ranges():
    dut = ScenarioDraw(count=50, slope_deg=[-5.0, 5.0], speed=[0.25, 0.35],
                       step_angle=[0.15, 0.25])
    first = dut.scenarios(7, 3)
    assert first == dut.scenarios(7, 3)  # a resume draws the same
    assert first != dut.scenarios(7, 4) and first != dut.scenarios(8, 3)
    slopes = np.array([s.slope_deg for s in first])
    assert list(np.abs(slopes)) == sorted(np.abs(slopes), reverse=True)  # steepest first
    assert -5.0 <= slopes.min() < -2.0 and 2.0 < slopes.max() <= 5.0
    for s in first:
        assert 0.25 <= s.speed <= 0.35 and 0.15 <= s.step_angle <= 0.25
        s.validate()
    assert ScenarioDraw().scenarios(7, 3) == []
    # Fixed scenarios first, then the draw; the stage's own only with neither.
    two = dataclasses.replace(dut, count=2)
    fitness = FitnessConfig(scenarios=[Scenario(slope_deg=1.0)], draw=two,
                            validation=[Scenario()])
    assert fitness.generation_scenarios(2, 7, 3) == (Scenario(slope_deg=1.0),
                                                     *two.scenarios(7, 3))
    drawn_only = dataclasses.replace(fitness, scenarios=[])
    assert len(drawn_only.generation_scenarios(2, 7, 3)) == 2


def test_bad_fitness_raises_a_clear_error():
    cases = [(FitnessConfig(score="time"), "unknown fitness score 'time'"),
             (FitnessConfig(aggregate="median"), "unknown fitness aggregate 'median'"),
             (FitnessConfig(draw=ScenarioDraw(count=3)), "needs validation scenarios"),
             (FitnessConfig(draw=ScenarioDraw(count=-1)), "draw count must be >= 0"),
             (FitnessConfig(draw=ScenarioDraw(slope_deg=[2.0, -2.0])),
              r"draw slope_deg must be \[low, high\]"),
             (FitnessConfig(draw=ScenarioDraw(speed=[0.1, 3.0])),
              r"scenario speed must be in \[0, 2\] m/s"),
             (FitnessConfig(scenarios=[Scenario(step_angle=0.0)]),
              r"scenario step_angle must be in \(0, 0.5\]"),
             (FitnessConfig(validation=[Scenario(push_force=900.0)]),
              r"scenario push_force must be in \[-500, 500\] N"),
             (FitnessConfig(time_share=0.5), "time_share applies to the level score only"),
             (FitnessConfig(score="level", time_share=1.0), r"time_share must be in \[0, 1\)"),
             (FitnessConfig(score="level", pass_distance=0.0), "pass_distance must be > 0"),
             (FitnessConfig(stall_window=-1.0), "stall_window must be >= 0 s"),
             (FitnessConfig(step_agreement=0.6), r"step_agreement must be in \[0, 0.5\]"),
             (FitnessConfig(sway_agreement=-0.1), r"sway_agreement must be in \[0, 0.5\]"),
             (FitnessConfig(step_agreement=0.05, scenarios=[Scenario(speed=0.3),
                                                            Scenario(speed=0.25,
                                                                     step_scale=0.5)]),
              "the scenario at step_scale 0.5 has no reference"),
             (FitnessConfig(step_agreement=0.05, scenarios=[Scenario()],
                            validation=[Scenario(step_scale=0.25)]),
              "the validation scenario at step_scale 0.25 has no reference")]
    for dut, message in cases:
        with pytest.raises(ValueError, match=message):
            dut.validate()


def test_a_course_scenario_walks_its_stretches():
    from nmcpg_drake.evolve.evaluation import trial_runner
    from nmcpg_drake.model.genome import Genome
    from nmcpg_drake.model.terrain import TerrainConfig
    from nmcpg_drake.trial import TrialConfig
    dut = Scenario(segments=[[1.0, -5.0], [2.0, 5.0]], speed=0.25)
    dut.validate()
    assert dut.terrain() == TerrainConfig(kind="compound", segments=[(1.0, -5.0), (2.0, 5.0)])
    assert Scenario(slope_deg=3.0).terrain() == TerrainConfig(kind="slope", slope_deg=3.0)
    assert dut.label()["segments"] == [[1.0, -5.0], [2.0, 5.0]]
    assert "segments" not in Scenario().label()
    # Oracle: the same genome and start walked on that compound terrain directly.
    genome = Genome().to_dict()
    fitness, details = evaluate_task(FitnessTask(robot=RobotConfig(), numerics=Numerics(), 
        genome=genome, controller="neuromodulated", duration=2.0,
        fitness=FitnessConfig(), scenarios=(dut,)))
    direct = trial_runner("neuromodulated", dut.terrain(), RobotConfig(), Numerics()).run(
        Genome(**genome), TrialConfig(duration=2.0, forward_velocity=0.25)).summary()
    assert details["trials"][0]["terrain"] == "compound"
    assert details["trials"][0]["distance_m"] == direct["distance_m"]
    assert fitness == max(0.0, direct["distance_m"])
    for segments, message in (([[1.0]], r"\[length m, angle deg\] pairs"),
                              ([[0.0, 5.0]], "stretch length must be > 0"),
                              ([[1.0, 50.0]], "scenario segments: ")):
        with pytest.raises(ValueError, match=message):
            Scenario(segments=segments).validate()


def test_a_drawn_evolution_walks_each_generations_draw_and_chooses_on_validation(tmp_path):
    fitness = FitnessConfig(draw=ScenarioDraw(count=2, slope_deg=[-3.0, 3.0],
                                              speed=[0.25, 0.35]),
                            validation=[Scenario(slope_deg=1.0), Scenario(speed=0.25)],
                            score="level", aggregate="mean", pass_distance=0.2)
    config = EvolutionConfig(population=6, generations=3, duration=1.0, seed=5, elite=2,
                             fitness=fitness)
    result = Evolution(config, out_dir=tmp_path / "drawn", evaluator=SerialEvaluator()
                       ).run(progress=False)
    state = json.loads((tmp_path / "drawn" / "checkpoint.json").read_text())
    history = read_history(tmp_path / "drawn" / "history.csv")
    champion = load_genome(tmp_path / "drawn" / "champion.json")
    # The last population's fitness is its generation's draw's, walked afresh (no value
    # cached from another draw): the oracle evaluates each on that draw.
    dut = Evolution(config, out_dir=tmp_path / "other", evaluator=SerialEvaluator())
    dut.begin_generation(2)
    assert list(dut.scenarios) == fitness.draw.scenarios(5, 2) != fitness.draw.scenarios(5, 1)
    for bits, value in zip(state["population"][:3], state["fitness"][:3]):
        ind = np.array([c == "1" for c in bits], dtype=np.uint8)
        assert evaluate_task(dut._task(ind))[0] == value
    # The champion is the best on the validation scenarios, and its metadata says so.
    validation = FitnessTask(robot=RobotConfig(), numerics=Numerics(), genome=champion.genome.to_dict(), controller="neuromodulated",
                             duration=1.0, fitness=fitness, scenarios=tuple(fitness.validation))
    value, details = evaluate_task(validation)
    assert champion.metadata["fitness"] == result["best"]["fitness"] == value
    assert champion.metadata["chosen_on"] == "validation"
    assert [(t["slope_deg"], t["start_speed"]) for t in champion.metadata["trials"]] == [
        (1.0, 0.3), (0.0, 0.25)]
    assert max(row["validation"] for row in history) == value


def test_a_stall_window_ends_the_fitness_trials_of_a_robot_that_stands():
    """The fitness's stall window reaches each scenario's trial: the long-foot stander's
    level score falls with its time walked (its trials end at the stall, the oracle a trial
    runner told the same), while without the window it stands the whole duration."""
    from nmcpg_drake.evolve.evaluation import trial_runner
    stander = load_genome(REPO / "tests/data/long_foot_stander.json")
    scenario = Scenario(speed=0.3)
    fitness = dict(score="level", pass_distance=6.0, time_share=0.05)
    scores = {}
    for window in (0.0, 3.0):
        task = FitnessTask(robot=stander.robot, numerics=stander.numerics, genome=stander.genome.to_dict(),
                           controller=stander.controller, duration=12.0,
                           fitness=FitnessConfig(stall_window=window, **fitness),
                           scenarios=(scenario,))
        scores[window], details = evaluate_task(task)
        direct = trial_runner(stander.controller, scenario.terrain(), stander.robot, stander.numerics).run(
            stander.genome, scenario.trial(12.0, window))
        assert details["trials"][0]["sim_time_s"] == direct.sim_time_s
        assert details["trials"][0]["stalled"] == direct.stalled == (window > 0)
    assert 0 < scores[3.0] < scores[0.0]


def test_the_step_agreement_scales_the_finer_steps_walk_in_an_evaluation():
    """Through evaluate_task: the same trials as without the agreement (a trial is
    deterministic), the walk at the run's step scored as it was and the walk at half of it
    times the credit its two distances give by hand (the tolerance set to two thirds of
    their measured difference, so 0.5)."""
    walker = load_genome(REPO / "tests/data/walker.json")
    scenarios = (Scenario(), Scenario(step_scale=0.5))
    fitness = dict(score="distance", aggregate="sum", pass_distance=0.1)
    task = FitnessTask(robot=walker.robot, numerics=walker.numerics,
                       genome=walker.genome.to_dict(), controller=walker.controller,
                       duration=2.0, fitness=FitnessConfig(**fitness), scenarios=scenarios)
    _, plain = evaluate_task(task)
    h, half = (trial["distance_m"] for trial in plain["trials"])
    share = abs(half - h) / max(h, 0.1)
    assert share > 0  # the two steps walk measurably apart in 2 s
    agreed = dataclasses.replace(task, fitness=FitnessConfig(step_agreement=share / 1.5,
                                                             **fitness))
    value, details = evaluate_task(agreed)
    assert [t["distance_m"] for t in details["trials"]] == [h, half]
    np.testing.assert_allclose(details["scores"], [h, 0.5 * half], rtol=1e-12)
    assert value == pytest.approx(h + 0.5 * half, rel=1e-12)
    assert details["trials"][1]["step_agreement"] == pytest.approx(0.5, rel=1e-12)
