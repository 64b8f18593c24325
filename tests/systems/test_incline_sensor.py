import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from nmcpg_drake.model.biped import JOINTS
from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.systems.incline_sensor import InclineSensor, pitch, planar_pitch_map, state_pitch
from nmcpg_drake.model.terrain import TerrainConfig


@pytest.mark.parametrize("pitch", [-0.7, -0.1, 0.0, 0.05, 0.4, 1.2])
def test_hand_set_rotations(pitch):
    dut = InclineSensor(body_index=1)
    context = dut.CreateDefaultContext()
    # Body 1 pitched about +y (a rotation about y tips the up axis towards +x, forward).
    poses = [RigidTransform(), RigidTransform(RotationMatrix.MakeYRotation(pitch), [1, 2, 3])]
    dut.get_body_poses_input_port().FixValue(context, poses)
    np.testing.assert_allclose(dut.get_incline_output_port().Eval(context), [pitch], atol=1e-12)


@pytest.mark.parametrize("heading", [0.5, 1.5708, -2.5, 3.1])
@pytest.mark.parametrize("lean", [-0.4, 0.0, 0.3])
def test_a_turned_body_reads_its_own_lean(heading, lean):
    """In 3D: leaning forward by ``lean`` after turning by ``heading`` reads ``lean`` (the
    world's x-z plane would read less, nothing at 90 deg)."""
    dut = InclineSensor(body_index=0)
    context = dut.CreateDefaultContext()
    dut.get_body_poses_input_port().FixValue(
        context, [RigidTransform(RollPitchYaw(0.0, lean, heading), [0, 0, 0])])
    np.testing.assert_allclose(dut.get_incline_output_port().Eval(context), [lean], atol=1e-12)


@pytest.mark.parametrize("roll", [-0.5, 0.2])
@pytest.mark.parametrize("lean", [-0.4, 0.3, 2.0])
def test_a_rolled_body_reads_its_own_lean(roll, lean):
    """The study's torso rolls on the forward axis: its pitch is still its forward axis's
    (beyond 90 deg too, the roll taken within +-90 deg)."""
    dut = InclineSensor(body_index=0)
    context = dut.CreateDefaultContext()
    rotation = RotationMatrix.MakeYRotation(lean) @ RotationMatrix.MakeXRotation(roll)
    dut.get_body_poses_input_port().FixValue(context, [RigidTransform(rotation, [0, 0, 0])])
    np.testing.assert_allclose(dut.get_incline_output_port().Eval(context), [lean], atol=1e-12)


def test_roll_and_yaw_do_not_read_as_pitch():
    dut = InclineSensor(body_index=0)
    context = dut.CreateDefaultContext()
    dut.get_body_poses_input_port().FixValue(
        context, [RigidTransform(RollPitchYaw(0.0, 0.0, 0.8), [0, 0, 0])])
    np.testing.assert_allclose(dut.get_incline_output_port().Eval(context), [0.0], atol=1e-12)


@pytest.mark.parametrize("slope_deg", [0.0, 5.0, -5.0])
@pytest.mark.parametrize("base_pitch, torso_angle, expected", [
    (0.0, 0.0, 0.0),      # upright
    (0.2, 0.0, 0.2),      # whole body leaning forward
    (0.2, 0.1, 0.1),      # torso extended (leaning back) 0.1 rad on a forward-leaning waist
    (0.0, 0.3, -0.3),     # torso leaning back
])
def test_in_the_plant(slope_deg, base_pitch, torso_angle, expected):
    built = CpgBipedDiagram(terrain=TerrainConfig(kind="slope", slope_deg=slope_deg),
                            controller_config=ControllerConfig(log_period=0.0))
    context = built.diagram.CreateDefaultContext()
    angles = np.zeros(len(JOINTS))
    angles[0] = torso_angle
    built.biped.set_pose(context, joint_angles=angles, pitch=base_pitch)
    dut = built.systems["incline_sensor"]
    reading = dut.get_incline_output_port().Eval(dut.GetMyContextFromRoot(context))
    # Relative to gravity, not to the ground: the slope does not change the reading.
    np.testing.assert_allclose(reading, [expected], atol=1e-12)


def test_state_reading_equals_pose_reading():
    """The planar pitch map (sum of the chain's angles) against the pose, at random states,
    and the sensor in its state mode against the same oracle."""
    built = CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0))
    plant = built.biped.plant
    torso = plant.GetBodyByName("torso")
    pitch_map = planar_pitch_map(plant, torso)
    # Base pitch (planar joint's angle, index 2) minus the torso joint's extension angle.
    expected_map = np.zeros(plant.num_multibody_states())
    expected_map[2] = 1.0
    expected_map[plant.GetJointByName("torso_joint").position_start()] = -1.0
    np.testing.assert_array_equal(pitch_map, expected_map)
    dut = InclineSensor(body_index=int(torso.index()), pitch_map=pitch_map)
    assert dut.get_body_poses_input_port() is None
    dut_context = dut.CreateDefaultContext()
    plant_context = plant.CreateDefaultContext()
    rng = np.random.default_rng(3)
    for _ in range(20):
        x = rng.uniform(-1.5, 1.5, plant.num_multibody_states())
        plant.SetPositionsAndVelocities(plant_context, x)
        oracle = pitch(plant.EvalBodyPoseInWorld(plant_context, torso))
        dut.get_plant_state_input_port().FixValue(dut_context, x)
        np.testing.assert_allclose(dut.get_incline_output_port().Eval(dut_context), [oracle],
                                   atol=1e-12)


def test_state_pitch_wraps_to_one_turn():
    pitch_map = np.array([1.0, 1.0])
    assert state_pitch(np.array([3.0, 1.0]), pitch_map) == pytest.approx(4.0 - 2 * np.pi)
    assert state_pitch(np.array([-3.0, -1.0]), pitch_map) == pytest.approx(2 * np.pi - 4.0)


def test_no_pitch_map_for_a_floating_base():
    built = CpgBipedDiagram(robot=RobotConfig(base="floating"),
                            controller_config=ControllerConfig(log_period=0.0))
    plant = built.biped.plant
    assert planar_pitch_map(plant, plant.GetBodyByName("torso")) is None
    # The sensor then reads the pose.
    assert built.systems["incline_sensor"].get_body_poses_input_port() is not None
