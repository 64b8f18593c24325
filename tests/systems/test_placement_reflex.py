"""PlacementReflex against torques worked out by hand."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from nmcpg_drake.model.network import HIP_L, HIP_R
from nmcpg_drake.systems.placement_reflex import (PlacementReflex, PlacementReflexParams,
                                                  placement_torques)

LEGS_V = ((3, 5, 7), (4, 6, 8))  # a made-up robot's legs (hip, knee, ankle) in its 9 velocities
NUM_STATES = 18  # its plant state [q (9); v (9)]
SPEED_INDEX = 9  # where it keeps the waist's forward velocity
PERIOD = 0.008


def make_dut(params=PlacementReflexParams()):
    return PlacementReflex(params=params, num_velocities=9, leg_velocity_indices=LEGS_V,
                           num_plant_states=NUM_STATES, forward_speed_index=SPEED_INDEX,
                           period=PERIOD)


def _forces(left, right, base=80.0):
    forces = np.full(9, base)  # what is not a leg's joint is not read
    forces[list(LEGS_V[0])] = left
    forces[list(LEGS_V[1])] = right
    return forces


def _simulated(params, forces, speed, *, until):
    """The output after the updates up to ``until`` s, the inputs fixed."""
    dut = make_dut(params)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    dut.get_contact_forces_input_port().FixValue(context, forces)
    state = np.full(NUM_STATES, -7.0)  # nothing else in the state is read
    state[SPEED_INDEX] = speed
    dut.get_plant_state_input_port().FixValue(context, state)
    before = dut.get_torques_output_port().Eval(context).copy()
    simulator.AdvanceTo(until)
    return before, dut.get_torques_output_port().Eval(context)


def test_the_swing_hip_gets_minus_k_times_the_speed_error_and_nothing_else_does():
    # The left leg stands (|torques| sum to 1.5 N m > 1), the right is in the air; the walk
    # is 0.5 m/s against a reference of 0.3: the fast gain, -2.5 x 0.2 = -0.5 N m.
    params = PlacementReflexParams(fast_gain=2.5, slow_gain=-4.0, speed_ref=0.3)
    before, after = _simulated(params, _forces((0.5, -0.5, 0.5), (0.0, 0.0, 0.0)), 0.5,
                               until=PERIOD / 2)
    np.testing.assert_array_equal(before, np.zeros(7))  # 0 until the first update (t = 0)
    expected = np.zeros(7)
    expected[HIP_R] = -0.5
    np.testing.assert_allclose(after, expected, rtol=0, atol=1e-15)
    # Slower than the reference: the slow gain, -(-4) x (0.1 - 0.3) = -0.8 N m, on both
    # legs in the air (a leg whose load is exactly the threshold is in the air).
    _, after = _simulated(params, _forces((0.4, 0.3, -0.3), (0.0, 0.0, 0.0)), 0.1,
                          until=PERIOD / 2)
    expected[[HIP_L, HIP_R]] = -0.8
    np.testing.assert_allclose(after, expected, rtol=0, atol=1e-15)


def test_the_torques_are_held_between_updates_and_follow_the_inputs_at_each():
    params = PlacementReflexParams(fast_gain=1.0, slow_gain=1.0, speed_ref=0.0)
    dut = make_dut(params)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    dut.get_contact_forces_input_port().FixValue(context, np.zeros(9))
    state = np.zeros(NUM_STATES)
    state[SPEED_INDEX] = 0.4
    dut.get_plant_state_input_port().FixValue(context, state)
    simulator.AdvanceTo(0.5 * PERIOD)
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context)[[HIP_L, HIP_R]],
                               [-0.4, -0.4])
    state[SPEED_INDEX] = -0.2  # a new input: read at the next update only
    dut.get_plant_state_input_port().FixValue(context, state)
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context)[[HIP_L, HIP_R]],
                               [-0.4, -0.4])
    simulator.AdvanceTo(1.5 * PERIOD)
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context)[[HIP_L, HIP_R]],
                               [0.2, 0.2])


def test_off_it_adds_nothing_and_the_function_is_the_kernel():
    _, after = _simulated(PlacementReflexParams(), _forces(0.0, 0.0), 0.9, until=PERIOD / 2)
    np.testing.assert_array_equal(after, np.zeros(7))
    params = PlacementReflexParams(fast_gain=3.0, speed_ref=0.2)
    np.testing.assert_allclose(placement_torques(_forces(0.0, (2.0, 0, 0)), LEGS_V, 0.6, params),
                               [0, -1.2, 0, 0, 0, 0, 0], rtol=0, atol=1e-15)


@pytest.mark.parametrize("change, message", [
    (dict(fast_gain=float("nan")), "fast_gain must be finite"),
    (dict(slow_gain=float("inf")), "slow_gain must be finite"),
    (dict(speed_ref=float("nan")), "speed_ref must be finite"),
    (dict(threshold=0.0), "threshold must be > 0 N m"),
])
def test_bad_parameters_raise(change, message):
    with pytest.raises(ValueError, match=message):
        PlacementReflexParams(**change)


def test_bad_construction_raises():
    with pytest.raises(ValueError, match="period must be > 0 s"):
        PlacementReflex(num_velocities=9, leg_velocity_indices=LEGS_V,
                        num_plant_states=NUM_STATES, forward_speed_index=SPEED_INDEX,
                        period=0.0)
    with pytest.raises(ValueError, match="forward_speed_index must be an index"):
        PlacementReflex(num_velocities=9, leg_velocity_indices=LEGS_V,
                        num_plant_states=NUM_STATES, forward_speed_index=18, period=PERIOD)
    with pytest.raises(ValueError, match="leg_velocity_indices needs"):
        PlacementReflex(num_velocities=9, leg_velocity_indices=((3, 5, 9), (4, 6, 8)),
                        num_plant_states=NUM_STATES, forward_speed_index=SPEED_INDEX,
                        period=PERIOD)
