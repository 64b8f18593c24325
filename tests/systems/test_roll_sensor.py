"""RollSensor against rotations set by hand, and in the plant."""

import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from nmcpg_drake.systems.roll_sensor import RollSensor
from tests.systems._posed import posed_waist


def _roll(pose, body_index=1):
    dut = RollSensor(body_index=body_index)
    context = dut.CreateDefaultContext()
    dut.get_body_poses_input_port().FixValue(context, [RigidTransform(), pose])
    return dut.get_roll_output_port().Eval(context)[0]


@pytest.mark.parametrize("angle", [-0.6, -0.05, 0.0, 0.1, 0.9])
def test_hand_set_rolls(angle):
    # A rotation about +x (forward) lifts the left (+y) side: the body leans right, > 0.
    assert _roll(RigidTransform(RotationMatrix.MakeXRotation(angle), [1, 2, 3])) == (
        pytest.approx(angle, abs=1e-12))


@pytest.mark.parametrize("angle", [-0.3, 0.0, 0.25])
def test_pitch_and_heading_do_not_change_the_roll(angle):
    # Rolled, then pitched 0.4 rad, then turned 1.1 rad: the roll is the body's own.
    assert _roll(RigidTransform(RollPitchYaw(angle, 0.4, 1.1), [0, 0, 0])) == (
        pytest.approx(angle, abs=1e-12))


def test_leaning_right_in_the_plant():
    """The 3D robot's waist rolled by hand: the sensor wired in the diagram of parts reads
    it, and its up axis tilts towards -y (its right)."""
    built, context, rotation = posed_waist(0.2, 0.0, 0.0)
    assert rotation[1, 2] < 0  # the up axis's y
    sensor = built.systems["roll_sensor"]
    assert sensor.get_roll_output_port().Eval(
        sensor.GetMyContextFromRoot(context))[0] == pytest.approx(0.2, abs=1e-12)
