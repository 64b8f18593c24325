"""SpeedSensor by hand (its index), against the exact solution of tau dm/dt = v - m for a
held speed (its mean), and its index against the plant's own kinematics."""

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.model.biped import RobotConfig, add_biped
from nmcpg_drake.model.terrain import Terrain
from nmcpg_drake.systems.speed_sensor import (SpeedSensor, SpeedSensorParams,
                                              forward_speed_index)

PERIOD = 0.004  # s


def _state(speed):
    return [0.1, 0.2, 0.3, 0.4, speed, -2.0]


def test_it_reads_the_state_at_its_index():
    dut = SpeedSensor(num_plant_states=6, speed_index=4, period=PERIOD)
    context = dut.CreateDefaultContext()
    dut.get_plant_state_input_port().FixValue(context, _state(0.37))
    # With no mean (tau_v 0) the speed itself, whatever the state holds.
    context.get_mutable_discrete_state_vector().SetAtIndex(0, 5.0)
    assert dut.get_forward_speed_output_port().Eval(context).tolist() == [0.37]


def _run(params, speeds):
    """The output just after each update of a held speed sequence: speeds[0] at
    initialization, then each held for one period."""
    dut = SpeedSensor(num_plant_states=6, speed_index=4, period=PERIOD, params=params)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    port = dut.get_plant_state_input_port()
    port.FixValue(context, _state(speeds[0]))
    simulator.Initialize()
    states = []
    for k, v in enumerate(speeds):
        port.FixValue(context, _state(v))
        simulator.AdvanceTo((k + 0.5) * PERIOD)  # the update at k P has happened
        states.append(context.get_discrete_state_vector().GetAtIndex(0))
    return np.array(states)


def test_the_mean_of_a_speed_step_is_the_exact_solution():
    tau, v0, v1 = 0.8, 0.3, 0.55
    speeds = [v0] + [v1] * 200
    states = _run(SpeedSensorParams(time_constant=tau), speeds)
    k = np.arange(len(speeds))
    # m starts at v0 (the initialization event), the update at 0 sees v0, the step arrives
    # at the update at P: m_k = v1 + (v0 - v1) exp(-k P / tau) for k >= 1.
    expected = np.where(k == 0, v0, v1 + (v0 - v1) * np.exp(-k * PERIOD / tau))
    np.testing.assert_allclose(states, expected, rtol=0, atol=1e-13)


def test_the_output_is_the_mean_the_current_speed_advances_the_state_to():
    params = SpeedSensorParams(time_constant=0.5)
    dut = SpeedSensor(num_plant_states=6, speed_index=4, period=PERIOD, params=params)
    context = dut.CreateDefaultContext()
    context.get_mutable_discrete_state_vector().SetAtIndex(0, 0.2)
    dut.get_plant_state_input_port().FixValue(context, _state(0.6))
    alpha = 1 - math.exp(-PERIOD / 0.5)
    np.testing.assert_allclose(dut.get_forward_speed_output_port().Eval(context),
                               [0.2 + alpha * (0.6 - 0.2)], rtol=1e-15)


def test_without_a_mean_the_state_follows_the_speed_exactly():
    speeds = [0.3, -0.2, 0.123456789, 0.7]
    assert _run(SpeedSensorParams(), speeds).tolist() == speeds


def test_bad_index_raises():
    with pytest.raises(ValueError, match=r"speed_index must be in \[0, 6\), got 6"):
        SpeedSensor(num_plant_states=6, speed_index=6, period=PERIOD)


@pytest.mark.parametrize("tau", [-0.1, 2.5, float("nan")])
def test_bad_time_constant_raises(tau):
    with pytest.raises(ValueError, match=r"speed time constant must be in \[0.0, 2.0\] s"):
        SpeedSensorParams(time_constant=tau)


def test_bad_period_raises():
    with pytest.raises(ValueError, match="period must be > 0 s"):
        SpeedSensor(num_plant_states=6, speed_index=4, period=0.0)


def _biped(base):
    return add_biped(DiagramBuilder(), terrain=Terrain(segments=[(1.0, 0.0)]),
                     robot=RobotConfig(base=base))


@pytest.mark.parametrize("base", ["planar", "floating"])
def test_the_index_holds_the_waists_forward_velocity(base):
    """Against the plant's own kinematics: the waist's origin's velocity in the world, at
    random states (the configuration does not change which velocity it is)."""
    biped = _biped(base)
    plant = biped.plant
    index = forward_speed_index(plant, biped.waist)
    context = plant.CreateDefaultContext()
    rng = np.random.default_rng(3)
    q0 = plant.GetPositions(context)
    for _ in range(4):
        q = q0 + rng.uniform(-0.4, 0.4, q0.size)
        if base == "floating":
            q[:4] /= np.linalg.norm(q[:4])
        plant.SetPositions(context, q)
        plant.SetVelocities(context, rng.uniform(-1.0, 1.0, plant.num_velocities()))
        velocity = plant.EvalBodySpatialVelocityInWorld(context, biped.waist)
        state = plant.GetPositionsAndVelocities(context)
        assert state[index] == pytest.approx(velocity.translational()[0], abs=1e-12)


def test_a_body_the_base_does_not_carry_raises():
    biped = _biped("floating")
    with pytest.raises(ValueError, match="is body 'left_shank'"):
        forward_speed_index(biped.plant, biped.plant.GetBodyByName("left_shank"))
