"""The robustness suite and the convergence analysis: their cells against hand-run trials,
each family's trials what its name says, the criteria by hand."""

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from nmcpg_drake import convergence, robustness
from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.evolve.evaluation import trial_runner
from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.genome import load_genome
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.model.terrain import TerrainConfig
from nmcpg_drake.trial import PushConfig, TrialConfig, TrialRunner
from tests import REPO

SHORT_S = 2.0  # s, the tests' trials (the suite's are 30 s and 90 s)


@pytest.fixture(scope="module")
def walker():
    return load_genome(Path(__file__).resolve().parent / "data" / "walker.json")


@pytest.fixture
def short(monkeypatch):
    monkeypatch.setattr(robustness, "TRIAL_S", SHORT_S)
    monkeypatch.setattr(robustness, "COURSE_S", SHORT_S)


def _hand_run(genome_file, *, plant, robot=None, terrain=TerrainConfig(), duration=SHORT_S,
              **trial):
    """The oracle: a diagram and trial built by hand from the plain configs (the genome's
    own robot unless ``robot``)."""
    built = CpgBipedDiagram(controller=genome_file.controller, terrain=terrain,
                            robot=robot or genome_file.robot, numerics=Numerics(plant=plant),
                            controller_config=ControllerConfig(log_period=0.0, fused=True),
                            genome=genome_file.genome)
    return TrialRunner(built).run(genome_file.genome, TrialConfig(duration=duration, **trial))


def test_each_family_is_what_its_name_says():
    suite = robustness.families("similar")
    assert tuple(suite) == robustness.FAMILIES == (
        "starts", "plant_step", "contact", "friction", "mass", "slopes", "course", "pushes")
    nominal = robustness.Scenario()

    def changed(scenario):
        return {f.name for f in dataclasses.fields(scenario)
                if getattr(scenario, f.name) != getattr(nominal, f.name)}

    assert [s.speed for s in suite["starts"]] == [0.20, 0.25, 0.30, 0.35, 0.40]
    assert all(changed(s) <= {"speed"} for s in suite["starts"])
    assert [s.step_scale for s in suite["plant_step"]] == [0.5, 0.25]
    assert all(changed(s) == {"step_scale"} for s in suite["plant_step"])
    assert [s.contact_approximation for s in suite["contact"]] == ["sap"]
    assert [s.contact_approximation for s in robustness.families("sap")["contact"]] == [
        "similar"]
    assert [s.friction for s in suite["friction"]] == [0.5, 0.75, 1.25, 1.5]
    assert [s.mass_scale for s in suite["mass"]] == [0.9, 1.1]
    assert [s.slope_deg for s in suite["slopes"]] == list(range(-5, 6))
    assert all(changed(s) <= {"slope_deg"} for s in suite["slopes"])
    assert {tuple(map(tuple, s.segments)) for s in suite["course"]} == {
        tuple(TerrainConfig().segments)}
    assert [s.speed for s in suite["course"]] == [0.25, 0.275, 0.30, 0.325, 0.35]
    pushes = [(s.push_force, tuple(s.push_window)) for s in suite["pushes"]]
    study = robustness.STUDY_PUSH
    assert {f for f, w in pushes if w == study} == {5.0, -5.0, 10.0, -10.0}
    assert len({w for _, w in pushes}) == 3 and all(w[1] - w[0] == pytest.approx(0.75)
                                                     for _, w in pushes)
    # The quick suite: each family's ends, the course's first start.
    quick = robustness.cells("similar", quick=True)
    assert {f for f, _ in quick} == set(robustness.FAMILIES)
    assert [s.speed for f, s in quick if f == "starts"] == [0.20, 0.40]
    assert [s.speed for f, s in quick if f == "course"] == [0.25]


