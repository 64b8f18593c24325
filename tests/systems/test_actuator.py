import numpy as np
import pytest

from nmcpg_drake.systems.actuator import ActuatorParams, AntagonisticActuator

GAINS = np.array([10.0, 20.0, 20.0, 15.0, 15.0, 5.0, 5.0])
LIMITS = np.array([30.0, 40.0, 40.0, 40.0, 40.0, 20.0, 20.0])


def test_torque_is_gain_times_difference_saturated():
    dut = AntagonisticActuator(params=ActuatorParams(gains=GAINS, effort_limits=LIMITS))
    context = dut.CreateDefaultContext()
    y = np.array([1.0, 0.5, 3.0, 0.0, 0.0, 0.2, 0.4, 0.4, 0.0, 0.0, 10.0, 0.0, 0.0, 10.0])
    dut.get_neuron_outputs_input_port().FixValue(context, y)
    # p (y_ext - y_flex): 5, 60 -> 40 (limit), -4, 0, 0, 50 -> 20 (limit), -50 -> -20.
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context),
                               [5.0, 40.0, -4.0, 0.0, 0.0, 20.0, -20.0])


def test_cocontraction_stiffness():
    k = np.full(7, 2.0)
    dut = AntagonisticActuator(params=ActuatorParams(gains=GAINS, effort_limits=LIMITS,
                                                     cocontraction=k), use_cocontraction=True)
    context = dut.CreateDefaultContext()
    y = np.zeros(14)
    y[0], y[1] = 1.0, 0.5
    dut.get_neuron_outputs_input_port().FixValue(context, y)
    angles = np.zeros(7)
    angles[0] = 0.3
    dut.get_joint_angles_input_port().FixValue(context, angles)
    # 10 * 0.5 - 2 * 1.5 * 0.3 = 4.1
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context)[0], 4.1)


def test_output_is_cached_between_input_changes():
    dut = AntagonisticActuator(params=ActuatorParams(gains=GAINS, effort_limits=LIMITS))
    assert dut.get_joint_angles_input_port() is None
    context = dut.CreateDefaultContext()
    dut.get_neuron_outputs_input_port().FixValue(context, np.ones(14))
    dut.get_torques_output_port().Eval(context)
    # Time does not invalidate the torques: they depend on the neuron outputs alone.
    context.SetTime(1.0)
    entry = dut.get_torques_output_port().cache_entry()
    assert not entry.is_out_of_date(context)


@pytest.mark.parametrize("changes, message", [
    (dict(gains=-GAINS), "gains p must be >= 0"),
    (dict(effort_limits=np.zeros(7)), "effort limits must be > 0"),
    (dict(gains=np.ones(6)), "gains needs 7"),
    (dict(cocontraction=-np.ones(7)), "co-contraction"),
])
def test_bad_params_raise(changes, message):
    values = dict(gains=GAINS, effort_limits=LIMITS)
    values.update(changes)
    with pytest.raises(ValueError, match=message):
        ActuatorParams(**values)
