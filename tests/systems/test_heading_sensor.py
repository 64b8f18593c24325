"""HeadingSensor against rotations set by hand, and in the plant."""

import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from nmcpg_drake.systems.heading_sensor import HeadingSensor
from tests.systems._posed import posed_waist


def _heading(pose, body_index=1):
    dut = HeadingSensor(body_index=body_index)
    context = dut.CreateDefaultContext()
    dut.get_body_poses_input_port().FixValue(context, [RigidTransform(), pose])
    return dut.get_heading_output_port().Eval(context)[0]


@pytest.mark.parametrize("angle", [-2.5, -0.4, 0.0, 0.05, 1.2, 3.0])
def test_hand_set_headings(angle):
    # A rotation about +z (up) turns the forward axis towards +y, the robot's left: > 0.
    assert _heading(RigidTransform(RotationMatrix.MakeZRotation(angle), [1, 2, 3])) == (
        pytest.approx(angle, abs=1e-12))


@pytest.mark.parametrize("angle", [-0.3, 0.0, 0.25])
def test_roll_and_pitch_do_not_change_the_heading(angle):
    # Rolled 0.3 rad, pitched 0.4 rad, then turned: the heading is the turn alone.
    assert _heading(RigidTransform(RollPitchYaw(0.3, 0.4, angle), [0, 0, 0])) == (
        pytest.approx(angle, abs=1e-12))
    assert _heading(RigidTransform(RollPitchYaw(-0.2, 0.0, 0.0), [0, 0, 0])) == 0.0


def test_turning_left_in_the_plant():
    """The 3D robot's waist turned by hand: the sensor wired in the diagram of parts reads
    it, and its forward axis points to +y's side (its left)."""
    built, context, rotation = posed_waist(0.0, 0.0, 0.3)
    assert rotation[1, 0] > 0  # the forward axis's y
    sensor = built.systems["heading_sensor"]
    assert sensor.get_heading_output_port().Eval(
        sensor.GetMyContextFromRoot(context))[0] == pytest.approx(0.3, abs=1e-12)
