import numpy as np
import pytest

from nmcpg_drake.systems.incline_feedback import InclineFeedback, InclineFeedbackParams


def _feedback(params, **inputs):
    """The feedback output of an InclineFeedback with ``params``, each named input port
    fixed at its value and every other left unconnected."""
    dut = InclineFeedback(params=params)
    context = dut.CreateDefaultContext()
    for name, value in inputs.items():
        dut.GetInputPort(name).FixValue(context, [value])
    return dut.get_feedback_output_port().Eval(context)


@pytest.mark.parametrize("signal", [-1, 0, 1])
def test_eqs_9_10_from_the_reading_and_the_reflex_from_the_incline(signal):
    dut = InclineFeedback(params=InclineFeedbackParams(signal=signal, w_e=3.0, w_f=5.0,
                                                       posture_gain=2.0))
    context = dut.CreateDefaultContext()
    dut.get_incline_input_port().FixValue(context, [0.1])  # the torso's pitch
    dut.get_incline_reading_input_port().FixValue(context, [-0.04])  # the incline neuron's
    dut.get_roll_input_port().FixValue(context, [0.3])  # no roll gain: the roll feeds nothing
    expected = np.zeros(14)
    expected[[2, 4]] = signal * 3.0 * -0.04  # hip extensors (eq 9), from the reading
    expected[[3, 5]] = -signal * 5.0 * -0.04  # hip flexors (eq 10)
    expected[0], expected[1] = 2.0 * 0.1, -2.0 * 0.1  # torso ext / flex, from the incline
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected)


def test_the_sway_feeds_the_hips_antisymmetrically_and_the_torso():
    dut = InclineFeedback(params=InclineFeedbackParams(signal=0, w_e=3.0, w_f=5.0,
                                                       posture_gain=2.0, roll_hip_gain=4.0,
                                                       roll_torso_gain=-1.5))
    context = dut.CreateDefaultContext()
    dut.get_incline_input_port().FixValue(context, [0.1])
    dut.get_incline_reading_input_port().FixValue(context, [-0.04])
    dut.get_roll_input_port().FixValue(context, [0.05])  # leaning right, onto the right foot
    expected = np.zeros(14)
    expected[2], expected[3] = -4.0 * 0.05, 4.0 * 0.05  # the left hip: ext -, flex + (swing)
    expected[4], expected[5] = 4.0 * 0.05, -4.0 * 0.05  # the right hip: ext +, flex -
    expected[0] = 2.0 * 0.1 - 1.5 * 0.05  # the torso: the posture reflex and the sway
    expected[1] = -2.0 * 0.1 + 1.5 * 0.05
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected,
                               rtol=1e-14)


def test_the_heading_feeds_the_hips_as_the_sway_does():
    """Turned 0.2 rad left, leaning 0.05 rad right: each hip's term is the sway's plus
    k_yh times the heading, in the same antisymmetric pattern; the torso takes the sway
    alone. Without its gain the heading port is not read (left unconnected)."""
    params = InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, roll_hip_gain=4.0,
                                   roll_torso_gain=-1.5, heading_hip_gain=-0.7)
    hip = 4.0 * 0.05 - 0.7 * 0.2
    expected = np.zeros(14)
    expected[2], expected[3] = -hip, hip  # the left hip: ext -, flex +
    expected[4], expected[5] = hip, -hip  # the right hip: ext +, flex -
    expected[0], expected[1] = -1.5 * 0.05, 1.5 * 0.05
    np.testing.assert_allclose(_feedback(params, incline=0.0, incline_reading=0.0, roll=0.05,
                                         heading=0.2), expected, rtol=1e-14)
    unread = InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, roll_hip_gain=4.0)
    np.testing.assert_allclose(_feedback(unread, incline=0.0, incline_reading=0.0,
                                         roll=0.05)[2:6],
                               [-0.2, 0.2, 0.2, -0.2], rtol=1e-14)


