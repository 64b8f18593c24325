"""The benchmark's side-by-side timing (the benchmark itself runs in tests/test_cli.py)."""

import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import DiscreteTimeDelay

from nmcpg_drake.bench import paired_step_costs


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
