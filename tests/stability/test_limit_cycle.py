"""The limit-cycle analysis against analytic oracles."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import LeafSystem

from nmcpg_drake.stability.limit_cycle import (DrakeFlow, find_limit_cycle, pattern_returns,
                                             return_map)


class Hopf(LeafSystem):
    """r' = sign r (mu - r^2), theta' = omega, in Cartesian coordinates; sign = -1 makes the
    circle r = sqrt(mu) unstable, with the multiplier exp(+2 mu 2 pi / omega)."""

    def __init__(self, mu, omega, sign=1.0):
        super().__init__()
        self.mu, self.omega, self.sign = mu, omega, sign
        self.DeclareContinuousState(2)

    def DoCalcTimeDerivatives(self, context, derivatives):
        x, y = context.get_continuous_state_vector().CopyToVector()
        g = self.sign * (self.mu - (x * x + y * y))
        derivatives.get_mutable_vector().SetFromVector(
            [x * g - self.omega * y, y * g + self.omega * x])


def hopf_flow(mu, omega, dt=2e-3, sign=1.0):
    dut = Hopf(mu, omega, sign)
    simulator = Simulator(dut)
    integrator = simulator.get_mutable_integrator()
    integrator.set_target_accuracy(1e-10)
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


def test_unstable_orbit_found_by_newton():
    # Iterating the map runs away from an unstable orbit; Newton from the closest return
    # finds it, and its multiplier, outside the unit circle.
    mu, omega = 0.2, 4.0
    flow = hopf_flow(mu, omega, sign=-1.0)
    cycle = find_limit_cycle(flow, [1.02 * np.sqrt(mu), 0.0], max_time=3 * 2 * np.pi / omega,
                             iterations=3, newton_steps=5, eps=1e-4)
    np.testing.assert_allclose(cycle.fixed_point, [np.sqrt(mu), 0.0], atol=1e-5)
    assert cycle.residual < 1e-6
    assert abs(cycle.multipliers[0]) == pytest.approx(np.exp(2 * mu * 2 * np.pi / omega),
                                                      rel=1e-3)
    assert not cycle.orbitally_stable


def test_search_keeps_to_the_valid_set():
    # Only states inside r < 0.6 sqrt(mu) are valid: iteration from r = 0.5 sqrt(mu) leaves
    # that set at once; the search keeps to valid points and reports a residual that says it
    # found no orbit there.
    mu, omega = 0.5, 2 * np.pi
    flow = hopf_flow(mu, omega)
    inside = lambda x: np.hypot(*x) < 0.6 * np.sqrt(mu)  # noqa: E731
    cycle = find_limit_cycle(flow, [0.5 * np.sqrt(mu), 0.0], max_time=2.0, iterations=5,
                             newton_steps=2, eps=1e-4, valid=inside)
    assert inside(cycle.fixed_point)
    assert cycle.residual > 1e-3
    # The same start without the restriction converges onto the orbit.
    free = find_limit_cycle(flow, [0.5 * np.sqrt(mu), 0.0], max_time=2.0, iterations=12,
                            newton_steps=2, eps=1e-4)
    assert free.residual < 1e-6
    np.testing.assert_allclose(free.fixed_point, [np.sqrt(mu), 0.0], atol=1e-4)


def test_return_map_interpolates_the_crossing():
    flow = hopf_flow(0.5, 2 * np.pi, dt=0.01)
    x1, t = return_map(flow, [np.sqrt(0.5), 0.0], max_time=2.0)
    assert t == pytest.approx(1.0, abs=1e-4)  # one revolution, not quantised to dt
    assert abs(x1[1]) < 1e-3


def test_matsuoka_orbit_against_solve_ivp():
    """The isolated oscillator's orbit: period and crossing state as an independent
    integration (scipy) gives them; the orbit is stable."""
    from scipy.integrate import solve_ivp

    from nmcpg_drake.systems.matsuoka import MatsuokaCpg, MatsuokaParams, matsuoka_derivatives
    params = MatsuokaParams(tau_r=0.05, tau_a=0.3, b=2.5, bias=1.0,
                            weights=np.array([[0.0, 2.0], [2.0, 0.0]]))
    h = 2.0 ** -10
    dut = MatsuokaCpg(params=params, period=h, substeps=2)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    dut.get_feedback_input_port().FixValue(context, np.zeros(2))
    dut.get_external_weights_input_port().FixValue(context, np.ones(2))
    flow = DrakeFlow(simulator, dt=h, get_state=dut.get_state,
                     set_state=dut.set_state, section=lambda x: x[0] - x[1],
                     direction=+1, min_return_time=0.3)
    cycle = find_limit_cycle(flow, [0.1, 0.0, 0.0, 0.0], max_time=3.0, iterations=25,
                             newton_steps=1, eps=1e-4)

    def rhs(t, x):
        du, df = matsuoka_derivatives(x[:2], x[2:], np.zeros(2), np.ones(2), params)
        return np.concatenate([du, df])

    def crossing(t, x):
        return x[0] - x[1]
    crossing.direction = 1
    sol = solve_ivp(rhs, (0, 20), [0.1, 0, 0, 0], method="DOP853", rtol=1e-11, atol=1e-12,
                    events=crossing, max_step=0.002)
    times, states = sol.t_events[0], sol.y_events[0]
    assert cycle.period == pytest.approx(np.diff(times[-4:]).mean(), rel=1e-3)
    np.testing.assert_allclose(cycle.fixed_point, states[-1], atol=2e-3)
    assert cycle.orbitally_stable and cycle.residual < 1e-6


def test_k_fold_map_has_the_k_period_multiplier():
    # Two crossings a return: the period doubles and the multiplier squares.
    mu, omega = 0.3, 3.0
    flow = hopf_flow(mu, omega)
    cycle = find_limit_cycle(flow, [1.1 * np.sqrt(mu), 0.0], max_time=3 * 2 * np.pi / omega,
                             iterations=4, newton_steps=3, eps=1e-4, returns=2)
    assert cycle.period == pytest.approx(2 * 2 * np.pi / omega, rel=1e-4)
    assert abs(cycle.multipliers[0]) == pytest.approx(np.exp(-2 * mu * 4 * np.pi / omega),
                                                      rel=1e-3)
    assert cycle.residual < 1e-6


def test_perturbation_growth_follows_the_multiplier():
    from nmcpg_drake.stability.limit_cycle import perturbation_growth
    mu, omega = 0.5, 2 * np.pi
    multiplier = np.exp(-2 * mu * 2 * np.pi / omega)
    stable = perturbation_growth(hopf_flow(mu, omega), [np.sqrt(mu), 0.0],
                                 amplitudes=(1e-4, 1e-2), returns_count=2,
                                 max_time=3 * 2 * np.pi / omega)
    # Once on the section (y = 0), the perturbation is radial, and it shrinks by the
    # multiplier each return.
    for row in stable:
        assert row["growth"] == pytest.approx(multiplier ** 2, rel=2e-2)
    unstable = perturbation_growth(hopf_flow(mu, omega, sign=-1.0), [np.sqrt(mu), 0.0],
                                   amplitudes=(1e-4,), returns_count=2,
                                   max_time=3 * 2 * np.pi / omega)
    assert unstable[0]["growth"] == pytest.approx(1 / multiplier ** 2, rel=2e-2)


def test_floquet_multipliers_drop_the_flow_eigenvalue_not_a_multiplier():
    from nmcpg_drake.stability.limit_cycle import floquet_multipliers
    # A return map's Jacobian on the full state: J f = 0 for the flow direction f, and its
    # range lies in the section's tangent space (normal n). Q projects along f onto it.
    n = np.array([0.0, 0.0, 1.0])
    f = np.array([1.0, 0.0, 0.01])  # nearly tangent to the section
    Q = np.eye(3) - np.outer(f, n) / (n @ f)
    J = Q @ np.diag([1.5, 0.5, 0.3]) @ Q
    # On the tangent space (e1, e2) J acts as diag(1.5, 0.5): those are the multipliers,
    # though the eigenvector of 1.5 (e1) lies within 0.6 deg of f.
    np.testing.assert_allclose(np.abs(floquet_multipliers(J)), [1.5, 0.5], rtol=1e-12)


def test_the_biped_flow_refuses_an_incline_neuron_it_does_not_follow():
    from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
    from nmcpg_drake.model.genome import Genome
    from nmcpg_drake.stability.gait_cycle import BipedFlow
    built = CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0, fused=True))
    with pytest.raises(ValueError, match="needs tau_incline = 0"):
        BipedFlow(built, Genome(tau_incline=0.5))
    BipedFlow(built, Genome())  # the study's instantaneous reading is analysed


def _sequence(pattern, n=16, decay=0.0):
    """n + 1 iterates of a 2-d motion that cycles through ``pattern`` (points), plus a
    transient decaying by ``decay`` per return."""
    pattern = np.asarray(pattern, dtype=float)
    return np.array([pattern[i % len(pattern)] + decay ** i * np.array([1.0, -1.0])
                     for i in range(n + 1)])


@pytest.mark.parametrize("pattern, expected", [
    ([[1.0, 2.0]], 1),
    ([[1.0, 2.0], [1.3, 1.8]], 2),
    ([[0.0, 0.0], [0.5, 0.1], [0.2, 0.9]], 3),
])
def test_pattern_returns_finds_the_period(pattern, expected):
    k, errors = pattern_returns(_sequence(pattern, decay=0.5), np.ones(2))
    assert k == expected
    # By hand: the tail is iterates 9 ... 16, so a multiple k of the period leaves the
    # transient's e_k = 0.5**(9 - k) - 0.5**9 (at iterate 9); a period-2 motion's e_1 is its
    # x jump, 0.3, plus the transient's 0.5**10 at iterate 10 (x_10 - x_9 = -0.3 - 0.5**10).
    transient = [0.5 ** (9 - k) - 0.5 ** 9 for k in (1, 2, 3, 4)]
    if expected == 1:
        np.testing.assert_allclose(errors, transient, rtol=1e-12)
    if expected == 2:
        np.testing.assert_allclose(errors[1::2], transient[1::2], rtol=1e-12)
        assert errors[0] == pytest.approx(0.3 + 0.5 ** 10, rel=1e-12)


def test_pattern_returns_needs_enough_iterates():
    with pytest.raises(ValueError, match="need at least 12 iterates"):
        pattern_returns(np.zeros((5, 2)), np.ones(2))
