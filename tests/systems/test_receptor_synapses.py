import itertools

import numpy as np
import pytest

from nmcpg_drake.model.network import receptor_matrix
from nmcpg_drake.systems.receptor_synapses import ReceptorParams, ReceptorSynapses

W_D = np.arange(14) * 0.1 + 0.5
# Neuron indices (network.NEURON_NAMES): hips 2-5, knees 6-9, each (extensor, flexor).
HIPS, KNEES = ((2, 3), (4, 5)), ((6, 7), (8, 9))


@pytest.mark.parametrize("site_34, sites_34", [(0, HIPS), (1, KNEES)])
@pytest.mark.parametrize("on", list(itertools.product((0, 1), repeat=4)))
def test_weights_for_every_combination(on, site_34, sites_34):
    c = np.array([1.0, -0.5, 2.0, 3.5]) * np.array(on)
    dut = ReceptorSynapses(params=ReceptorParams(default_weights=W_D,
                                                 receptors=receptor_matrix(site_34)))
    context = dut.CreateDefaultContext()
    dut.get_concentrations_input_port().FixValue(context, c)
    expected = W_D.copy()
    for neuron_ext, neuron_flex in HIPS:  # left and right hips: R1, R2 always
        expected[neuron_ext] += c[0]  # R1 on the extensor
        expected[neuron_flex] += c[1]  # R2 on the flexor
    for neuron_ext, neuron_flex in sites_34:  # R3, R4 on the hips (the study's) or knees
        expected[neuron_ext] += c[2]
        expected[neuron_flex] += c[3]
    np.testing.assert_allclose(dut.get_weights_output_port().Eval(context), expected)


def test_default_layout_is_the_studys():
    dut = ReceptorSynapses(params=ReceptorParams(default_weights=W_D))
    context = dut.CreateDefaultContext()
    dut.get_concentrations_input_port().FixValue(context, [1.0, 2.0, 4.0, 8.0])
    expected = W_D.copy()
    expected[[2, 4]] += 1.0 + 4.0
    expected[[3, 5]] += 2.0 + 8.0
    np.testing.assert_allclose(dut.get_weights_output_port().Eval(context), expected)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="default_weights needs 14"):
        ReceptorParams(default_weights=np.ones(13))
    with pytest.raises(ValueError, match=r"receptors must be \(14, 4\)"):
        ReceptorParams(default_weights=W_D, receptors=np.ones((14, 3)))
    with pytest.raises(ValueError, match="receptor_site_34 must be one of 0, 1, got 2"):
        receptor_matrix(2)
