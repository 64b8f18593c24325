"""The limit-cycle analysis against analytic oracles."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import LeafSystem

from nmcpg_drake.limit_cycle import DrakeFlow, find_limit_cycle, return_map


class Hopf(LeafSystem):
    """r' = r (mu - r^2), theta' = omega, in Cartesian coordinates."""

    def __init__(self, mu, omega):
        super().__init__()
        self.mu, self.omega = mu, omega
        self.DeclareContinuousState(2)

    def DoCalcTimeDerivatives(self, context, derivatives):
        x, y = context.get_continuous_state_vector().CopyToVector()
        r2 = x * x + y * y
        derivatives.get_mutable_vector().SetFromVector(
            [x * (self.mu - r2) - self.omega * y, y * (self.mu - r2) + self.omega * x])


def hopf_flow(mu, omega, dt=1e-3):
    dut = Hopf(mu, omega)
    simulator = Simulator(dut)
    integrator = simulator.get_mutable_integrator()
    integrator.set_target_accuracy(1e-12)
    integrator.set_maximum_step_size(dt)

    def set_state(context, x):
        context.SetContinuousState(x)

    return DrakeFlow(simulator, dt=dt,
                     get_state=lambda c: c.get_continuous_state_vector().CopyToVector(),
                     set_state=set_state, section=lambda x: x[1], direction=+1,
                     min_return_time=0.5 * 2 * np.pi / omega)


@pytest.mark.parametrize("mu, omega", [(0.5, 2 * np.pi), (0.2, 4.0), (1.0, 8.0)])
def test_hopf_multiplier(mu, omega):
    flow = hopf_flow(mu, omega)
    cycle = find_limit_cycle(flow, [1.3 * np.sqrt(mu), 0.0], max_time=3 * 2 * np.pi / omega,
                             iterations=8, eps=1e-4)
    expected = np.exp(-2 * mu * 2 * np.pi / omega)
    assert len(cycle.multipliers) == 1
    assert abs(cycle.multipliers[0]) == pytest.approx(expected, rel=1e-3)
    assert cycle.multipliers[0].imag == pytest.approx(0.0, abs=1e-6)
    assert cycle.period == pytest.approx(2 * np.pi / omega, rel=1e-4)
    np.testing.assert_allclose(cycle.fixed_point, [np.sqrt(mu), 0.0], atol=1e-4)
    assert cycle.residual < 1e-6 and cycle.orbitally_stable
    np.testing.assert_allclose(np.abs(cycle.multipliers_check), np.abs(cycle.multipliers),
                               rtol=1e-3)


def test_return_map_interpolates_the_crossing():
    flow = hopf_flow(0.5, 2 * np.pi, dt=0.01)
    x1, t = return_map(flow, [np.sqrt(0.5), 0.0], max_time=2.0)
    assert t == pytest.approx(1.0, abs=1e-4)  # one revolution, not quantised to dt
    assert abs(x1[1]) < 1e-3
