"""Convergence of a walk as the plant step shrinks (``nmcpg analyze convergence``).

A walk that exists only at one plant step is a property of the discretization, not of the
robot. This analysis walks a genome at a plant step h and at h/2, h/4 and h/8, with each
contact approximation that converges as the step shrinks, on each terrain asked for, and
reports distance and fall for every cell. h is the step of the numerics walked on: the
genome's own (its file's record) and the chosen ones (``Numerics()``), the genome's robot
on both (``robustness.setup_of``).

A walk *converges* (``CONVERGED_RTOL``) when it has the same outcome (walked or fell) at h,
h/2 and h/4, and its distances at h and h/2 lie within 10 % of the h/4 one. h/8 is
reported beside, as the finest reference. A fall can converge too (the same fall at every
step); the table says "a fall" for it, "yes" only for a walk.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .evolve.evaluation import trial_runner
from .evolve.fitness import Scenario
from .model.numerics import CONTACT_APPROXIMATIONS, Numerics
from .robustness import NUMERICS, TRIAL_S, check_numerics, setup_of

DIVISORS = (1, 2, 4, 8)  # the plant step h / each
CONVERGED_RTOL = 0.10  # distances within this of the h/4 one
CONVERGING = ("similar", "sap")  # the approximations that converge as the step shrinks
#                                  (docs/design.md, "Plant numerics"); "lagged" does not


@dataclasses.dataclass(kw_only=True)
class ConvergenceConfig:
    """One convergence analysis (typed config)."""

    slopes: list[float] = dataclasses.field(default_factory=lambda: [0.0, 5.0, -5.0])  # deg
    approximations: list[str] = dataclasses.field(default_factory=lambda: list(CONVERGING))
    numerics: list[str] = dataclasses.field(default_factory=lambda: list(NUMERICS))
    duration: float = TRIAL_S  # s, each trial
    speed: float = 0.3  # m/s, the start

    def validate(self) -> None:
        for name in self.approximations:
            if name not in CONTACT_APPROXIMATIONS:
                raise ValueError(f"unknown contact approximation {name!r}; choose among "
                                 f"{', '.join(CONTACT_APPROXIMATIONS)}")
        for name in self.numerics:
            check_numerics(name)
        for slope in self.slopes:
            Scenario(slope_deg=slope).validate()
        if not self.duration > 0:
            raise ValueError(f"duration must be > 0 s, got {self.duration}")


def cell(genome_file, robot, numerics: Numerics, slope_deg: float, *,
         duration: float = TRIAL_S, speed: float = 0.3) -> dict:
    """One trial of the genome as ``robot`` on ``numerics`` (exact) on a uniform slope."""
    scenario = Scenario(slope_deg=slope_deg, speed=speed)
    runner = trial_runner(genome_file.controller, scenario.terrain(), robot, numerics)
    result = runner.run(genome_file.genome, scenario.trial(duration))
    return {"time_step_s": numerics.plant.multibody.time_step, "distance_m": result.distance_m,
            "fell": result.fell, "fall_time_s": result.fall_time_s, "failed": result.failed}


def converged(cells: list[dict]) -> bool:
    """The criterion on a row's cells at h, h/2, h/4 (and h/8, not judged): the same
    outcome, and distances at h and h/2 within ``CONVERGED_RTOL`` of the h/4 one."""
    h, h2, h4 = cells[:3]
    outcome = {(c["fell"] or c["failed"]) for c in (h, h2, h4)}
    if len(outcome) != 1:
        return False
    reference = abs(h4["distance_m"])
    return all(abs(c["distance_m"] - h4["distance_m"]) <= CONVERGED_RTOL * max(reference, 1e-9)
               for c in (h, h2))


def run(genome_file, *, config: ConvergenceConfig = ConvergenceConfig(), progress=None
        ) -> dict:
    """Every row (numerics, approximation, slope): its cells at h / DIVISORS and whether it
    converged."""
    config.validate()
    rows = []
    for numerics in config.numerics:
        robot, base = setup_of(genome_file, numerics)
        h = base.plant.multibody.time_step
        own = base.plant.multibody.discrete_contact_approximation
        approximations = list(config.approximations)
        if numerics == "own" and own not in approximations:
            approximations.insert(0, own)  # its own
        for approximation in approximations:
            for slope in config.slopes:
                if progress:
                    progress(f"convergence: {numerics} numerics, {approximation}, "
                             f"{slope:+g} deg ...")
                cells = [cell(genome_file, robot, base.with_plant(
                    discrete_contact_approximation=approximation, time_step=h / k), slope,
                    duration=config.duration, speed=config.speed) for k in DIVISORS]
                rows.append({"numerics": numerics, "contact_approximation": approximation,
                             "slope_deg": slope, "time_step_s": h,
                             "cells": cells, "converged": converged(cells)})
    return {"rows": rows, "divisors": list(DIVISORS), "rtol": CONVERGED_RTOL,
            "robot": genome_file.robot.record(), "own_numerics": genome_file.numerics.record(),
            "chosen_numerics": Numerics().record(), "duration_s": config.duration,
            "start_speed": config.speed}


def describe(c: dict) -> str:
    """A cell as the table prints it: metres walked, or the fall."""
    if c["failed"]:
        return "failed"
    return f"falls {c['fall_time_s']:.1f} s" if c["fell"] else f"{c['distance_m']:.2f} m"


def verdict(row: dict) -> str:
    """A row's verdict: a walk that converges, a fall that does (the same fall at every
    step: the criterion holds, but there is no walk), or no convergence."""
    if not row["converged"]:
        return "no"
    return "a fall" if row["cells"][2]["fell"] or row["cells"][2]["failed"] else "yes"


def table(result: dict) -> str:
    lines = [f"{'numerics':<7} {'approx':<8} {'slope':>6} " + " ".join(
        f"{'h/' + str(k) if k > 1 else 'h':>13}" for k in result["divisors"]) + "  converged"]
    for row in result["rows"]:
        h = row["time_step_s"] * 1e3
        lines.append(f"{row['numerics']:<7} {row['contact_approximation']:<8} "
                     f"{row['slope_deg']:+5g}d " + " ".join(
                         f"{describe(c):>13}" for c in row["cells"])
                     + f"  {verdict(row)} (h = {h:g} ms)")
    return "\n".join(lines)


def plot(result: dict, path) -> None:
    """Distance against plant step, one panel per slope, a line per (numerics, approx);
    a fall drawn as an open marker at its distance."""
    from .plots import plt, save_figure
    slopes = list(dict.fromkeys(row["slope_deg"] for row in result["rows"]))
    fig, axes = plt.subplots(1, len(slopes), figsize=(4.2 * len(slopes), 3.4), squeeze=False)
    for ax, slope in zip(axes[0], slopes):
        for row in (r for r in result["rows"] if r["slope_deg"] == slope):
            h = np.array([c["time_step_s"] for c in row["cells"]]) * 1e3
            d = np.array([c["distance_m"] for c in row["cells"]])
            fell = np.array([c["fell"] or c["failed"] for c in row["cells"]])
            note = {"yes": " (converges)", "a fall": " (the same fall)"}.get(verdict(row), "")
            line, = ax.plot(h, d, "-", label=f"{row['numerics']}, {row['contact_approximation']}"
                            + note)
            ax.plot(h[~fell], d[~fell], "o", color=line.get_color())
            ax.plot(h[fell], d[fell], "o", mfc="none", color=line.get_color())
        steps = sorted({c["time_step_s"] * 1e3 for r in result["rows"] for c in r["cells"]})
        ax.set_xscale("log", base=2)
        ax.set_xticks(steps, [f"{v:g}" for v in steps])
        ax.minorticks_off()
        ax.set_xlabel("plant step, ms")
        ax.set_ylabel(f"distance in {result['duration_s']:g} s, m")
        ax.set_title(f"{'flat ground' if slope == 0 else f'{slope:+g} deg'} (open: a fall)")
        ax.legend(fontsize=7)
    save_figure(fig, path)
