"""Fitness over scenarios: one abstraction for every fitness a run or a refinement uses.

A *scenario* is what one trial walks: a terrain (a uniform slope, 0 deg being flat ground,
or a course of stretches such as the compound course), a start (forward speed and hip
split) and an optional push. A *fitness* is a set of
scenarios, a score per trial and an aggregate of the scores (:class:`FitnessConfig`):

* scenarios: ``scenarios``, walked by every individual of every generation, and
  ``draw.count`` more drawn anew each generation from ``draw``'s ranges: one draw for the
  whole generation, made from the run's seed and the generation's number (so a resume
  draws the same), the steepest first. With neither, the stage's own: the study's flat
  ground for stage 1, +5 and -5 deg for stage 2 and the monolithic baseline.
* score: ``"distance"``, the metres walked (the study's D, >= 0), ``"level"``,
  :func:`trial_score` in [0, 1] (time walked x distance credit), or ``"walk"``, the level
  score times the trial's ``gait.walk_credit`` (1 for a walk; less for a hop or a
  shuffle, which a distance alone cannot tell from a walk; out of the sagittal plane
  also times the heading credit, :func:`heading_credit`: 1 for a walk that keeps its
  heading within ``HEADING_KEPT_DEG``, down linearly to 0 at ``HEADING_LOST_DEG``). Any is
  divided by
  1 + P / ``recurrence_scale`` when that is > 0, P the trial's recurrence error (0: a
  periodic walk, 1: a fall). A simulation that failed scores 0.
* step agreement: with ``step_agreement`` a > 0, a scenario walked at a ``step_scale``
  below 1 also scores times its distance's agreement with its reference, the first
  scenario alike but at the run's own step (:func:`step_agreement`: 1 while the two
  distances differ by at most a x the reference's, down linearly to 0 at 2a), so that a
  walk the integrator makes at h/4, not the walk at h, earns nothing.
* sway agreement: with ``sway_agreement`` a > 0, every trial also scores times how well
  its torso's roll keeps step with its stride (:func:`sway_credit`: 1 while the sway's
  period is within a x the stride's, down linearly to 0 at 2a; 1 on the planar base,
  which cannot roll), so that a walk whose torso wobbles slowly while it steps, not once
  a stride as the study's does, earns less.
* aggregate: ``"product"`` (the study's D_up x D_down), ``"mean"``, ``"sum"`` or ``"min"``.
* validation: scenarios the champion is chosen on. Fitness values on different draws
  are not comparable, so a fitness with a draw needs them: each generation's elites are
  walked on them, scored and aggregated alike, and the champion is the best there.

The study's stage-1 fitness is the default (``FitnessConfig()`` on stage 1: flat ground,
distance, product), its stage-2 fitness the default on stage 2.
"""

import dataclasses
import math

import numpy as np

from ..gait import walk_credit
from ..model.terrain import Terrain, TerrainConfig, slope_terrain

SCORES = ("distance", "level", "walk")
HEADING_KEPT_DEG = 20.0  # deg, the heading credit is 1 within this (#34)
HEADING_LOST_DEG = 90.0  # deg, and 0 beyond this
AGGREGATES = {"product": math.prod, "mean": lambda s: sum(s) / len(s), "sum": sum, "min": min}
MAX_SLOPE_DEG = 30.0  # deg, the steepest scenario
MAX_START_SPEED = 2.0  # m/s
STUDY_SLOPE_DEG = 5.0  # deg, the study's stage-2 slopes
_DRAW_STREAM = 0x5CE7A  # the draw's own random stream, apart from the GA's
_PHYSICS_DRAWS = ("friction", "mass_scale", "push_force")


