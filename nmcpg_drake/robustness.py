"""The robustness suite: how robust is a controller? (``nmcpg robustness``)

A fixed suite of conditions that evolution never saw as such, in named families. Each cell
is one :class:`.evolve.fitness.Scenario` walked on the genome's own numerics (its file's
record; or, asked for, the chosen numerics), the same trial evolution runs
(``evaluation.evaluate_task``), so a cell of the suite is a scenario any fitness can name.
A cell is *walked* when its trial neither fell nor failed, lasted its whole duration (30 s;
the compound course 90 s), went at least ``WALKED_M`` along the ground (a robot that stands
still for 30 s did not walk) and did so by a walk: both feet off the ground at most 15 % of
the time, steps 0.15 m long or more on average (``gait.walk_credit``; a hop-shuffle goes
far and passes the rest).

The families (``FAMILIES``): start speeds, the plant step halved and quartered, the other
contact approximation that converges, friction, link masses, every integer slope from -5 to
+5 deg, the compound course from five starts, and pushes of two magnitudes either way in
the study's window and at two later phases of the stride. ``--quick`` walks the first and
last cell of each family (the course's first only).
"""

from __future__ import annotations

import dataclasses

from .support import support_capacity
from .evolve.evaluation import FitnessTask, LocalEvaluator, SerialEvaluator, evaluate_task
from .evolve.fitness import FitnessConfig, Scenario, level_passed
from .gait import walk_credit

WALKED_M = 3.0  # m, the least distance a walked cell goes (the fitness's pass_distance)
TRIAL_S = 30.0  # s, a cell's trial
COURSE_S = 90.0  # s, a compound-course cell's trial (the course is 24 m)
COURSE = [[6.0, -5.0], [6.0, 0.0], [12.0, 5.0]]  # the compound course's stretches
STUDY_PUSH = (4.05, 4.8)  # s, the study's push window
PUSH_PHASES = ((4.05, 4.8), (4.3, 5.05), (4.55, 5.3))  # s, the study's window, and shifted
#                 by a quarter and a half of a 1-s stride


def _other_approximation(approximation: str) -> str:
    """The contact approximation the ``contact`` family walks: the other of the two that
    converge as the step shrinks (docs/design.md, "Plant numerics")."""
    return "sap" if approximation == "similar" else "similar"


def families(approximation: str) -> dict[str, list[Scenario]]:
    """The suite's cells by family, for a genome on contact ``approximation``."""
    return {
        "starts": [Scenario(speed=v) for v in (0.20, 0.25, 0.30, 0.35, 0.40)],
        "plant_step": [Scenario(step_scale=0.5), Scenario(step_scale=0.25)],
        "contact": [Scenario(contact_approximation=_other_approximation(approximation))],
        "friction": [Scenario(friction=mu) for mu in (0.5, 0.75, 1.25, 1.5)],
        "mass": [Scenario(mass_scale=m) for m in (0.9, 1.1)],
        "slopes": [Scenario(slope_deg=float(s)) for s in range(-5, 6)],
        "course": [Scenario(segments=COURSE, speed=v) for v in (0.25, 0.275, 0.30, 0.325, 0.35)],
        "pushes": [Scenario(push_force=f, push_window=list(w))
                   for w in PUSH_PHASES for f in ((5.0, -5.0, 10.0, -10.0) if w == STUDY_PUSH
                                                  else (5.0, -5.0))],
    }


FAMILIES = tuple(families("similar"))


def walked(trial: dict, duration: float) -> bool:
    """A cell walked: its level passed at ``WALKED_M`` (no fall, no failure, the distance:
    ``fitness.level_passed``) over its whole ``duration``, by a walk (``gait.walk_credit``
    1: little flight, steps of a stride's length; not a hop or a shuffle)."""
    return (level_passed(trial, WALKED_M) and trial["sim_time_s"] >= duration - 1e-6
            and walk_credit(trial) == 1.0)


NUMERICS = ("own", "chosen")  # what a genome is walked on: its file's record, or today's


def check_numerics(name: str) -> None:
    if name not in NUMERICS:
        raise ValueError(f"unknown numerics {name!r}; choose own or chosen")


# The sole layouts of the URDF's own foot: on the planar base one foot either way (the
# left and right corners lie on one pitch axis), so there the layout is a numerics choice.
URDF_FOOT_LAYOUTS = ("corners", "heel_toe")


def setup_of(genome_file, numerics: str):
    """(``biped.RobotConfig``, ``numerics.Numerics``) that ``numerics`` names for a genome:
    its own robot on its own numerics (its file's records), or on the chosen numerics
    (``Numerics()``); with the chosen numerics the URDF foot on the planar base takes the
    chosen robot's heel and toe (the one foot either way), any other foot is kept."""
    from .model.biped import RobotConfig
    from .model.numerics import Numerics
    check_numerics(numerics)
    robot = genome_file.robot
    if numerics == "own":
        return robot, genome_file.numerics
    if robot.base == "planar" and robot.sole_contacts in URDF_FOOT_LAYOUTS:
        robot = dataclasses.replace(robot, sole_contacts=RobotConfig().sole_contacts)
    return robot, Numerics()


@dataclasses.dataclass(kw_only=True)
class RobustnessConfig:
    """One run of the suite (typed config)."""

    quick: bool = False  # the first and last cell of each family only
    workers: int = 2  # processes; 1: in this process
    numerics: str = "own"  # one of NUMERICS (setup_of)

    def validate(self) -> None:
        check_numerics(self.numerics)
        if self.workers < 1:
            raise ValueError(f"workers must be >= 1, got {self.workers}")


