"""Racing: a generation evaluated only as far as the GA's choices need (ours).

The GA's next generation depends on this one's fitness through its choices alone: the
elites (the ``elite`` best, in order) and each tournament's winner. Which individuals each
tournament compares, and every crossover and mutation draw, do not depend on fitness, so
they are drawn first, on a copy of the generator (:meth:`Evolution.selection_plan`), and
only what decides those choices is evaluated.

A level fitness (every scenario, a start and a level, scores a bounded ``trial_score`` in
[0, 1]; the scores summed or multiplied per start, the mean over starts) gives an
individual walked on some of its scenarios an interval of the fitness it can still have
(``evaluation.level_start_values``): a start whose product has a zero is decided at once.
Racing walks scenarios in rounds, each round those of every individual whose interval
still leaves a choice open, until every choice is decided:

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

A round walks, for each undecided individual, its next level at every start not yet
decided: levels in the order the fitness lists them, so list the most discriminating
first (the one most individuals fail: e.g. ``levels: [5, -5, 0]``, uphill first, where
most gaits make no headway and score 0). A level walked at every start at once keeps the
workers busy, and costs nothing extra: the mean over starts needs each start decided.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .evaluation import level_fitness, level_start_values


@dataclasses.dataclass
class RaceResult:
    values: np.ndarray  # fitness of each individual: exact, or its upper bound
    exact: np.ndarray  # bool, the value is the individual's full fitness
    details: list  # per individual: full details where exact, else the partial trials
    trials: int  # trials walked
    trials_full: int  # trials a full evaluation walks (the individuals not cached)


def _bounds(task, trials) -> tuple[float, bool]:
    """The upper bound of an individual's fitness, and whether its fitness is decided
    (every start's interval closed: a mean of intervals can round to a point while one of
    them is still open, so each start is checked)."""
    lows, highs = level_start_values(task, trials)
    return float(np.mean(highs)), lows == highs


def _next_level(task, walked) -> tuple:
    """The scenarios of an individual's next round: its first level (in the task's order)
    not yet walked at every start, at each start not yet decided (a product's zero)."""
    lows, highs = level_start_values(task, walked)
    decided = {s for s, (low, high) in enumerate(zip(lows, highs)) if low == high}
    for k in range(len(task.terrains)):
        keys = tuple((s, k) for s in range(len(task.starts))
                     if s not in decided and (s, k) not in walked)
        if keys:
            return keys
    raise AssertionError("an undecided individual has a scenario left")


def race(evaluator, tasks: list, *, tournaments: list, elite: int,
         known: dict | None = None) -> RaceResult:
    """Evaluates ``tasks`` (level-fitness FitnessTasks, one per individual) as far as the
    choices need: ``elite`` (>= 1: the best is always decided) best in order, and the
    winner of each of ``tournaments`` (lists of individual indices). ``known``: index ->
    (fitness, details) already known exactly (the cache)."""
    n = len(tasks)
    known = dict(known or {})
    walked = [dict() for _ in range(n)]  # (start, level) -> trial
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
            chosen = _next_level(tasks[i], walked[i])
            batch.append(dataclasses.replace(tasks[i], only=chosen))
            chosen_keys.append((i, chosen))
        for (i, chosen), (_, partial) in zip(chosen_keys, evaluator.map(batch)):
            task = tasks[i]
            for key, trial in zip(chosen, partial["trials"]):
                walked[i][key] = trial
            trials += len(chosen)
            high[i], decided = _bounds(task, walked[i])
            if decided:
                high[i], details[i] = level_fitness(task, walked[i])
                exact[i] = True
    for i in range(n):
        if details[i] is None:
            details[i] = {"trials": [walked[i][key] for key in tasks[i].scenarios
                                     if key in walked[i]], "partial": True}
    return RaceResult(values=high.copy(), exact=exact, details=details, trials=trials,
                      trials_full=trials_full)