@dataclasses.dataclass(kw_only=True)
class Scenario:
    """One trial's conditions."""

    slope_deg: float = 0.0  # deg, [-30, 30], uphill +; 0: flat ground
    segments: list[list[float]] = dataclasses.field(default_factory=list)  # a
    #                 course's stretches (length along the ground m > 0, angle deg, uphill
    #                 +), each [length, angle]; []: the uniform slope slope_deg
    speed: float = 0.3  # m/s, [0, 2], the start's forward speed (TrialConfig's default)
    step_angle: float = 0.2  # rad, (0, 0.5], the start's hip split (TrialConfig's default)
    push_force: float = 0.0  # N, [-500, 500], on the waist, + forward, over push_window
    #                          (PushConfig's, 4.05-4.8 s, by default); 0: no push
    push_window: list[float] = dataclasses.field(default_factory=list)  # s, [start, end];
    #                          []: PushConfig's
    friction: float = 1.0  # 1, (0, 3], the terrain's Coulomb friction
    mass_scale: float = 1.0  # 1, [0.5, 2], every link's mass times this
    step_scale: float = 1.0  # 1, (0, 1], the plant step times this (1: the run's own)
    contact_approximation: str = ""  # Drake's, biped.CONTACT_APPROXIMATIONS; "": the run's

    def validate(self) -> None:
        # (field, low, high, unit, low open)
        checks = (("slope_deg", -MAX_SLOPE_DEG, MAX_SLOPE_DEG, "deg", False),
                  ("speed", 0.0, MAX_START_SPEED, "m/s", False),
                  ("push_force", -500.0, 500.0, "N", False),
                  ("step_angle", 0.0, 0.5, "rad", True),
                  ("friction", 0.0, 3.0, "", True),
                  ("mass_scale", 0.5, 2.0, "", False),
                  ("step_scale", 0.0, 1.0, "", True))
        for name, lo, hi, unit, lo_open in checks:
            value = getattr(self, name)
            if not (math.isfinite(value) and (lo < value if lo_open else lo <= value)
                    and value <= hi):
                raise ValueError(f"scenario {name} must be in {'(' if lo_open else '['}"
                                 f"{lo:g}, {hi:g}]{' ' + unit if unit else ''}, got {value}")
        from ..model.numerics import CONTACT_APPROXIMATIONS
        if self.contact_approximation not in ("",) + CONTACT_APPROXIMATIONS:
            raise ValueError(f"unknown scenario contact_approximation "
                             f"{self.contact_approximation!r}; choose one of "
                             f"{', '.join(CONTACT_APPROXIMATIONS)} (or '': the run's)")
        if self.push_window and not (len(self.push_window) == 2
                                     and 0 <= self.push_window[0] < self.push_window[1]):
            raise ValueError(f"scenario push_window must be [start, end] with 0 <= start < "
                             f"end s, got {list(self.push_window)}")
        if self.segments:
            if any(len(segment) != 2 for segment in self.segments):
                raise ValueError("scenario segments are [length m, angle deg] pairs, got "
                                 f"{[list(segment) for segment in self.segments]}")
            try:
                Terrain(segments=self.segments)
            except ValueError as e:
                raise ValueError(f"scenario segments: {e}") from None

    def terrain(self) -> TerrainConfig:
        if self.segments:
            terrain = TerrainConfig(kind="compound", segments=[
                (float(length), float(angle)) for length, angle in self.segments])
        else:
            terrain = slope_terrain(float(self.slope_deg))
        terrain.friction = float(self.friction)
        return terrain

    def numerics(self, base):
        """The numerics of this scenario's trial: ``base`` (a ``numerics.Numerics``) with
        its plant step scaled and its contact approximation replaced where the scenario
        says."""
        changes = {}
        if self.step_scale != 1.0:
            changes["time_step"] = base.plant.multibody.time_step * self.step_scale
        if self.contact_approximation:
            changes["discrete_contact_approximation"] = self.contact_approximation
        return base.with_plant(**changes) if changes else base

    def trial(self, duration: float, stall_window: float = 0.0):
        """This scenario's ``TrialConfig`` (its start, push and masses) for ``duration``,
        ended by a stall in ``stall_window`` s (0: never)."""
        from ..trial import PushConfig, TrialConfig
        push = None
        if self.push_force:
            push = (PushConfig(force=self.push_force, start=self.push_window[0],
                               end=self.push_window[1]) if self.push_window
                    else PushConfig(force=self.push_force))
        return TrialConfig(duration=duration, forward_velocity=self.speed,
                           step_angle=self.step_angle, push=push, mass_scale=self.mass_scale,
                           stall_window=stall_window)

    def label(self) -> dict:
        """The scenario's fields, as a trial's summary carries them (``segments`` only for
        a course)."""
        label = {"slope_deg": self.slope_deg, "start_speed": self.speed,
                 "start_step_angle": self.step_angle, "push_force": self.push_force}
        for name, default in (("push_window", []), ("friction", 1.0), ("mass_scale", 1.0),
                              ("step_scale", 1.0), ("contact_approximation", "")):
            if getattr(self, name) != default:
                label[name] = getattr(self, name)
        if self.segments:
            label["segments"] = [[float(length), float(angle)]
                                 for length, angle in self.segments]
        return label


