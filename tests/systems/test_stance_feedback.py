"""StanceFeedback against feeds worked out by hand."""

import numpy as np
import pytest

from nmcpg_drake.model.network import NEURON_NAMES
from nmcpg_drake.systems.stance_feedback import StanceFeedback, StanceFeedbackParams

LEGS_V = ((3, 5, 7), (4, 6, 8))  # a made-up robot's legs (hip, knee, ankle) in its 9 velocities


def make_dut(params=StanceFeedbackParams()):
    return StanceFeedback(params=params, num_velocities=9, leg_velocity_indices=LEGS_V)


def _feed(forces, gains=(0.0, 0.0, 0.0), *, threshold=1.0, torso_gain=0.0):
    dut = make_dut(StanceFeedbackParams(gains=gains, threshold=threshold,
                                        torso_gain=torso_gain))
    context = dut.CreateDefaultContext()
    dut.get_contact_forces_input_port().FixValue(context, forces)
    return dict(zip(NEURON_NAMES, dut.get_feedback_output_port().Eval(context)))


def _forces(left, right, base=0.0):
    forces = np.full(9, base)
    forces[list(LEGS_V[0])] = left
    forces[list(LEGS_V[1])] = right
    return forces


def test_a_standing_leg_excites_its_extensors_and_inhibits_its_flexors():
    # The left leg's |torques| sum to 1.5 N m > 1: it stands; the right's to 0.
    feed = _feed(_forces((0.5, -0.5, 0.5), (0.0, 0.0, 0.0), base=80.0), (0.5, 1.25, 2.0))
    expected = dict.fromkeys(NEURON_NAMES, 0.0)
    expected.update(left_hip_ext=0.5, left_hip_flex=-0.5, left_knee_ext=1.25,
                    left_knee_flex=-1.25, left_ankle_ext=2.0, left_ankle_flex=-2.0)
    assert feed == pytest.approx(expected, abs=0)
    feed = _feed(_forces((-3.0, 0, 0), (0, 0, 40.0)), (0.5, 0.0, 0.0))  # both stand
    assert {n for n, v in feed.items() if v} == {"left_hip_ext", "left_hip_flex",
                                                  "right_hip_ext", "right_hip_flex"}
    assert feed["right_hip_ext"] == 0.5 and feed["right_hip_flex"] == -0.5


def test_the_foot_that_alone_stands_drives_the_torso():
    # k_t = 1.5: the right leg alone standing feeds +1.5 to the torso's extensor (with the
    # forward torso axis, rolling it right, over that foot), the left alone the reverse,
    # both or neither nothing; the legs' own gains are independent of it.
    right, left = _forces(0.0, (0.0, 2.0, 0.0)), _forces((0.0, 0.0, -2.0), 0.0)
    for forces, sign in ((right, 1.0), (left, -1.0), (_forces(2.0, 2.0), 0.0),
                         (np.zeros(9), 0.0)):
        feed = _feed(forces, torso_gain=1.5)
        assert (feed["torso_joint_ext"], feed["torso_joint_flex"]) == (1.5 * sign, -1.5 * sign)
        assert not any(v for n, v in feed.items() if not n.startswith("torso"))
    feed = _feed(left, (0.5, 0.0, 0.0), torso_gain=-2.0)
    assert (feed["torso_joint_ext"], feed["torso_joint_flex"], feed["left_hip_ext"]) == (2.0, -2.0, 0.5)
    assert StanceFeedbackParams(torso_gain=-2.0).active
    assert not StanceFeedbackParams().active


def test_the_threshold_separates_a_touch_from_a_stance():
    forces = _forces((0.3, 0.3, 0.3), (0.0, 0.0, 0.0))  # 0.9 N m on the left leg
    assert not any(_feed(forces, (1.0, 1.0, 1.0)).values())
    assert _feed(forces, (1.0, 1.0, 1.0), threshold=0.8)["left_hip_ext"] == 1.0


def test_no_stance_or_no_gain_feeds_nothing():
    np.testing.assert_array_equal(list(_feed(np.zeros(9), (1.0, 1.0, 1.0)).values()), 0.0)
    np.testing.assert_array_equal(
        list(_feed(_forces(5.0, 5.0), (0.0, 0.0, 0.0)).values()), 0.0)


def test_a_negative_gain_reverses_the_feed():
    feed = _feed(_forces((2.0, 0, 0), (0, 0, 0)), (-0.75, 0.0, 0.0))
    assert feed["left_hip_ext"] == -0.75 and feed["left_hip_flex"] == 0.75


def test_a_leg_in_the_air_is_fed_nothing():
    # The left leg stands (1.5 N m), the right is in the air: only the left's neurons fed.
    feed = _feed(_forces((0.5, -0.5, 0.5), (0.0, 0.0, 0.0)), (0.25, 1.0, 2.0))
    assert {n for n, v in feed.items() if v} == {
        f"left_{j}_{k}" for j in ("hip", "knee", "ankle") for k in ("ext", "flex")}


def test_the_parameters_are_per_context():
    dut = make_dut()
    context = dut.CreateDefaultContext()
    dut.get_contact_forces_input_port().FixValue(context, _forces(0.0, 2.0))
    dut.set_params(context, StanceFeedbackParams(gains=(0.0, 0.0, 3.0)))
    feed = dict(zip(NEURON_NAMES, dut.get_feedback_output_port().Eval(context)))
    assert feed["right_ankle_ext"] == 3.0 and feed["right_ankle_flex"] == -3.0
    assert feed["left_ankle_ext"] == 0.0


@pytest.mark.parametrize("kwargs, message", [
    (dict(gains=(1.0, 1.0)), "three finite gains"),
    (dict(gains=(1.0, float("nan"), 1.0)), "three finite gains"),
    (dict(threshold=0.0), "threshold must be > 0 N m"),
    (dict(torso_gain=float("inf")), "stance torso gain must be finite")])
def test_bad_parameters_raise(kwargs, message):
    with pytest.raises(ValueError, match=message):
        StanceFeedbackParams(**kwargs)


def test_bad_indices_raise():
    ports = dict(num_velocities=9)
    with pytest.raises(ValueError, match="hip, knee and ankle velocity indices"):
        StanceFeedback(leg_velocity_indices=((0, 1, 2),), **ports)
    with pytest.raises(ValueError, match=r"each in \[0, 9\)"):
        StanceFeedback(leg_velocity_indices=((0, 1, 2), (3, 4, 9)), **ports)