def test_a_rolling_torso_takes_the_posture_reflex_to_both_hips():
    """posture_site 1 (the torso joint about the forward axis cannot pitch the torso): the
    reflex's +k_p incline goes to each hip's extensor and -k_p incline to its flexor,
    summed with eqs 9-10 and the sway there, and the torso gets the sway alone."""
    dut = InclineFeedback(params=InclineFeedbackParams(signal=1, w_e=3.0, w_f=5.0,
                                                       posture_gain=2.0, posture_site=1,
                                                       roll_hip_gain=4.0,
                                                       roll_torso_gain=-1.5))
    context = dut.CreateDefaultContext()
    dut.get_incline_input_port().FixValue(context, [0.1])
    dut.get_incline_reading_input_port().FixValue(context, [-0.04])
    dut.get_roll_input_port().FixValue(context, [0.05])
    expected = np.zeros(14)
    expected[2] = 3.0 * -0.04 - 4.0 * 0.05 + 2.0 * 0.1  # left hip ext: eq 9, sway, reflex
    expected[3] = -5.0 * -0.04 + 4.0 * 0.05 - 2.0 * 0.1  # left hip flex
    expected[4] = 3.0 * -0.04 + 4.0 * 0.05 + 2.0 * 0.1  # right hip ext
    expected[5] = -5.0 * -0.04 - 4.0 * 0.05 - 2.0 * 0.1  # right hip flex
    expected[0], expected[1] = -1.5 * 0.05, 1.5 * 0.05  # the torso: the sway only
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected,
                               rtol=1e-14)


def test_the_torso_pitch_feeds_both_ankles():
    """pitch_ankle_gain k_pa: +k_pa incline to each ankle's extensor (neurons 10, 12) and
    -k_pa incline to its flexor (11, 13), beside the posture reflex at the hips; a lean
    back (negative incline) the reverse."""
    params = InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, posture_gain=2.0,
                                   posture_site=1, pitch_ankle_gain=0.07)
    dut = InclineFeedback(params=params)
    context = dut.CreateDefaultContext()
    dut.get_incline_reading_input_port().FixValue(context, [0.0])
    dut.get_roll_input_port().FixValue(context, [0.0])
    for incline in (0.1, -0.05):
        dut.get_incline_input_port().FixValue(context, [incline])
        expected = np.zeros(14)
        expected[[2, 4]], expected[[3, 5]] = 2.0 * incline, -2.0 * incline  # the hips
        expected[[10, 12]], expected[[11, 13]] = 0.07 * incline, -0.07 * incline  # ankles
        np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected,
                                   rtol=1e-14)


def test_the_excess_speed_adds_to_the_lean_of_the_posture_and_ankle_reflexes():
    """speed_lean_gain k_v, speed_set v_s: the hips' posture reflex and the ankles' answer
    incline + k_v (v - v_s); eqs 9-10 still read the incline neuron's reading alone."""
    params = InclineFeedbackParams(signal=1, w_e=3.0, w_f=5.0, posture_gain=2.0,
                                   posture_site=1, pitch_ankle_gain=0.07,
                                   speed_lean_gain=0.25, speed_set=0.3)
    dut = InclineFeedback(params=params)
    context = dut.CreateDefaultContext()
    dut.get_incline_reading_input_port().FixValue(context, [-0.04])
    dut.get_roll_input_port().FixValue(context, [0.0])
    dut.get_incline_input_port().FixValue(context, [0.1])
    for speed, lean in ((0.7, 0.1 + 0.25 * 0.4), (0.3, 0.1), (0.1, 0.1 - 0.25 * 0.2)):
        dut.get_forward_speed_input_port().FixValue(context, [speed])
        expected = np.zeros(14)
        expected[[2, 4]] = 3.0 * -0.04 + 2.0 * lean  # hip ext: eq 9 and the reflex
        expected[[3, 5]] = -5.0 * -0.04 - 2.0 * lean  # hip flex
        expected[[10, 12]], expected[[11, 13]] = 0.07 * lean, -0.07 * lean  # ankles
        np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected,
                                   rtol=1e-14)


def test_the_speed_is_not_read_without_its_gain():
    params = InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, posture_gain=2.0,
                                   speed_set=0.3)
    feedback = _feedback(params, incline=0.1, incline_reading=0.0, roll=0.0)  # no speed
    np.testing.assert_allclose(feedback[:2], [0.2, -0.2], rtol=1e-14)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="posture site must be 0"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, posture_site=2)
    with pytest.raises(ValueError, match="signal must be -1, 0 or 1"):
        InclineFeedbackParams(signal=2, w_e=1.0, w_f=1.0)
    with pytest.raises(ValueError, match="must be >= 0"):
        InclineFeedbackParams(signal=1, w_e=-1.0, w_f=1.0)
    with pytest.raises(ValueError, match="roll gains must be finite"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, roll_hip_gain=float("nan"))
    with pytest.raises(ValueError, match="pitch ankle gain must be finite"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, pitch_ankle_gain=float("inf"))
    with pytest.raises(ValueError, match="speed lean gain must be finite"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, speed_lean_gain=float("nan"))
    with pytest.raises(ValueError, match="set speed must be >= 0 m/s"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, speed_set=-0.1)
    with pytest.raises(ValueError, match="heading hip gain must be finite"):
        InclineFeedbackParams(signal=0, w_e=0.0, w_f=0.0, heading_hip_gain=float("inf"))
