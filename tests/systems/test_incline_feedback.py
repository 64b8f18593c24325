import numpy as np
import pytest

from nmcpg_drake.systems.incline_feedback import InclineFeedback, InclineFeedbackParams


@pytest.mark.parametrize("signal", [-1, 0, 1])
def test_eqs_9_10(signal):
    dut = InclineFeedback(params=InclineFeedbackParams(signal=signal, w_e=3.0, w_f=5.0))
    context = dut.CreateDefaultContext()
    dut.get_incline_input_port().FixValue(context, [0.1])
    expected = np.zeros(14)
    expected[[2, 4]] = signal * 3.0 * 0.1
    expected[[3, 5]] = -signal * 5.0 * 0.1
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="signal must be -1, 0 or 1"):
        InclineFeedbackParams(signal=2, w_e=1.0, w_f=1.0)
    with pytest.raises(ValueError, match="must be >= 0"):
        InclineFeedbackParams(signal=1, w_e=-1.0, w_f=1.0)
