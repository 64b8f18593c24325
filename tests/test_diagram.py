"""The assembled diagram and the trial runner."""

import math

import numpy as np
import pytest

from nmcpg_drake.model.biped import REFERENCE_ROBOT, RobotConfig
from nmcpg_drake.model.numerics import REFERENCE_PLANT, PlantConfig
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.model.genome import Genome
from nmcpg_drake.model.terrain import TerrainConfig
from nmcpg_drake.trial import PushConfig, TrialConfig, TrialRunner
from tests import REPO

LEAF_SYSTEMS = ("MatsuokaCpg", "HipFeedback", "InclineSensor", "InclineNeuron",
                "GroundInclineSensor", "NeuromodulatorDiffuser",
                "ReceptorSynapses", "AntagonisticActuator")


@pytest.fixture(scope="module")
def runner():
    return TrialRunner(CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.01)))


def test_every_leaf_system_is_wired():
    built = CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0))
    dot = built.diagram.GetGraphvizString(max_depth=1)
    for name in LEAF_SYSTEMS:
        assert name in dot
    mono = CpgBipedDiagram(controller="monolithic",
                           controller_config=ControllerConfig(log_period=0.0))
    dot = mono.diagram.GetGraphvizString(max_depth=1)
    assert "InclineFeedback" in dot and "NeuromodulatorDiffuser" not in dot
    # The baseline's hip feedback reads the same incline neuron (and ground sensor).
    assert "InclineNeuron" in dot and "GroundInclineSensor" in dot
    assert "InclineFeedback" in built.diagram.GetGraphvizString(max_depth=1)


def test_trial_is_deterministic_and_diagram_reusable(runner, example_genome):
    config = TrialConfig(duration=2.0)
    first = runner.run(example_genome, config)
    runner.run(Genome(bias=0.5, p_hip=3.0), config)  # something else in between
    again = runner.run(example_genome, config)
    fresh = TrialRunner(CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.01)))
    other = fresh.run(example_genome, config)
    for result in (again, other):
        assert result.distance_m == first.distance_m
        np.testing.assert_array_equal(result.logs["plant_state"], first.logs["plant_state"])


def test_logs(runner, example_genome):
    result = runner.run(example_genome, TrialConfig(duration=1.0))
    logs = result.logs
    assert logs["time"][0] == 0.0 and logs["time"][-1] == pytest.approx(1.0)
    n = len(logs["time"])
    for name, rows in (("plant_state", 20), ("cpg_state", 28), ("neuron_outputs", 14),
                       ("weights", 14), ("concentrations", 4), ("incline", 1), ("torques", 7),
                       ("foot_forces", 2)):
        assert logs[name].shape == (rows, n), name
    # Neuron outputs are the positive part of the logged membrane potentials.
    np.testing.assert_allclose(logs["neuron_outputs"],
                               np.maximum(logs["cpg_state"][:14], 0.0))
    # Standing on the ground, the feet together carry about the robot's weight (9 kg).
    total = logs["foot_forces"].sum(axis=0)
    assert 0.5 * 9 * 9.81 < np.median(total) < 2.0 * 9 * 9.81
    # The torques are the actuator's: p (y_ext - y_flex), saturated.
    y = logs["neuron_outputs"]
    torque_hip = np.clip(example_genome.p_hip * (y[2] - y[3]), -40, 40)
    np.testing.assert_allclose(logs["torques"][1], torque_hip, atol=1e-9)


def test_limp_robot_falls_and_trial_stops(runner):
    limp = Genome(p_torso=0, p_hip=0, p_knee=0, p_ankle=0, k_torso=0, k_hip=0, k_knee=0,
                  k_ankle=0)
    result = runner.run(limp, TrialConfig(duration=10.0))
    assert result.fell and result.fall_time_s < 2.0
    assert result.sim_time_s == pytest.approx(result.fall_time_s)
    assert result.min_waist_height_ratio < 0.7
    assert not result.failed