def cells(approximation: str, *, quick: bool = False) -> list[tuple[str, Scenario]]:
    """(family, scenario) of every cell of the suite, in family order."""
    out = []
    for name, scenarios in families(approximation).items():
        if quick:
            scenarios = (scenarios[:1] if name == "course" or len(scenarios) == 1
                         else [scenarios[0], scenarios[-1]])
        out += [(name, s) for s in scenarios]
    return out


def run(genome_file, *, config: RobustnessConfig = RobustnessConfig(), progress=None) -> dict:
    """The suite on ``genome_file`` (a loaded ``GenomeFile``), on its own numerics or the
    chosen ones: each family's share of cells walked, the overall share and every cell."""
    config.validate()
    robot, numerics = setup_of(genome_file, config.numerics)
    suite = cells(numerics.plant.multibody.discrete_contact_approximation, quick=config.quick)
    tasks = [cell_task(genome_file, scenario, robot, numerics) for _, scenario in suite]
    evaluator = LocalEvaluator(config.workers) if config.workers > 1 else SerialEvaluator()
    if progress:
        progress(f"robustness: {len(tasks)} cells on {config.workers} worker(s) ...")
    try:
        results = evaluator.map(tasks)
    finally:
        evaluator.close()
    rows = []
    for (family, scenario), task, (_, details) in zip(suite, tasks, results):
        trial = details["trials"][0]
        rows.append({"family": family, **scenario.label(),
                     "walked": walked(trial, task.duration), "distance_m": trial.get(
                         "distance_m", 0.0), "fell": trial.get("fell", False),
                     "fall_time_s": trial.get("fall_time_s"), "failed": trial.get(
                         "failed", False), "duration_s": task.duration,
                     "flight_share": trial.get("flight_share"),
                     "step_length_m": trial.get("step_length_m")})
    support = support_capacity(robot, numerics.plant)
    _beside_support(rows, support)
    shares = {}
    for family in dict.fromkeys(row["family"] for row in rows):
        mine = [row["walked"] for row in rows if row["family"] == family]
        shares[family] = sum(mine) / len(mine)
    return {"overall_share": sum(row["walked"] for row in rows) / len(rows),
            "family_shares": shares, "cells": len(rows),
            "fell": [row for row in rows if not row["walked"]], "rows": rows,
            "quick": config.quick, "numerics_walked": config.numerics,
            "robot": robot.record(), "numerics": numerics.record(), "walked_m": WALKED_M,
            "support": {key: support[key] for key in (
                "sole_contacts", "push_forward_n", "push_backward_n", "slope_up_deg",
                "slope_down_deg", "bound")}}


def _beside_support(rows: list, support: dict) -> None:
    """Each push and slope cell's demand as a share of what the rigid robot stands on the
    same feet (``support.support_capacity``): ``share_of_support`` > 1 is a push or slope
    the robot carries only by stepping."""
    for row in rows:
        force, slope = row.get("push_force", 0.0), row.get("slope_deg", 0.0)
        if force:
            held = support["push_forward_n" if force > 0 else "push_backward_n"]
            row["share_of_support"] = abs(force) / held if held > 0 else float("inf")
        elif slope and "segments" not in row:
            held = support["slope_up_deg" if slope > 0 else "slope_down_deg"]
            row["share_of_support"] = abs(slope) / held if held > 0 else float("inf")


def table(result: dict) -> str:
    """The suite's result as plain-text rows: each family's share, then the overall one."""
    lines = [f"{'family':<12} {'walked':>8}"]
    for family, share in result["family_shares"].items():
        n = sum(1 for row in result["rows"] if row["family"] == family)
        lines.append(f"{family:<12} {round(share * n):>3} of {n:<2} ({share:.2f})")
    lines.append(f"{'overall':<12} {result['overall_share']:.2f} of {result['cells']} cells")
    support = result.get("support")
    if support:
        lines.append(f"the rigid robot on these feet ({support['sole_contacts']}) stands a "
                     f"push of {support['push_forward_n']:g} N forward and "
                     f"{support['push_backward_n']:g} N backward, {support['slope_up_deg']:g}"
                     f" deg up and {support['slope_down_deg']:g} deg down (each push and "
                     f"slope cell's share_of_support is its demand over these)")
    return "\n".join(lines)


def describe(row: dict) -> str:
    """A cell's conditions, those that differ from a nominal trial (flat, 0.30 m/s)."""
    nominal = {"slope_deg": 0.0, "start_speed": 0.3, "start_step_angle": 0.2,
               "push_force": 0.0}
    keep = ("slope_deg", "start_speed", "start_step_angle", "push_force", "push_window",
            "friction", "mass_scale", "step_scale", "contact_approximation")
    parts = [f"{k}={row[k]}" for k in keep if k in row and nominal.get(k, None) != row[k]]
    if "segments" in row:
        parts = ["compound course"] + [p for p in parts if not p.startswith("slope_deg")]
    return ", ".join(parts) or "nominal"


def cell_task(genome_file, scenario: Scenario, robot, numerics) -> FitnessTask:
    """The evaluation task of one cell: ``scenario`` walked by the genome as ``robot`` on
    ``numerics`` (``setup_of``: the genome's own, or the chosen numerics)."""
    return FitnessTask(genome=genome_file.genome.to_dict(), controller=genome_file.controller,
                       duration=COURSE_S if scenario.segments else TRIAL_S,
                       fitness=FitnessConfig(), scenarios=(scenario,), robot=robot,
                       numerics=numerics)


def cell_trial(genome_file, scenario: Scenario, robot, numerics) -> dict:
    """One cell's trial in this process (what the suite's worker walks)."""
    return evaluate_task(cell_task(genome_file, scenario, robot, numerics))[1]["trials"][0]