@dataclasses.dataclass(kw_only=True)
class ScenarioDraw:
    """Scenarios drawn anew each generation, each value uniform in its [low, high]."""

    count: int = 0  # scenarios per generation, >= 0; 0: none
    slope_deg: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0])  # deg
    speed: list[float] = dataclasses.field(default_factory=lambda: [0.3, 0.3])  # m/s
    step_angle: list[float] = dataclasses.field(default_factory=lambda: [0.2, 0.2])  # rad
    # The physics, drawn from a stream of their own (so that a draw of the three above is
    # the same with or without them):
    friction: list[float] = dataclasses.field(default_factory=lambda: [1.0, 1.0])  # 1
    mass_scale: list[float] = dataclasses.field(default_factory=lambda: [1.0, 1.0])  # 1
    push_force: list[float] = dataclasses.field(default_factory=lambda: [0.0, 0.0])  # N

    def validate(self) -> None:
        if self.count < 0:
            raise ValueError(f"draw count must be >= 0, got {self.count}")
        for name in ("slope_deg", "speed", "step_angle") + _PHYSICS_DRAWS:
            bounds = getattr(self, name)
            if len(bounds) != 2 or not bounds[0] <= bounds[1]:
                raise ValueError(f"draw {name} must be [low, high] with low <= high, got "
                                 f"{list(bounds)}")
            for value in bounds:  # both ends must be scenarios of their own
                Scenario(**{name: value}).validate()

    def scenarios(self, seed: int, generation: int) -> list[Scenario]:
        """This generation's draw, from ``seed`` and ``generation`` alone (the steepest
        first; values rounded to 0.01 deg, 0.001 m/s and 0.001 rad)."""
        if self.count == 0:
            return []
        rng = np.random.default_rng([int(seed), int(generation), _DRAW_STREAM])
        drawn = [Scenario(slope_deg=round(float(rng.uniform(*self.slope_deg)), 2),
                          speed=round(float(rng.uniform(*self.speed)), 3),
                          step_angle=round(float(rng.uniform(*self.step_angle)), 3))
                 for _ in range(self.count)]
        physics = np.random.default_rng([int(seed), int(generation), _DRAW_STREAM, 1])
        for scenario in drawn:
            for name in _PHYSICS_DRAWS:
                low, high = getattr(self, name)
                if low != high:
                    setattr(scenario, name, round(float(physics.uniform(low, high)), 3))
                else:
                    setattr(scenario, name, float(low))
        return sorted(drawn, key=lambda s: -abs(s.slope_deg))