def test_push_knocks_the_robot_over(runner, stage1_genome):
    calm = runner.run(stage1_genome, TrialConfig(duration=3.0))
    pushed = runner.run(stage1_genome, TrialConfig(
        duration=3.0, push=PushConfig(force=150.0, start=0.5, end=1.25)))
    assert not calm.fell
    assert pushed.fell and 0.5 < pushed.fall_time_s < 3.0
    # Pushed forwards, it travels further forwards before it falls.
    assert pushed.distance_m > calm.distance_m


def test_monolithic_and_floating_base_run(example_genome):
    mono = TrialRunner(CpgBipedDiagram(controller="monolithic",
                                       controller_config=ControllerConfig(log_period=0.01)))
    result = mono.run(example_genome.replace(signal=1, w_e=5.0, w_f=5.0),
                      TrialConfig(duration=1.0))
    assert not result.failed and "concentrations" not in result.logs
    floating = TrialRunner(CpgBipedDiagram(robot=RobotConfig(base="floating"),
                                           controller_config=ControllerConfig(log_period=0.0)))
    result = floating.run(example_genome, TrialConfig(duration=1.0))
    assert not result.failed and result.sim_time_s == pytest.approx(1.0)
    # Out of the plane: the roll, heading and sideways drift, measured (None in the plane).
    assert all(math.isfinite(v) for v in (result.roll_amplitude_deg, result.heading_drift_deg,
                                          result.lateral_drift_m))
    assert result.feet_overlap_share == 0.0  # the URDF's feet never share a y
    planar = TrialRunner(CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0)))
    flat = planar.run(example_genome, TrialConfig(duration=1.0))
    assert (flat.roll_amplitude_deg, flat.heading_drift_deg, flat.lateral_drift_m,
            flat.feet_overlap_share) == (None, None, None, None)
    # The ground incline reads the feet's pitch from the planar state: refused here.
    with pytest.raises(ValueError, match="incline_source 1 .* needs the planar base"):
        floating.run(example_genome.replace(incline_source=1), TrialConfig(duration=1.0))


def test_the_out_of_plane_readings_against_poses_set_by_hand(example_genome):
    """The torso's roll, the waist's yaw and y, read back from a pose set by hand (the
    torso joint about the forward axis, the study's, rolls the torso alone)."""
    from pydrake.math import RigidTransform, RollPitchYaw
    built = CpgBipedDiagram(robot=RobotConfig(base="floating", torso_axis="forward"),
                            controller_config=ControllerConfig(log_period=0.0))
    runner = TrialRunner(built)
    plant = built.biped.plant
    context = plant.GetMyMutableContextFromRoot(runner.context)
    plant.SetFreeBodyPose(context, built.biped.waist, RigidTransform(
        RollPitchYaw(0.0, 0.0, 0.3), [1.0, -0.25, 1.0]))
    torso_joint = built.biped.joints[0]
    torso_joint.set_angle(context, 0.2)
    roll, yaw, y, overlap = runner._out_of_plane(context)
    assert abs(roll) == pytest.approx(0.2, abs=1e-12)  # the joint's sign is the URDF axis'
    assert yaw == pytest.approx(0.3, abs=1e-12) and y == pytest.approx(-0.25, abs=1e-12)
    assert overlap == 0.0  # the URDF's feet, side by side


def test_the_out_of_plane_metrics_by_hand():
    from nmcpg_drake.trial import _out_of_plane_metrics
    t = np.array([0.5, 1.0, 1.5, 2.0])
    samples = np.array([[0.9, 0.0, 0.0, 0.0],  # before 1 s: not in the roll's amplitude
                        [0.1, 0.1, 0.01, 1.0], [-0.3, -0.2, 0.02, 0.0], [0.2, 3.1, 0.05, 0.0]])
    metrics = _out_of_plane_metrics(t, samples, (0.0, 3.0, 0.0), np.full((2, 4), 0.01))
    assert metrics["roll_amplitude_deg"] == pytest.approx(math.degrees(0.25))
    # yaw from 3.0 rad: to 0.1 is 2.9, to -0.2 wraps to 2 pi - 3.2 = 3.083, to 3.1 is 0.1
    assert metrics["heading_drift_deg"] == pytest.approx(math.degrees(2 * math.pi - 3.2))
    assert metrics["lateral_drift_m"] == pytest.approx(0.05)
    assert metrics["feet_overlap_share"] == pytest.approx(0.25)  # 1 of the 4 checks
    # Too short for a period, and no foot ever down: neither the sway's nor the stride's.
    assert (metrics["sway_period_s"], metrics["stride_period_s"]) == (None, None)


