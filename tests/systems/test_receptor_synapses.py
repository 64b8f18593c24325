import itertools

import numpy as np
import pytest

from nmcpg_drake.systems.receptor_synapses import ReceptorParams, ReceptorSynapses

W_D = np.arange(14) * 0.1 + 0.5


@pytest.mark.parametrize("on", list(itertools.product((0, 1), repeat=4)))
def test_weights_for_every_combination(on):
    c = np.array([1.0, -0.5, 2.0, 3.5]) * np.array(on)
    dut = ReceptorSynapses(params=ReceptorParams(default_weights=W_D))
    context = dut.CreateDefaultContext()
    dut.get_concentrations_input_port().FixValue(context, c)
    expected = W_D.copy()
    for hip_ext, hip_flex in ((2, 3), (4, 5)):  # left and right hips
        expected[hip_ext] = W_D[hip_ext] + c[0] + c[2]  # R1, R3 on the extensor
        expected[hip_flex] = W_D[hip_flex] + c[1] + c[3]  # R2, R4 on the flexor
    np.testing.assert_allclose(dut.get_weights_output_port().Eval(context), expected)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="default_weights needs 14"):
        ReceptorParams(default_weights=np.ones(13))
    with pytest.raises(ValueError, match="receptors must be"):
        ReceptorSynapses(params=ReceptorParams(default_weights=W_D), receptors=np.ones((14, 3)))
