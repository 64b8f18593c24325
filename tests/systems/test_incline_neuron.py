"""InclineNeuron against the exact solution of tau dr/dt = -r + x for a held input."""

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from nmcpg_drake.systems.incline_neuron import InclineNeuron, InclineNeuronParams

PERIOD = 0.008  # s


def _run(params, inputs):
    """The reading after each update of a held input sequence: x0 at initialization, then
    each of ``inputs`` held for one period (the reading is sampled just before the next
    update, so it is y_k = r_k - offset for the update at k P)."""
    dut = InclineNeuron(params=params, period=PERIOD)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    port = dut.get_incline_input_port()
    port.FixValue(context, [inputs[0]])
    simulator.Initialize()
    readings, states = [], []
    for k, x in enumerate(inputs):
        port.FixValue(context, [x])
        simulator.AdvanceTo((k + 0.5) * PERIOD)  # the update at k P has happened
        states.append(context.get_discrete_state_vector().GetAtIndex(0))
        readings.append(dut.get_incline_reading_output_port().Eval(context)[0])
    return np.array(readings), np.array(states)


def test_no_leak_and_no_offset_is_the_studys_instantaneous_reading():
    inputs = [0.3, -0.2, 0.123456789, 0.7]
    readings, states = _run(InclineNeuronParams(), inputs)
    # Exactly the input: alpha = 1 passes it through without rounding.
    assert readings.tolist() == inputs and states.tolist() == inputs


def test_a_step_decays_as_the_exact_solution():
    tau, x0, x1 = 0.5, 0.1, 0.4
    inputs = [x0] + [x1] * 60
    _, states = _run(InclineNeuronParams(tau=tau), inputs)
    k = np.arange(len(inputs))
    # r starts at x0 (the initialization event), the update at 0 sees x0, and the step
    # arrives at the update at P: r_k = x1 + (x0 - x1) exp(-k P / tau) for k >= 1.
    expected = np.where(k == 0, x0, x1 + (x0 - x1) * np.exp(-k * PERIOD / tau))
    np.testing.assert_allclose(states, expected, rtol=0, atol=1e-13)
    assert states[-1] == pytest.approx(x1 + (x0 - x1) * math.exp(-60 * PERIOD / tau))


def test_the_reading_is_the_state_the_input_advances_it_to_minus_the_offset():
    params = InclineNeuronParams(tau=1.0, offset=0.25)
    dut = InclineNeuron(params=params, period=PERIOD)
    context = dut.CreateDefaultContext()
    context.get_mutable_discrete_state_vector().SetAtIndex(0, 0.2)
    dut.get_incline_input_port().FixValue(context, [0.6])
    alpha = 1 - math.exp(-PERIOD / 1.0)
    assert params.alpha(PERIOD) == pytest.approx(alpha, rel=1e-15)
    np.testing.assert_allclose(dut.get_incline_reading_output_port().Eval(context),
                               [0.2 + alpha * (0.6 - 0.2) - 0.25], rtol=1e-15)


@pytest.mark.parametrize("kwargs, message", [
    (dict(tau=-0.1), r"tau must be in \[0.0, 2.0\]"),
    (dict(tau=float("nan")), "tau must be in"),
    (dict(offset=0.7), r"offset must be in \[-0.6, 0.6\]"),
])
def test_bad_parameters_raise(kwargs, message):
    with pytest.raises(ValueError, match=message):
        InclineNeuronParams(**kwargs)


def test_bad_period_raises():
    with pytest.raises(ValueError, match="period must be > 0 s"):
        InclineNeuron(params=InclineNeuronParams(), period=0.0)


def test_source_1_reads_the_ground_incline_input():
    dut = InclineNeuron(params=InclineNeuronParams(offset=0.05, source=1), period=PERIOD)
    context = dut.CreateDefaultContext()
    dut.get_incline_input_port().FixValue(context, [0.4])
    dut.get_ground_incline_input_port().FixValue(context, [-0.08])
    np.testing.assert_allclose(dut.get_incline_reading_output_port().Eval(context), [-0.08 - 0.05],
                               rtol=1e-15)


@pytest.mark.parametrize("source", [2, -1, True])
def test_bad_source_raises(source):
    with pytest.raises(ValueError, match="source must be 0 .body. or 1 .ground."):
        InclineNeuronParams(source=source)