@dataclasses.dataclass(kw_only=True)
class FitnessConfig:
    """A fitness: its scenarios, score and aggregate (see the module's docstring)."""

    scenarios: list[Scenario] = dataclasses.field(default_factory=list)  # walked every
    #                 generation, in this order (the most telling first: a product stops
    #                 at its first 0); [] with no draw: the stage's own
    draw: ScenarioDraw = dataclasses.field(default_factory=ScenarioDraw)  # drawn anew
    validation: list[Scenario] = dataclasses.field(default_factory=list)  # the champion's
    #                 choice; required with a draw; []: the champion is the fittest
    score: str = "distance"  # one of SCORES
    aggregate: str = "product"  # one of AGGREGATES
    pass_distance: float = 3.0  # m, > 0: the level (and walk) score's full distance credit
    time_share: float = 0.0  # 1, [0, 1): the level score's part that lasting alone earns
    recurrence_scale: float = 0.0  # 1, >= 0; > 0: each score divided by 1 + P / this
    stall_window: float = 0.0  # s, >= 0; > 0: a trial also ends when the robot went less
    #                 than trial.STALL_DISTANCE_M in this long (it stands or rocks), its
    #                 time walked then short of the duration; 0: only a fall ends it
    step_agreement: float = 0.0  # 1, [0, 0.5]; > 0: a scenario at a step_scale < 1 scores
    #                 times its distance's agreement with its reference (module
    #                 docstring); 0: off
    sway_agreement: float = 0.0  # 1, [0, 0.5]; > 0: each score times its sway credit
    #                 (module docstring); 0: off

    def validate(self) -> None:
        if self.score not in SCORES:
            raise ValueError(f"unknown fitness score {self.score!r}; choose one of "
                             f"{', '.join(SCORES)}")
        if self.aggregate not in AGGREGATES:
            raise ValueError(f"unknown fitness aggregate {self.aggregate!r}; choose one of "
                             f"{', '.join(AGGREGATES)}")
        for scenario in self.scenarios + self.validation:
            scenario.validate()
        self.draw.validate()
        if self.draw.count and not self.validation:
            raise ValueError("a fitness with a draw needs validation scenarios (the champion "
                             "is chosen on them)")
        if not (math.isfinite(self.pass_distance) and self.pass_distance > 0):
            raise ValueError(f"pass_distance must be > 0 m, got {self.pass_distance}")
        if not 0 <= self.time_share < 1:
            raise ValueError(f"time_share must be in [0, 1), got {self.time_share}")
        if self.score == "distance" and self.time_share:
            raise ValueError("time_share applies to the level score only")
        if not (math.isfinite(self.recurrence_scale) and self.recurrence_scale >= 0):
            raise ValueError(f"recurrence_scale must be >= 0, got {self.recurrence_scale}")
        if not (math.isfinite(self.stall_window) and self.stall_window >= 0):
            raise ValueError(f"stall_window must be >= 0 s, got {self.stall_window}")
        for name in ("step_agreement", "sway_agreement"):
            if not 0 <= getattr(self, name) <= 0.5:
                raise ValueError(f"{name} must be in [0, 0.5], got {getattr(self, name)}")
        for name, one in (("scenarios", "scenario"), ("validation", "validation scenario")):
            scenarios = getattr(self, name) if self.step_agreement else ()
            for scenario in scenarios:
                if scenario.step_scale < 1 and _reference(scenarios, scenario) is None:
                    raise ValueError(f"step_agreement: the {one} at step_scale "
                                     f"{scenario.step_scale:g} has no reference (the same "
                                     f"scenario at step_scale 1) among the {name}")

    @property
    def bounded(self) -> bool:
        """Every score but the distance is in [0, 1] (level, walk): a fitness has a best value."""
        return self.score != "distance"

    def generation_scenarios(self, stage, seed: int, generation: int) -> tuple:
        """The scenarios every individual of ``generation`` walks: the fixed ones (or,
        with no draw either, the stage's own), then that generation's draw."""
        fixed = list(self.scenarios)
        if not fixed and not self.draw.count:
            fixed = stage_scenarios(stage)
        return tuple(fixed + self.draw.scenarios(seed, generation))

    def trial_score(self, trial: dict, duration: float) -> float:
        """One trial's score (module docstring); 0 for a failed simulation."""
        if trial.get("failed"):
            return 0.0
        if self.score == "distance":
            value = max(0.0, trial["distance_m"])
        else:
            value = trial_score(trial["distance_m"], trial["sim_time_s"], duration,
                                self.pass_distance, self.time_share)
            if self.score == "walk":
                value *= walk_credit(trial) * heading_credit(trial)
        if self.sway_agreement > 0:
            value *= sway_credit(trial, self.sway_agreement)
        if self.recurrence_scale > 0:
            value /= 1.0 + trial["recurrence"] / self.recurrence_scale
        return float(value)

    def agreed(self, scenarios, trials: list[dict], scores: list[float]) -> list[float]:
        """``scores`` of the ``trials`` walked in ``scenarios`` (in order, perhaps fewer
        trials than scenarios) with the step agreement applied; each scaled trial gets its
        ``step_agreement`` credit recorded. Unchanged with ``step_agreement`` 0."""
        if not self.step_agreement:
            return scores
        agreed = list(scores)
        walked = list(scenarios)[:len(trials)]
        for i, scenario in enumerate(walked):
            reference = _reference(walked, scenario) if scenario.step_scale < 1 else None
            if reference is not None:
                trials[i]["step_agreement"] = step_agreement(
                    trials[i], trials[reference], self.step_agreement, self.pass_distance)
                agreed[i] *= trials[i]["step_agreement"]
        return agreed

    def combine(self, scores) -> float:
        return float(AGGREGATES[self.aggregate](list(scores)))

    def decided_early(self, score: float) -> bool:
        """A score that fixes the fitness whatever the other scenarios give: 0 under a
        product or a minimum of non-negative scores."""
        return score == 0.0 and self.aggregate in ("product", "min")