def test_continuous_and_discrete_cpg_agree_at_first(example_genome):
    results = []
    for discrete in (True, False):
        built = CpgBipedDiagram(robot=RobotConfig(),
                                numerics=Numerics(control_period=0.001, cpg_substeps=1),
                                controller_config=ControllerConfig(discrete=discrete,
                                                                   log_period=0.01))
        results.append(TrialRunner(built).run(example_genome, TrialConfig(duration=0.3)))
    np.testing.assert_allclose(results[0].logs["cpg_state"], results[1].logs["cpg_state"],
                               atol=0.05)


def test_compound_course_distance_is_along_the_ground(example_genome):
    built = CpgBipedDiagram(terrain=TerrainConfig(kind="compound"),
                            controller_config=ControllerConfig(log_period=0.0))
    result = TrialRunner(built).run(example_genome, TrialConfig(duration=1.0))
    assert not result.failed
    assert result.distance_m > 0  # starts with 0.3 m/s forward


def test_hip_default_weights_replace_the_genomes(example_genome):
    from nmcpg_drake.model.network import HIP_L, HIP_R, ext, flex
    genome = example_genome.replace(c_nm1=0.0, c_nm2=0.0, c_nm3=0.0, c_nm4=0.0)
    built = CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.01, fused=True))
    runner = TrialRunner(built)
    own = runner.run(genome, TrialConfig(duration=1.0))
    same = runner.run(genome, TrialConfig(duration=1.0, hip_default_weights=[
        genome.wd_hip_ext, genome.wd_hip_flex]))
    np.testing.assert_array_equal(same.logs["plant_state"], own.logs["plant_state"])
    moved = runner.run(genome, TrialConfig(duration=1.0, hip_default_weights=[3.5, -0.5]))
    # No NM has a concentration, so the logged weights are the given ones throughout
    # (outside the gene's [0, 2]: the receptors' reach), and the other synapses keep w_d.
    weights = moved.logs["weights"]
    np.testing.assert_array_equal(weights[[ext(HIP_L), ext(HIP_R)]], 3.5)
    np.testing.assert_array_equal(weights[[flex(HIP_L), flex(HIP_R)]], -0.5)
    others = [i for i in range(14) if i not in (ext(HIP_L), ext(HIP_R), flex(HIP_L),
                                                flex(HIP_R))]
    np.testing.assert_array_equal(weights[others], own.logs["weights"][others])
    assert not np.allclose(moved.logs["plant_state"], own.logs["plant_state"])


def test_bad_trial_config_raises(runner, example_genome):
    with pytest.raises(ValueError, match=r"duration must be in \(0, 600\] s"):
        runner.run(example_genome, TrialConfig(duration=-1.0))
    with pytest.raises(ValueError, match="push window"):
        runner.run(example_genome, TrialConfig(push=PushConfig(force=1, start=2, end=1)))
    with pytest.raises(ValueError, match="knock-out takes NM numbers 1-4"):
        runner.run(example_genome, TrialConfig(knockout=[5]))
    with pytest.raises(ValueError, match="hip_default_weights takes"):
        runner.run(example_genome, TrialConfig(hip_default_weights=[1.0]))
    with pytest.raises(ValueError, match="hip_default_weights takes"):
        runner.run(example_genome, TrialConfig(hip_default_weights=[1.0, float("nan")]))
    with pytest.raises(ValueError, match="unknown controller"):
        CpgBipedDiagram(controller="pid")


