"""Racing (nmcpg_drake/evolve/racing.py): the GA's choices identical to a full evaluation."""

import dataclasses
import json

import numpy as np
import pytest

from nmcpg_drake.evolve.evaluation import (FitnessTask, SerialEvaluator, evaluate_task,
                                           fitness_of_trials)
from nmcpg_drake.evolve.evolution import Evolution, EvolutionConfig, read_history
from nmcpg_drake.evolve.fitness import FitnessConfig, Scenario
from nmcpg_drake.evolve.racing import race
from nmcpg_drake.model.genome import Genome

# Flat ground and +-5 deg from two starts, the level score (time share 0.5), the product.
LEVEL_FITNESS = FitnessConfig(score="level", aggregate="product", pass_distance=0.2,
                              time_share=0.5)
LEVEL_TASK = FitnessTask(genome=Genome().to_dict(), controller="neuromodulated",
                         duration=1.0, fitness=LEVEL_FITNESS,
                         scenarios=tuple(Scenario(slope_deg=d, speed=v) for d in (0.0, 5.0, -5.0)
                                         for v in (0.25, 0.35)))


def _trial(distance, time, failed=False):
    return {"distance_m": distance, "sim_time_s": time, "fell": time < 1.0, "failed": failed}


def test_level_bounds_by_hand():
    task = LEVEL_TASK  # scores: (t / 1 s) x (0.5 + 0.5 x min(1, d / 0.2 m))
    trials = {0: _trial(0.1, 1.0),  # 1 x (0.5 + 0.25) = 0.75
              1: _trial(0.4, 0.5),  # 0.5 x 1 = 0.5
              4: _trial(-0.3, 0.2)}  # 0.2 x 0.5 = 0.1
    scores = [task.fitness.trial_score(t, 1.0) for t in trials.values()]
    np.testing.assert_allclose(scores, [0.75, 0.5, 0.1])
    # Three of six walked: the product lies in [0, 0.75 x 0.5 x 0.1].
    np.testing.assert_allclose(task.fitness.bounds(scores, 3), [0.0, 0.0375])
    # A failure scores 0: the product is decided.
    assert task.fitness.trial_score(_trial(0.0, 1.0, failed=True), 1.0) == 0.0
    np.testing.assert_allclose(task.fitness.bounds(scores + [0.0], 2), [0.0, 0.0])
    # Summed: each unwalked scenario adds [0, 1]; the mean of six; the minimum.
    for aggregate, low, high in (("sum", 1.35, 4.35), ("mean", 1.35 / 6, 4.35 / 6),
                                 ("min", 0.0, 0.1)):
        fitness = dataclasses.replace(LEVEL_FITNESS, aggregate=aggregate)
        np.testing.assert_allclose(fitness.bounds(scores, 3), [low, high])
    summed = dataclasses.replace(task, fitness=dataclasses.replace(LEVEL_FITNESS,
                                                                   aggregate="sum"))
    with pytest.raises(ValueError, match="not yet decided"):
        fitness_of_trials(summed, trials)
    with pytest.raises(ValueError, match="only a bounded"):
        FitnessConfig().bounds(scores, 1)


def _simulated(trials):
    """Trials without their wall-clock timings (the one thing two runs do not share)."""
    return [{k: v for k, v in t.items() if k not in ("wall_time_s", "real_time_factor")}
            for t in trials]


def test_a_scenario_subset_walks_the_same_trials_as_the_full_evaluation():
    fitness, details = evaluate_task(LEVEL_TASK)
    assert len(details["trials"]) == 6 and 0 <= fitness <= 1
    subset = dataclasses.replace(LEVEL_TASK, only=(5, 1))
    value, partial = evaluate_task(subset)
    assert np.isnan(value) and partial["scenarios"] == [5, 1]
    assert _simulated(partial["trials"]) == _simulated([details["trials"][5],
                                                         details["trials"][1]])
    # The canonical combination of the parts is the full evaluation, bit for bit.
    parts = {}
    for key in range(len(LEVEL_TASK.scenarios)):
        parts[key] = evaluate_task(dataclasses.replace(LEVEL_TASK, only=(key,)))[1]["trials"][0]
    combined, combined_details = fitness_of_trials(LEVEL_TASK, parts)
    assert combined == fitness
    assert combined_details["scores"] == details["scores"]
    # Each trial carries its scenario.
    assert [(t["slope_deg"], t["start_speed"]) for t in details["trials"]] == [
        (s.slope_deg, s.speed) for s in LEVEL_TASK.scenarios]
    assert _simulated(combined_details["trials"]) == _simulated(details["trials"])


