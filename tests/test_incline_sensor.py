import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from nmcpg_drake.biped import JOINTS
from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.incline_sensor import InclineSensor
from nmcpg_drake.terrain import TerrainConfig


@pytest.mark.parametrize("pitch", [-0.7, -0.1, 0.0, 0.05, 0.4, 1.2])
def test_hand_set_rotations(pitch):
    dut = InclineSensor(body_index=1)
    context = dut.CreateDefaultContext()
    # Body 1 pitched about +y (a rotation about y tips the up axis towards +x, forward).
    poses = [RigidTransform(), RigidTransform(RotationMatrix.MakeYRotation(pitch), [1, 2, 3])]
    dut.get_body_poses_input_port().FixValue(context, poses)
    np.testing.assert_allclose(dut.get_incline_output_port().Eval(context), [pitch], atol=1e-12)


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