def stage_scenarios(stage) -> list[Scenario]:
    """The study's scenarios of a stage: flat ground (stage 1), or +5 and -5 deg (stage 2
    and the monolithic baseline), from TrialConfig's start."""
    if stage in (1, "1"):
        return [Scenario()]
    return [Scenario(slope_deg=STUDY_SLOPE_DEG), Scenario(slope_deg=-STUDY_SLOPE_DEG)]


def _reference(scenarios, scenario: Scenario) -> int | None:
    """The index of ``scenario``'s reference in ``scenarios``: the first scenario equal to
    it but at step_scale 1; None without one."""
    alike = dataclasses.replace(scenario, step_scale=1.0)
    return next((i for i, other in enumerate(scenarios) if other == alike), None)


def step_agreement(trial: dict, reference: dict, tolerance: float,
                   pass_distance: float) -> float:
    """How well ``trial``'s distance agrees with ``reference``'s, in [0, 1]: 1 while they
    differ by at most ``tolerance`` x the reference's distance (at least ``pass_distance``,
    so that two short walks are not told apart by centimetres), down linearly to 0 at
    twice that; 0 if either simulation failed."""
    if trial.get("failed") or reference.get("failed"):
        return 0.0
    share = (abs(trial["distance_m"] - reference["distance_m"])
             / max(abs(reference["distance_m"]), pass_distance))
    return _within(share, tolerance)


def sway_credit(trial: dict, tolerance: float) -> float:
    """How well a trial's torso sway keeps step with its stride, in [0, 1]: 1 while
    ``sway_period_s`` differs from ``stride_period_s`` by at most ``tolerance`` x the
    stride's, down linearly to 0 at twice that; 0 without either period (no sway, or no
    strides, on the floating base); 1 on the planar base (no ``roll_amplitude_deg``)."""
    if trial.get("roll_amplitude_deg") is None:
        return 1.0
    sway, stride = trial.get("sway_period_s"), trial.get("stride_period_s")
    if not sway or not stride:
        return 0.0
    return _within(abs(sway - stride) / stride, tolerance)


def _within(share: float, tolerance: float) -> float:
    """1 for a relative difference ``share`` up to ``tolerance``, down linearly to 0 at
    twice it."""
    return float(min(1.0, max(0.0, 2.0 - share / tolerance)))


def trial_score(distance_m: float, time_s: float, duration: float, pass_distance: float,
                time_share: float = 0.0) -> float:
    """A level trial's credit in [0, 1]: (time walked / duration) x (time_share + (1 -
    time_share) x the distance as a fraction of ``pass_distance``), the fractions clipped
    to [0, 1]; 1 only for a trial that lasted and went far enough. time_share in [0, 1) is
    the part of the credit that lasting alone earns (0: time x distance)."""
    time_part = min(1.0, max(0.0, time_s / duration))
    distance_part = min(1.0, max(0.0, distance_m / pass_distance))
    return time_part * (time_share + (1.0 - time_share) * distance_part)


def heading_credit(trial: dict) -> float:
    """How well a trial kept its heading, in [0, 1]: 1 within ``HEADING_KEPT_DEG`` of
    heading drift, down linearly to 0 at ``HEADING_LOST_DEG``; 1 for a trial without a
    ``heading_drift_deg`` (the planar base, where the heading cannot drift)."""
    if trial.get("heading_drift_deg") is None:
        return 1.0
    return min(1.0, max(0.0, (HEADING_LOST_DEG - trial["heading_drift_deg"])
                        / (HEADING_LOST_DEG - HEADING_KEPT_DEG)))


def level_passed(trial: dict, pass_distance: float) -> bool:
    """A trial that passed its level: it neither failed nor fell and went at least
    ``pass_distance`` (m) (the analysis sweeps' test of a walk; the robustness suite also
    asks that its gait be a walk, ``gait.walk_credit`` 1)."""
    return (not trial.get("failed") and not trial["fell"]
            and trial["distance_m"] >= pass_distance)
