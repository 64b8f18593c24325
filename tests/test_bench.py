"""The benchmark's side-by-side timing (the benchmark itself runs in tests/test_cli.py)."""

import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import DiscreteTimeDelay

from nmcpg_drake.bench import paired_step_costs
from nmcpg_drake.systems.noop_event import NoOpEvent


def _discrete_system():
    builder = DiagramBuilder()
    delay = builder.AddSystem(DiscreteTimeDelay(0.002, 1, 1))
    builder.ExportInput(delay.get_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    resets = []

    def reset():
        context = simulator.get_mutable_context()
        diagram.SetDefaultContext(context)
        context.SetTime(0.0)
        diagram.get_input_port(0).FixValue(context, [1.0])
        simulator.Initialize()
        resets.append(1)

    return simulator, reset, resets


def test_paired_step_costs_advances_each_simulation_to_the_end():
    a_sim, a_reset, a_resets = _discrete_system()
    b_sim, b_reset, b_resets = _discrete_system()
    costs = paired_step_costs({"a": (a_sim, a_reset), "b": (b_sim, b_reset)},
                              duration=0.35, time_step=0.002, chunk=0.1, repeats=2)
    assert set(costs) == {"a", "b"} and all(c > 0 for c in costs.values())
    for simulator, resets in ((a_sim, a_resets), (b_sim, b_resets)):
        assert simulator.get_context().get_time() == pytest.approx(0.35)
        assert len(resets) == 2  # reset before each repeat


def test_the_no_op_event_fires_at_its_period_and_changes_nothing():
    dut = NoOpEvent(period=0.008)
    assert dut.num_input_ports() == 0 and dut.num_output_ports() == 0
    # Its one event is a periodic discrete update at the period, from t = 0.
    attribute = dut.GetUniquePeriodicDiscreteUpdateAttribute()
    assert (attribute.period_sec(), attribute.offset_sec()) == (0.008, 0.0)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    context.SetDiscreteState([3.5])
    simulator.AdvanceTo(0.1)
    assert context.get_discrete_state_vector().GetAtIndex(0) == 3.5


def test_the_no_op_event_refuses_a_period_that_is_not_positive():
    with pytest.raises(ValueError, match="period must be > 0 s"):
        NoOpEvent(period=0.0)