@pytest.mark.parametrize("genome_file, reason", [
    # An earlier stage-2 champion: under TAMSI at a 4-ms step its state blows up within a
    # second.
    ("tests/data/diverges_with_tamsi_4ms.json", "diverged"),
    # The example genome: TAMSI's solver gives up.
    ("example", "failed to converge"),
])
def test_failed_simulation_is_a_failure_not_a_distance(genome_file, reason):
    from nmcpg_drake.model.genome import load_genome_named
    root = REPO
    path = root / genome_file
    genome = load_genome_named(str(path) if path.exists() else genome_file).genome
    # On the legacy contact (a record without named contact), where TAMSI fails so.
    built = CpgBipedDiagram(robot=RobotConfig(sole_contacts="corners"),
                            numerics=Numerics.from_record(
                                {"plant_time_step_s": 0.004, "contact_approximation": "tamsi"}),
                            controller_config=ControllerConfig(log_period=0.0))
    result = TrialRunner(built).run(genome, TrialConfig(duration=5.0))
    assert result.failed and reason in result.failure_reason
    assert result.distance_m == 0.0 and result.sim_time_s < 5.0


@pytest.mark.parametrize("source", [0, 1])
def test_monolithic_hip_feedback_reads_the_incline_neuron(source):
    """The baseline's eqs 9-10 are fed with the incline neuron's reading: with source 1
    the ground's incline (on -5 deg, +5 deg, what the start stands on), with 0 the torso's
    pitch; the torso's posture reflex reads the torso's pitch either way."""
    built = CpgBipedDiagram(controller="monolithic",
                            terrain=TerrainConfig(kind="slope", slope_deg=-5.0),
                            controller_config=ControllerConfig(log_period=0.0))
    runner = TrialRunner(built)
    genome = Genome(signal=1, w_e=2.0, w_f=3.0, posture_gain=1.5, incline_source=source)
    runner.reset(genome, TrialConfig())
    runner.simulator.Initialize()  # the neuron's state is set to its input
    context = runner.context
    feedback = built.systems["incline_feedback"]
    sensor = built.systems["incline_sensor"]
    torso = sensor.get_incline_output_port().Eval(sensor.GetMyContextFromRoot(context))[0]
    feed = feedback.get_feedback_output_port().Eval(feedback.GetMyContextFromRoot(context))
    reading = np.radians(5.0) if source == 1 else torso
    assert abs(torso - np.radians(5.0)) > 0.01  # the two readings differ at the start
    np.testing.assert_allclose(feed[[2, 4]], 2.0 * reading, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(feed[[3, 5]], -3.0 * reading, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(feed[[0, 1]], [1.5 * torso, -1.5 * torso], rtol=1e-12)


def test_a_diagram_from_a_genome_file_takes_its_controller_genome_and_numerics():
    from nmcpg_drake.model.genome import load_genome_named
    genome_file = load_genome_named("monolithic")
    dut = CpgBipedDiagram.from_genome_file(
        genome_file, controller_config=ControllerConfig(log_period=0.0, fused=True))
    assert dut.controller == "monolithic" and dut.numerics == genome_file.numerics
    assert dut.robot == genome_file.robot
    assert dut.biped.plant.time_step() == genome_file.numerics.plant.multibody.time_step
    oracle = CpgBipedDiagram(controller="monolithic", robot=genome_file.robot,
                             numerics=genome_file.numerics,
                             controller_config=ControllerConfig(log_period=0.0, fused=True))
    trial = TrialConfig(duration=1.0)
    assert (TrialRunner(dut).run(genome_file.genome, trial).distance_m
            == TrialRunner(oracle).run(genome_file.genome, trial).distance_m)


def test_the_controller_composes_in_the_callers_own_builder():
    """add_biped and add_cpg_controller on a DiagramBuilder of one's own, with a system of
    one's own beside them (a logger of the torques): the same trial, bit for bit, as the
    convenience diagram's."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import LogVectorOutput
    from nmcpg_drake.builder import add_cpg_controller
    from nmcpg_drake.model.biped import add_biped
    from nmcpg_drake.model.genome import load_genome_named
    from nmcpg_drake.model.terrain import Terrain
    from nmcpg_drake.trial import initial_joint_angles
    genome_file = load_genome_named("stage2")
    config = ControllerConfig(log_period=0.0, fused=True)
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig()),
                      robot=genome_file.robot, plant_config=genome_file.numerics.plant)
    dut = add_cpg_controller(builder, biped, controller=genome_file.controller,
                             genome=genome_file.genome, controller_config=config,
                             numerics=genome_file.numerics)
    assert set(dut.log_sources) >= {"torques", "cpg_state", "weights", "concentrations"}
    torques = LogVectorOutput(dut.torques_port, builder, 0.008)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    dut.set_genome(context, genome_file.genome)
    trial = TrialConfig(duration=1.0)
    biped.set_pose(context, joint_angles=initial_joint_angles(trial),
                   forward_velocity=trial.forward_velocity)
    biped.plant.get_applied_spatial_force_input_port().FixValue(
        biped.plant.GetMyMutableContextFromRoot(context), [])
    simulator.AdvanceTo(1.0)
    mine = biped.plant.GetPositions(biped.plant.GetMyContextFromRoot(context))
    oracle = CpgBipedDiagram.from_genome_file(genome_file, controller_config=config)
    runner = TrialRunner(oracle)
    runner.run(genome_file.genome, trial)
    theirs = oracle.biped.plant.GetPositions(oracle.biped.plant.GetMyContextFromRoot(
        runner.context))
    np.testing.assert_array_equal(mine, theirs)
    assert torques.FindLog(context).data().shape[0] == 7


def test_a_genome_files_numerics_travel_with_it_whole():
    """One record, plant and controller: a file made at a 10-ms control period with 5
    substeps and a 3-ms plant step is walked so, not at today's 8 ms, 4 and 4 ms; the
    record a file stores reads back equal; a bad one is refused in one line."""
    import pytest
    from nmcpg_drake.model.genome import GenomeError, GenomeFile, Genome
    numerics = Numerics(plant=PlantConfig().replace(time_step=0.003), control_period=0.01,
                        cpg_substeps=5)
    file = GenomeFile(genome=Genome(), metadata={"numerics": numerics.record()})
    assert file.numerics == numerics
    assert Numerics.from_record(numerics.record()) == numerics
    dut = CpgBipedDiagram.from_genome_file(file, controller_config=ControllerConfig(
        log_period=0.0, fused=True))
    controller = dut.systems["controller"]
    assert (controller._period, controller._substeps) == (0.01, 5)
    assert dut.biped.plant.time_step() == 0.003
    # A file without a record: the reference plant, today's control numerics.
    assert GenomeFile(genome=Genome()).numerics == Numerics(plant=REFERENCE_PLANT)
    assert GenomeFile(genome=Genome()).robot == REFERENCE_ROBOT
    for bad in ({"control_period_s": 0.5}, {"cpg_substeps": 0}, {"plant_time_step_s": -1}):
        with pytest.raises(GenomeError, match="bad numerics"):
            GenomeFile(genome=Genome(), metadata={"numerics": bad}).numerics
    # A plant built from other numerics than the controller's is refused.
    from pydrake.systems.framework import DiagramBuilder
    from nmcpg_drake.builder import add_cpg_controller
    from nmcpg_drake.model.biped import add_biped
    from nmcpg_drake.model.terrain import Terrain
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig()),
                      plant_config=PlantConfig().replace(time_step=0.002))
    with pytest.raises(ValueError, match="build both from one Numerics"):
        add_cpg_controller(builder, biped, numerics=numerics)


def test_the_waist_roll_from_quaternions_against_drakes_roll_pitch_yaw():
    from pydrake.math import RollPitchYaw
    from nmcpg_drake.gait import waist_roll
    angles = [(0.3, 0.0, 0.0), (-0.4, 0.2, 1.0), (0.1, -0.5, -2.5), (1.2, 0.3, 3.0)]
    quaternions = np.array([RollPitchYaw(*a).ToQuaternion().wxyz() for a in angles]).T
    np.testing.assert_allclose(waist_roll(quaternions), [a[0] for a in angles], atol=1e-12)


def test_the_walk_figure_adds_the_sway_on_the_floating_base(example_genome, tmp_path):
    """On the floating base the figure has a fifth panel, the lateral sway: a taller
    image (11 against 9 inches at 110 dpi)."""
    from matplotlib.image import imread
    from nmcpg_drake.gait import gait_metrics, waist_roll
    from nmcpg_drake.plots import plot_walk
    heights = {}
    for base in ("planar", "floating"):
        built = CpgBipedDiagram(robot=RobotConfig(base=base, torso_axis="forward"),
                                controller_config=ControllerConfig(log_period=0.01,
                                                                   fused=True))
        result = TrialRunner(built).run(example_genome, TrialConfig(duration=1.5))
        plot_walk(result.logs, built, tmp_path / f"{base}.png")
        heights[base] = imread(tmp_path / f"{base}.png").shape[0]
        # The gait's sway metrics: on the floating base only, half the waist's roll range
        # after the first second.
        metrics = gait_metrics(result.logs, built)
        assert ("waist_roll_amplitude_deg" in metrics) == (base == "floating")
        if base == "floating":
            keep = result.logs["time"] >= 1.0
            roll = waist_roll(result.logs["plant_state"][:4, keep])
            assert metrics["waist_roll_amplitude_deg"] == pytest.approx(
                np.degrees(0.5 * np.ptp(roll)), rel=1e-12)
    assert heights == {"planar": 990, "floating": 1210}


def test_a_stall_ends_a_trial_where_the_robot_stopped_going():
    """A long-foot champion that takes a few steps and stands (runs/foot/long_s2, kept in
    tests/data): with a 3-s stall window its trial ends at the first check where the waist
    went less than STALL_DISTANCE_M in the 3 s before, read off the same trial run whole;
    up to there the two are one trajectory. A walk does not stall."""
    from nmcpg_drake.model.genome import load_genome
    from nmcpg_drake.trial import CHECK_INTERVAL_S, STALL_DISTANCE_M
    stander = load_genome(REPO / "tests/data/long_foot_stander.json")
    runner = TrialRunner(CpgBipedDiagram.from_genome_file(
        stander, controller_config=ControllerConfig(log_period=CHECK_INTERVAL_S, fused=True)))
    whole = runner.run(stander.genome, TrialConfig(duration=15.0))
    stalled = runner.run(stander.genome, TrialConfig(duration=15.0, stall_window=3.0))
    assert not whole.stalled and not whole.fell and whole.sim_time_s == 15.0
    assert stalled.stalled and not stalled.fell and stalled.sim_time_s < 15.0
    t, x = whole.logs["time"], whole.logs["plant_state"][0]  # the planar base's x
    checks = np.arange(1, len(t)) * CHECK_INTERVAL_S  # the trial's check times
    first = next(k for k in range(len(checks)) if checks[k] >= 3.0 and abs(
        x[k + 1] - x[np.searchsorted(t, checks[k] - 3.0 + 1e-9) - 1]) < STALL_DISTANCE_M)
    assert stalled.sim_time_s == pytest.approx(checks[first])
    n = len(stalled.logs["time"])
    np.testing.assert_array_equal(stalled.logs["plant_state"], whole.logs["plant_state"][:, :n])
    walker = load_genome(REPO / "tests/data/walker.json")
    walk = TrialRunner(CpgBipedDiagram.from_genome_file(walker)).run(
        walker.genome, TrialConfig(duration=8.0, stall_window=3.0))
    assert not walk.stalled and walk.distance_m > 1.0
    with pytest.raises(ValueError, match="stall_window must be in"):
        runner.run(stander.genome, TrialConfig(duration=5.0, stall_window=6.0))


def test_a_replay_is_seen_from_the_side_or_from_behind(example_genome):
    """One recording, two pages: the camera framing the walk from the side, or from
    behind the start (where a robot out of the plane is seen swaying); an unknown view is
    refused by name."""
    from pydrake.geometry import Meshcat
    built = CpgBipedDiagram(robot=RobotConfig(base="floating"), meshcat=Meshcat(),
                            controller_config=ControllerConfig(log_period=0.01, fused=True))
    built.start_replay()
    runner = TrialRunner(built)
    runner.run(example_genome, TrialConfig(duration=0.3))
    side = built.finish_replay(runner.context)
    behind = built.replay_view(runner.context, "behind")
    assert "<html" in side.lower() and side != behind
    assert built.replay_view(runner.context, "side") == side
    with pytest.raises(ValueError, match="unknown view 'above'; choose one of side, behind"):
        built.replay_view(runner.context, "above")