def test_each_familys_trial_runs_on_what_it_names(walker):
    """The trial a cell runs: its plant step, contact approximation, terrain friction,
    link masses and push, read off the diagram the evaluation built for it."""
    base = walker.numerics
    robot = walker.robot
    suite = robustness.families(base.plant.multibody.discrete_contact_approximation)
    half = suite["plant_step"][0]
    runner = trial_runner(walker.controller, half.terrain(), robot, half.numerics(base))
    assert runner.built.biped.plant.time_step() == pytest.approx(
        base.plant.multibody.time_step / 2)
    other = suite["contact"][0]  # the walker's own is "lagged": the other is "similar"
    assert base.plant.multibody.discrete_contact_approximation == "lagged"
    runner = trial_runner(walker.controller, other.terrain(), robot, other.numerics(base))
    assert runner.built.numerics.plant.multibody.discrete_contact_approximation == "similar"
    assert str(runner.built.biped.plant.get_discrete_contact_approximation()).endswith(
        "kSimilar")
    slippery = suite["friction"][0]
    runner = trial_runner(walker.controller, slippery.terrain(), robot,
                          slippery.numerics(base))
    assert runner.built.terrain.friction == 0.5
    heavy = suite["mass"][1]
    runner = trial_runner(walker.controller, heavy.terrain(), robot, heavy.numerics(base))
    runner.reset(walker.genome, heavy.trial(SHORT_S))
    plant = runner.built.biped.plant
    context = plant.GetMyContextFromRoot(runner.context)
    masses = [body.get_mass(context) for body in runner.built.biped.bodies]
    np.testing.assert_allclose(masses, [1.1 * b.default_mass()
                                        for b in runner.built.biped.bodies])
    late = suite["pushes"][-1]
    push = late.trial(SHORT_S).push
    assert (push.force, push.start, push.end) == (late.push_force, *late.push_window)
    steep = suite["slopes"][0]
    assert steep.terrain().kind == "slope" and steep.terrain().slope_deg == -5.0


@pytest.mark.parametrize("family", robustness.FAMILIES)
def test_a_cell_of_each_family_equals_its_hand_run_trial(walker, short, family):
    base = walker.numerics.plant
    own = base.multibody.discrete_contact_approximation
    scenario = robustness.families(own)[family][-1]
    dut = robustness.cell_trial(walker, scenario, walker.robot, walker.numerics)
    plant = base.replace(
        time_step=base.multibody.time_step * scenario.step_scale,
        discrete_contact_approximation=scenario.contact_approximation or own)
    terrain = (TerrainConfig(kind="compound", friction=scenario.friction) if scenario.segments
               else TerrainConfig(kind="slope" if scenario.slope_deg else "flat",
                                  slope_deg=scenario.slope_deg, friction=scenario.friction))
    push = (PushConfig(force=scenario.push_force, start=scenario.push_window[0],
                       end=scenario.push_window[1]) if scenario.push_force else None)
    oracle = _hand_run(walker, plant=plant, terrain=terrain, forward_velocity=scenario.speed,
                       mass_scale=scenario.mass_scale, push=push)
    assert dut["distance_m"] == oracle.distance_m
    assert dut["fell"] == oracle.fell and dut["sim_time_s"] == oracle.sim_time_s


def test_walked_needs_the_whole_trial_no_fall_the_distance_and_a_walk():
    ok = {"fell": False, "failed": False, "sim_time_s": 30.0, "distance_m": 5.0,
          "flight_share": 0.02, "step_length_m": 0.3}
    assert robustness.walked(ok, 30.0)
    assert not robustness.walked(dict(ok, flight_share=0.27), 30.0)  # a hop
    assert not robustness.walked(dict(ok, step_length_m=0.07), 30.0)  # a shuffle
    assert not robustness.walked(dict(ok, fell=True), 30.0)
    assert not robustness.walked(dict(ok, failed=True), 30.0)
    assert not robustness.walked(dict(ok, distance_m=robustness.WALKED_M - 0.01), 30.0)
    assert not robustness.walked(dict(ok, sim_time_s=29.0), 30.0)


def test_the_suites_shares_count_its_cells(walker, short):
    result = robustness.run(walker, config=robustness.RobustnessConfig(quick=True, workers=1))
    rows = result["rows"]
    assert result["cells"] == len(rows) == len(robustness.cells("similar", quick=True))
    for family, share in result["family_shares"].items():
        mine = [r["walked"] for r in rows if r["family"] == family]
        assert share == sum(mine) / len(mine)
    assert result["overall_share"] == sum(r["walked"] for r in rows) / len(rows)
    # 2-s trials cannot walk WALKED_M: every cell is reported as not walked.
    assert result["overall_share"] == 0.0 and len(result["fell"]) == len(rows)
    # Each push and slope cell beside what the rigid robot stands on the same feet.
    from nmcpg_drake.support import support_capacity
    support = support_capacity(walker.robot, walker.numerics.plant)
    assert result["support"]["push_backward_n"] == support["push_backward_n"] > 0
    for row in rows:
        if row.get("push_force"):
            key = "push_forward_n" if row["push_force"] > 0 else "push_backward_n"
            assert row["share_of_support"] == pytest.approx(abs(row["push_force"])
                                                            / support[key])
        elif row["family"] == "slopes" and row["slope_deg"]:
            key = "slope_up_deg" if row["slope_deg"] > 0 else "slope_down_deg"
            assert row["share_of_support"] == pytest.approx(abs(row["slope_deg"])
                                                            / support[key])
        else:
            assert "share_of_support" not in row
    assert sum("share_of_support" in row for row in rows) >= 4


