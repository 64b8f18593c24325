"""GroundInclineSensor against readings worked out by hand, and on the biped: a still foot's
pitch is the slope."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from nmcpg_drake.systems.ground_incline import (GroundInclineParams, GroundInclineSensor,
                                                foot_pitch_maps)

PERIOD = 0.008  # s
# A made-up planar robot of three positions: the left foot's pitch is q0, the right foot's
# q1 - q2 (rates alike over v).
MAPS = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, -1.0]])


def _state(left, right, left_rate, right_rate):
    return np.array([left, right, 0.0, left_rate, right_rate, 0.0])


def _run(samples, params=GroundInclineParams(still_rate=0.05, still_periods=2)):
    """[reading, n_left, n_right] after each update, each sample held for one period."""
    dut = GroundInclineSensor(foot_maps=MAPS, period=PERIOD, params=params)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    port = dut.get_plant_state_input_port()
    port.FixValue(context, samples[0])
    before = dut.get_ground_incline_output_port().Eval(context)[0]
    simulator.Initialize()
    states = [context.get_discrete_state_vector().CopyToVector()]
    for k, x in enumerate(samples):
        port.FixValue(context, x)
        simulator.AdvanceTo((k + 0.5) * PERIOD)  # the update at k P has happened
        states.append(context.get_discrete_state_vector().CopyToVector())
    return before, np.array(states), dut, context


def test_a_still_foot_is_read_after_the_periods_it_must_stay_still_and_held_between():
    samples = [
        _state(0.10, 0.30, 0.0, 0.0),   # k 0: both still, counts 1 / 1: not yet read
        _state(0.12, 0.30, 0.0, 1.00),  # k 1: left still twice: read 0.12; right moves
        _state(0.20, 0.50, 0.3, 0.01),  # k 2: left moves; right still once: held 0.12
        _state(0.20, 0.40, 0.3, 0.04),  # k 3: right still twice: read 0.40
        _state(0.02, 0.44, 0.0, 0.0),   # k 4: left still once, right thrice: read 0.44
        _state(0.04, 0.46, 0.0, 0.0),   # k 5: both read: their mean 0.25
        _state(0.00, 0.00, -0.06, 0.2), # k 6: neither still: held 0.25
    ]
    before, states, _, _ = _run(samples)
    # Before the initialization event the output reads the feet's mean pitch now, and the
    # event sets the state to it with no still count.
    assert before == pytest.approx(0.20)
    np.testing.assert_allclose(states[0], [0.20, 0, 0], atol=1e-15)
    np.testing.assert_allclose(states[1:], [
        [0.20, 1, 1], [0.12, 2, 0], [0.12, 0, 1], [0.40, 0, 2], [0.44, 1, 3],
        [0.25, 2, 4], [0.25, 0, 0]], atol=1e-15)


def test_the_output_is_the_held_reading():
    samples = [_state(0.1, 0.1, 0.0, 0.0)] * 3 + [_state(0.3, 0.3, 1.0, 1.0)]
    _, states, dut, context = _run(samples)
    np.testing.assert_allclose(dut.get_ground_incline_output_port().Eval(context),
                               [states[-1][0]], rtol=0, atol=0)


def test_on_the_biped_a_standing_foot_reads_the_slope():
    """Both feet of the standing start lie on the ground: their pitch is minus the slope
    (uphill +), from the plant's own kinematics."""
    from nmcpg_drake.builder import CpgBipedDiagram
    from nmcpg_drake.model.terrain import TerrainConfig
    from nmcpg_drake.trial import TrialConfig, initial_joint_angles
    slope = np.radians(4.0)
    built = CpgBipedDiagram(terrain=TerrainConfig(kind="slope", slope_deg=4.0))
    plant = built.biped.plant
    maps = foot_pitch_maps(plant, built.biped.feet)
    context = built.diagram.CreateDefaultContext()
    built.biped.set_pose(context, joint_angles=initial_joint_angles(TrialConfig(), slope))
    q = plant.GetPositions(plant.GetMyContextFromRoot(context))
    np.testing.assert_allclose(maps @ q, [-slope, -slope], atol=1e-12)


@pytest.mark.parametrize("kwargs, message", [
    (dict(still_rate=0.0), "still_rate must be > 0"),
    (dict(still_rate=float("nan")), "still_rate must be > 0"),
    (dict(still_periods=0), "still_periods must be a positive integer"),
    (dict(still_periods=2.5), "still_periods must be a positive integer"),
])
def test_bad_parameters_raise(kwargs, message):
    with pytest.raises(ValueError, match=message):
        GroundInclineParams(**kwargs)


def test_bad_construction_raises():
    with pytest.raises(ValueError, match="period must be > 0 s"):
        GroundInclineSensor(foot_maps=MAPS, period=0.0)
    with pytest.raises(ValueError, match="foot_maps must have 2 rows"):
        GroundInclineSensor(foot_maps=MAPS[:1], period=PERIOD)
