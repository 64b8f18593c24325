import numpy as np
import pytest

from nmcpg_drake.systems.hip_feedback import HipFeedback, HipFeedbackParams


def test_feedback_hand_computed():
    dut = HipFeedback(params=HipFeedbackParams(gain=1.5), num_plant_states=20,
                      hip_position_indices=[4, 5])
    context = dut.CreateDefaultContext()
    state = np.zeros(20)
    state[4], state[5] = 0.2, -0.1  # left hip extended 0.2 rad, right flexed 0.1 rad
    dut.get_plant_state_input_port().FixValue(context, state)
    expected = np.zeros(14)
    # theta_hip (flexion) = -q: left -0.2, right +0.1; ext +k theta, flex -k theta.
    expected[2], expected[3] = 1.5 * -0.2, -1.5 * -0.2
    expected[4], expected[5] = 1.5 * 0.1, -1.5 * 0.1
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="gain k must be >= 0"):
        HipFeedbackParams(gain=-1.0)
    with pytest.raises(ValueError, match="left and right"):
        HipFeedback(params=HipFeedbackParams(gain=1.0), num_plant_states=20,
                    hip_position_indices=[1])