def test_convergence_cells_equal_hand_run_trials(walker):
    config = convergence.ConvergenceConfig(slopes=[0.0], approximations=["similar"],
                                           numerics=["own", "chosen"], duration=1.0)
    result = convergence.run(walker, config=config)
    own = walker.numerics.plant
    rows = {(r["numerics"], r["contact_approximation"]): r for r in result["rows"]}
    assert set(rows) == {("own", own.multibody.discrete_contact_approximation),
                         ("own", "similar"), ("chosen", "similar")}
    for (numerics, approximation), row in rows.items():
        base = own if numerics == "own" else Numerics().plant
        # The chosen numerics take the chosen heel and toe for the walker's URDF corners.
        robot = walker.robot if numerics == "own" else RobotConfig()
        for k, cell in zip(convergence.DIVISORS, row["cells"]):
            h = base.multibody.time_step
            plant = base.replace(discrete_contact_approximation=approximation,
                                 time_step=h / k)
            oracle = _hand_run(walker, plant=plant, robot=robot, duration=1.0)
            assert cell["time_step_s"] == h / k
            assert cell["distance_m"] == oracle.distance_m and cell["fell"] == oracle.fell


def test_the_convergence_criterion_by_hand():
    def cells(*outcomes):
        return [{"distance_m": d, "fell": f, "failed": False} for d, f in outcomes]

    assert convergence.converged(cells((10.5, False), (9.2, False), (10.0, False), (3, True)))
    assert not convergence.converged(cells((11.1, False), (10.0, False), (10.0, False),
                                           (10.0, False)))
    assert not convergence.converged(cells((10.0, True), (10.0, False), (10.0, False),
                                           (10.0, False)))
    # The same fall at every step converges too (the same outcome, the same distance).
    assert convergence.converged(cells((1.0, True), (1.05, True), (1.0, True), (0.2, True)))


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "nmcpg_drake.cli", *map(str, args)],
                          capture_output=True, text=True, cwd=REPO, timeout=900)


def test_the_commands_end_to_end(tmp_path):
    walker_path = Path(__file__).resolve().parent / "data" / "walker.json"
    out = _cli("analyze", "convergence", walker_path, "--slopes", "0", "--approximations",
               "similar", "--numerics", "chosen", "--duration", "0.5", "--figures",
               tmp_path, "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert [len(r["cells"]) for r in result["rows"]] == [4]
    assert (tmp_path / "convergence.png").stat().st_size
    out = _cli("analyze", "convergence", walker_path, "--approximations", "convex")
    assert out.returncode == 2 and "unknown contact approximation 'convex'" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1
    out = _cli("robustness", "no_such_genome", "--quick")
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1
    out = _cli("robustness", walker_path, "--quick", "--numerics", "chosen", "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["numerics"] == Numerics().record() and result["quick"]
    assert set(result["family_shares"]) == set(robustness.FAMILIES)
    assert result["cells"] == len(robustness.cells("similar", quick=True))
    assert [r for r in result["rows"] if not r["walked"]] == result["fell"]


def test_the_chosen_numerics_keep_the_genomes_robot():
    """"chosen" changes the numerics, never the robot: a long-foot genome stays on its long
    feet, a 3D one on its base, feet and torso axis; the URDF's foot on the planar base
    takes the chosen heel and toe (there the same foot)."""
    from nmcpg_drake.model.genome import GenomeFile, Genome
    from nmcpg_drake.model.numerics import Numerics
    from nmcpg_drake.robustness import setup_of

    def genome_on(**robot):
        record = Numerics().with_plant(time_step=0.002,
                                       discrete_contact_approximation="lagged").record()
        return GenomeFile(genome=Genome(), metadata={
            "robot": RobotConfig(**robot).record(), "numerics": record})

    cases = [(dict(sole_contacts="long_quarter"), ("long_quarter", "lateral", "planar")),
             (dict(sole_contacts="corners"), ("heel_toe", "lateral", "planar")),
             (dict(sole_contacts="wide_corners", base="floating", torso_axis="forward"),
              ("wide_corners", "forward", "floating")),
             (dict(sole_contacts="corners", base="floating"), ("corners", "lateral", "floating"))]
    for own, robot in cases:
        genome_file = genome_on(**own)
        chosen_robot, chosen = setup_of(genome_file, "chosen")
        assert (chosen_robot.sole_contacts, chosen_robot.torso_axis, chosen_robot.base) == robot
        assert chosen == Numerics()
        assert setup_of(genome_file, "own") == (genome_file.robot, genome_file.numerics)