def test_race_decides_the_best_and_each_tournament_exactly():
    rng = np.random.default_rng(3)
    tasks = []
    for _ in range(6):
        genome = Genome()
        values = {name: float(getattr(genome, name)) * rng.uniform(0.6, 1.4)
                  for name in ("tau_r", "w_hip_mutual", "p_hip")}
        tasks.append(dataclasses.replace(LEVEL_TASK, genome=dict(genome.to_dict(), **values)))
    full = [evaluate_task(task)[0] for task in tasks]
    tournaments = [[0, 1, 2], [3, 4, 5], [5, 0, 0]]
    result = race(SerialEvaluator(), tasks, tournaments=tournaments, elite=2)
    order = np.argsort(-np.array(full), kind="stable")
    for i in order[:2]:  # the two best are exact
        assert result.exact[i] and result.values[i] == full[i]
    for members in tournaments:
        winner = min(members, key=lambda i: (-full[i], i))
        assert min(members, key=lambda i: (-result.values[i], i)) == winner
        assert result.exact[winner]
    # Every value is the fitness or an upper bound of it.
    assert all(v >= f for v, f in zip(result.values, full))
    assert result.trials < result.trials_full == 36


RACED_FITNESS = FitnessConfig(
    scenarios=[Scenario(slope_deg=d, speed=v) for d in (5.0, -5.0, 0.0) for v in (0.25, 0.35)],
    score="level", aggregate="product", pass_distance=0.2)
# The same with three of its scenarios drawn anew each generation, and validation.
DRAWN_FITNESS = dataclasses.replace(
    RACED_FITNESS, scenarios=RACED_FITNESS.scenarios[:3],
    draw=dataclasses.replace(RACED_FITNESS.draw, count=3, slope_deg=[-5.0, 5.0],
                             speed=[0.25, 0.35]),
    validation=[Scenario(slope_deg=2.0), Scenario(slope_deg=-2.0)])


def _evolution(tmp_path, name, *, race, generations=3, fitness=RACED_FITNESS):
    config = EvolutionConfig(stage="1", population=8, generations=generations, seed=4,
                             duration=1.0, elite=2, fitness=fitness)
    return Evolution(config, out_dir=tmp_path / name, evaluator=SerialEvaluator(), race=race)


@pytest.mark.parametrize("fitness", [RACED_FITNESS, DRAWN_FITNESS], ids=["fixed", "drawn"])
def test_a_raced_run_makes_the_choices_of_a_full_one(tmp_path, fitness):
    full = _evolution(tmp_path, "full", race=False, fitness=fitness)
    raced = _evolution(tmp_path, "raced", race=True, fitness=fitness)
    full_result = full.run(progress=False)
    raced_result = raced.run(progress=False)
    # The same elites and parents each generation, so the same populations.
    assert raced.selections == full.selections and len(full.selections) == 2
    full_state = json.loads((tmp_path / "full" / "checkpoint.json").read_text())
    raced_state = json.loads((tmp_path / "raced" / "checkpoint.json").read_text())
    assert raced_state["population"] == full_state["population"]
    assert raced_result["best"]["bits"] == full_result["best"]["bits"]
    assert raced_result["best"]["fitness"] == full_result["best"]["fitness"]
    full_history = read_history(tmp_path / "full" / "history.csv")
    raced_history = read_history(tmp_path / "raced" / "history.csv")
    assert [r["best"] for r in raced_history] == [r["best"] for r in full_history]
    # Racing skipped trials, and said how many.
    assert sum(r["trials_skipped"] for r in raced_history) > 0
    assert all(r["trials"] + r["trials_skipped"] <= 8 * 6 for r in raced_history)
    # Exact values agree with the full run's; the others are upper bounds of them.
    for value, exact, true in zip(raced_state["fitness"], raced_state["exact"],
                                  full_state["fitness"]):
        assert value == true if exact else value >= true
    champion = json.loads((tmp_path / "raced" / "champion.json").read_text())
    full_champion = json.loads((tmp_path / "full" / "champion.json").read_text())
    assert champion["parameters"] == full_champion["parameters"]
    assert champion["metadata"]["fitness"] == full_champion["metadata"]["fitness"]
    # Its trials are those its fitness needed (a product's zero stops it), each one
    # the full run's.
    full_trials = _simulated(full_champion["metadata"]["trials"])
    assert all(t in full_trials for t in _simulated(champion["metadata"]["trials"]))


@pytest.mark.parametrize("fitness", [RACED_FITNESS, DRAWN_FITNESS], ids=["fixed", "drawn"])
def test_a_raced_run_resumes_as_if_it_had_not_stopped(tmp_path, fitness):
    straight = _evolution(tmp_path, "straight", race=True, fitness=fitness)
    straight.run(progress=False)
    _evolution(tmp_path, "resumed", race=True, generations=2, fitness=fitness).run(
        progress=False)
    resumed = _evolution(tmp_path, "resumed", race=True, fitness=fitness)
    resumed.run(resume=True, progress=False)
    a = json.loads((tmp_path / "straight" / "checkpoint.json").read_text())
    b = json.loads((tmp_path / "resumed" / "checkpoint.json").read_text())
    assert a["population"] == b["population"] and a["best"]["bits"] == b["best"]["bits"]
    assert [r["best"] for r in a["history"]] == [r["best"] for r in b["history"]]
