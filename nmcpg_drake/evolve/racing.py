"""Racing: a generation evaluated only as far as the GA's choices need (ours).

The GA's next generation depends on this one's fitness through its choices alone: the
elites (the ``elite`` best, in order) and each tournament's winner. Which individuals each
tournament compares, and every crossover and mutation draw, do not depend on fitness, so
they are drawn first, on a copy of the generator (:meth:`Evolution.selection_plan`), and
only what decides those choices is evaluated.

A fitness of bounded scores (the "level" score: every scenario scores in [0, 1]; the scores
aggregated by product, mean, sum or minimum) gives an individual walked on some of its
scenarios an interval of the fitness it can still have (``FitnessConfig.bounds``): a
product's zero decides it at once. Racing walks scenarios in rounds, in each round the next
scenario of every individual whose interval still leaves a choice open, until every choice
is decided:

* the elites: the individuals of the highest upper bound are the next elites once their
  fitness is exact, since no other can then rank above them (ties among exact values the
  GA breaks itself, as in a full evaluation);
* a tournament: its members of the highest upper bound, once exact, hold the winner.

So the elites, the tournament winners, the next population and the champion are those of
a full evaluation (``tests/evolve/test_racing.py`` checks it on a seeded run). The
fitness of an individual left undecided is its upper bound: selection from those values
makes the same choices, so a checkpoint holds them (with which are exact) and a resume
continues identically. A history's ``mean`` and ``std`` are then over those values, not
over full fitnesses; its ``best`` is exact.

A round walks each undecided individual's next scenario, in the order the fitness lists
them, so list the most discriminating first (the one most individuals fail: e.g. +5 deg
before flat ground, where most gaits make no headway and score 0); a draw is listed
steepest first.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .evaluation import fitness_bounds, fitness_of_trials


@dataclasses.dataclass
class RaceResult:
    values: np.ndarray  # fitness of each individual: exact, or its upper bound
    exact: np.ndarray  # bool, the value is the individual's full fitness
    details: list  # per individual: full details where exact, else the partial trials
    trials: int  # trials walked
    trials_full: int  # every scenario of every individual not cached


def _bounds(task, trials) -> tuple[float, bool]:
    """The upper bound of an individual's fitness, and whether its fitness is decided."""
    low, high, _, _ = fitness_bounds(task, trials)
    return high, low == high


def _next_scenario(task, walked) -> int:
    """The index of an individual's first scenario (in the task's order) not walked."""
    return next(i for i in range(len(task.scenarios)) if i not in walked)


def race(evaluator, tasks: list, *, tournaments: list, elite: int,
         known: dict | None = None) -> RaceResult:
    """Evaluates ``tasks`` (FitnessTasks of a bounded score, one per individual) as far as the
    choices need: ``elite`` (>= 1: the best is always decided) best in order, and the
    winner of each of ``tournaments`` (lists of individual indices). ``known``: index ->
    (fitness, details) already known exactly (the cache)."""
    n = len(tasks)
    known = dict(known or {})
    walked = [dict() for _ in range(n)]  # scenario index -> trial
    high = np.full(n, np.inf)
    exact = np.zeros(n, dtype=bool)
    details: list = [None] * n
    for i, (fitness, detail) in known.items():
        high[i] = fitness
        exact[i], details[i] = True, detail
    for i in range(n):
        if not exact[i]:
            high[i], _ = _bounds(tasks[i], {})
    trials = 0
    trials_full = sum(len(tasks[i].scenarios) for i in range(n) if i not in known)

    def top(members) -> tuple[list, int | None]:
        """The members of the highest upper bound, and the first of them not exact (None:
        they are all exact, so they rank first whatever the others' fitness)."""
        best = max(high[i] for i in members)
        leaders = sorted(set(i for i in members if high[i] == best))
        return leaders, next((i for i in leaders if not exact[i]), None)

    def undecided() -> list:
        need = set()
        remaining, ranked = set(range(n)), 0
        while ranked < min(max(elite, 1), n):
            leaders, open_ = top(remaining)
            if open_ is not None:
                need.add(open_)
                break
            remaining -= set(leaders)
            ranked += len(leaders)
        for members in tournaments:
            _, open_ = top(members)
            if open_ is not None:
                need.add(open_)
        return sorted(need)

    while True:
        need = undecided()
        if not need:
            break
        batch, chosen_keys = [], []
        for i in need:
            chosen = (_next_scenario(tasks[i], walked[i]),)
            batch.append(dataclasses.replace(tasks[i], only=chosen))
            chosen_keys.append((i, chosen))
        for (i, chosen), (_, partial) in zip(chosen_keys, evaluator.map(batch)):
            task = tasks[i]
            for key, trial in zip(chosen, partial["trials"]):
                walked[i][key] = trial
            trials += len(chosen)
            high[i], decided = _bounds(task, walked[i])
            if decided:
                high[i], details[i] = fitness_of_trials(task, walked[i])
                exact[i] = True
    for i in range(n):
        if details[i] is None:
            details[i] = {"trials": [walked[i][k] for k in sorted(walked[i])],
                          "partial": True}
    return RaceResult(values=high.copy(), exact=exact, details=details, trials=trials,
                      trials_full=trials_full)
