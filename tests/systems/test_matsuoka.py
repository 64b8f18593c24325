"""MatsuokaCpg against independent oracles: scipy's solve_ivp, the equilibrium, Matsuoka's
frequency formula."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from pydrake.systems.analysis import Simulator

from nmcpg_drake.systems.matsuoka import MatsuokaCpg, MatsuokaParams

TAU_R, TAU_A, B, A = 0.05, 0.3, 2.5, 2.0  # SPEC's worked example: omega_n 9.28 rad/s
H = 2.0 ** -10  # s, a binary-exact update period


def two_neuron(a=A, b=B, tau_r=TAU_R, tau_a=TAU_A, bias=1.0):
    return MatsuokaParams(tau_r=tau_r, tau_a=tau_a, b=b, bias=bias,
                          weights=np.array([[0.0, a], [a, 0.0]]))


def oracle(params, x0, feed, w_ext, t_eval):
    """solve_ivp (DOP853, tight tolerances) on eqs 1-3 written out independently."""
    n = params.num_neurons

    def rhs(t, x):
        u, f = x[:n], x[n:]
        y = np.where(u > 0, u, 0.0)
        du = np.empty(n)
        for i in range(n):
            inhibition = sum(params.weights[i, j] * y[j] for j in range(n))
            du[i] = (-u[i] - inhibition + feed[i] - params.b * f[i]
                     + params.bias * w_ext[i]) / params.tau_r
        return np.concatenate([du, (y - f) / params.tau_a])

    sol = solve_ivp(rhs, (0, t_eval[-1]), x0, method="DOP853", t_eval=t_eval,
                    rtol=1e-11, atol=1e-12, max_step=0.001)
    return sol.y


def simulate(dut, x0, feed, w_ext, t_eval, accuracy=None):
    context = dut.CreateDefaultContext()
    dut.get_feedback_input_port().FixValue(context, feed)
    dut.get_external_weights_input_port().FixValue(context, w_ext)
    dut.set_state(context, x0)
    simulator = Simulator(dut, context)
    if accuracy is not None:
        simulator.get_mutable_integrator().set_target_accuracy(accuracy)
        simulator.get_mutable_integrator().set_maximum_step_size(0.001)
    out = []
    for t in t_eval:
        simulator.AdvanceTo(t)
        out.append(dut.get_state(context))
    return np.array(out).T


def period_from(u_diff, t):
    ups = np.nonzero((u_diff[:-1] < 0) & (u_diff[1:] >= 0))[0]
    # Linear interpolation of the upward zero crossings.
    times = t[ups] - u_diff[ups] * (t[ups + 1] - t[ups]) / (u_diff[ups + 1] - u_diff[ups])
    return np.diff(times[2:]).mean()


@pytest.mark.parametrize("discrete", [False, True])
def test_two_neuron_trajectory_matches_solve_ivp(discrete):
    params = two_neuron()
    x0 = np.array([0.1, 0.0, 0.0, 0.0])
    feed, w_ext = np.array([0.3, -0.2]), np.array([1.0, 1.2])
    # Times on the (binary-exact) update grid: after AdvanceTo(k h) the discrete state
    # holds x(k h) (Drake leaves the update due at exactly k h to the next advance).
    t_eval = H * np.arange(1, 60) * 50
    dut = MatsuokaCpg(params=params, period=H if discrete else None, substeps=1)
    got = simulate(dut, x0, feed, w_ext, t_eval, accuracy=None if discrete else 1e-10)
    expected = oracle(params, x0, feed, w_ext, t_eval)
    np.testing.assert_allclose(got, expected, atol=2e-4 if discrete else 2e-5)


def test_discrete_form_converges_with_substeps():
    params = two_neuron()
    x0 = np.array([0.1, 0.0, 0.0, 0.0])
    feed, w_ext = np.zeros(2), np.ones(2)
    t_eval = 4 * H * np.arange(1, 500, 10)
    expected = oracle(params, x0, feed, w_ext, t_eval)
    errors = [np.abs(simulate(MatsuokaCpg(params=params, period=4 * H, substeps=k),
                              x0, feed, w_ext, t_eval) - expected).max() for k in (1, 4, 16)]
    assert errors[0] > 4 * errors[1] > 16 * errors[2]
    assert errors[2] < 1e-4


def test_network_matches_solve_ivp(example_genome):
    from nmcpg_drake.builder import INITIAL_CPG_STATE
    from nmcpg_drake.systems.controller import controller_params
    params = controller_params(example_genome)
    rng = np.random.default_rng(3)
    feed = rng.uniform(-0.5, 0.5, 14)
    w_ext = params.synapses.default_weights
    t_eval = 4 * H * np.arange(25, 500, 25)
    dut = MatsuokaCpg(params=params.cpg, period=4 * H, substeps=4)
    got = simulate(dut, INITIAL_CPG_STATE, feed, w_ext, t_eval)
    expected = oracle(params.cpg, INITIAL_CPG_STATE, feed, w_ext, t_eval)
    np.testing.assert_allclose(got, expected, atol=1e-3)


def test_equilibrium_below_oscillation_range():
    # 1 + tau_r/tau_a = 1.167 > a = 1.0: both neurons settle to u* = s / (1 + a + b).
    params = two_neuron(a=1.0, bias=2.0)
    dut = MatsuokaCpg(params=params, period=0.002, substeps=2)
    w_ext = np.array([1.5, 1.5])
    got = simulate(dut, np.array([0.3, 0.0, 0.1, 0.0]), np.zeros(2), w_ext, [20.0])[:, -1]
    s = 2.0 * 1.5
    u_star = s / (1 + 1.0 + B)
    np.testing.assert_allclose(got[:2], [u_star, u_star], atol=1e-6)
    np.testing.assert_allclose(got[2:], [u_star, u_star], atol=1e-6)  # f* = y* = u*


def test_frequency_near_matsuoka_formula():
    params = two_neuron()
    omega_n = (1 / TAU_A) * np.sqrt(((TAU_R + TAU_A) * B - TAU_R * A) / (TAU_R * A))
    assert omega_n == pytest.approx(9.28, abs=0.01)
    t = H * np.arange(1, 12 * 1024)
    x0 = np.array([0.1, 0.0, 0.0, 0.0])
    dut = MatsuokaCpg(params=params, period=H, substeps=1)
    got = simulate(dut, x0, np.zeros(2), np.ones(2), t)
    omega = 2 * np.pi / period_from(got[0] - got[1], t)
    expected = oracle(params, x0, np.zeros(2), np.ones(2), t)
    omega_oracle = 2 * np.pi / period_from(expected[0] - expected[1], t)
    assert omega == pytest.approx(omega_oracle, rel=1e-3)
    # The linearised formula overestimates; the SPEC quotes about 8.9 rad/s simulated.
    assert 0.70 * omega_n < omega < 0.96 * omega_n
    assert omega == pytest.approx(8.9, abs=0.15)


def test_output_depends_on_state_only():
    dut = MatsuokaCpg(params=two_neuron(), period=0.01)
    context = dut.CreateDefaultContext()
    dut.get_external_weights_input_port().FixValue(context, np.ones(2))
    dut.get_feedback_input_port().FixValue(context, np.zeros(2))
    dut.set_state(context, [0.4, -0.2, 0.0, 0.0])
    np.testing.assert_allclose(dut.get_y_output_port().Eval(context), [0.4, 0.0])
    np.testing.assert_allclose(dut.get_state_output_port().Eval(context), [0.4, -0.2, 0, 0])
    dut.get_feedback_input_port().FixValue(context, [5.0, 5.0])
    np.testing.assert_allclose(dut.get_y_output_port().Eval(context), [0.4, 0.0])
    assert not dut.HasDirectFeedthrough(0, 0)


def test_set_params_changes_dynamics_without_rebuild():
    dut = MatsuokaCpg(params=two_neuron(), period=None)
    context = dut.CreateDefaultContext()
    dut.get_feedback_input_port().FixValue(context, np.zeros(2))
    dut.get_external_weights_input_port().FixValue(context, np.ones(2))
    dut.set_state(context, [0.1, 0.0, 0.0, 0.0])
    dut.set_params(context, two_neuron(bias=3.0))
    derivatives = dut.AllocateTimeDerivatives()
    dut.CalcTimeDerivatives(context, derivatives)
    # du0 = (-0.1 - 0 + 0 - 0 + 3) / 0.05; du1 = (0 - 2*0.1 + 3) / 0.05.
    np.testing.assert_allclose(derivatives.CopyToVector()[:2], [58.0, 56.0])
    with pytest.raises(ValueError, match="expected 2 neurons"):
        dut.set_params(context, MatsuokaParams(tau_r=0.1, tau_a=0.1, b=1, bias=1,
                                               weights=np.zeros((3, 3))))


@pytest.mark.parametrize("changes, message", [
    (dict(weights=np.array([[0.0, -1.0], [1.0, 0.0]])), "inhibitory"),
    (dict(weights=np.zeros((2, 3))), "square"),
    (dict(tau_r=0.0), "tau_r must be > 0"),
    (dict(tau_a=-1.0), "tau_a must be > 0"),
    (dict(b=-0.5), "adaptation strength"),
    (dict(bias=-1.0), "bias neuron output"),
])
def test_bad_params_raise(changes, message):
    values = dict(tau_r=0.05, tau_a=0.3, b=2.0, bias=1.0, weights=np.zeros((2, 2)))
    values.update(changes)
    with pytest.raises(ValueError, match=message):
        MatsuokaParams(**values)


def test_bad_construction_raises():
    with pytest.raises(ValueError, match="period"):
        MatsuokaCpg(params=two_neuron(), period=0.0)
    with pytest.raises(ValueError, match="substeps"):
        MatsuokaCpg(params=two_neuron(), period=0.01, substeps=0)
    with pytest.raises(ValueError, match="initial_state"):
        MatsuokaCpg(params=two_neuron(), initial_state=[0.0])


def test_the_discrete_form_composes_with_a_continuous_system():
    """A diagram with continuous state asks every system for its derivatives: the discrete
    CPG, which has none, must answer with nothing (a pendulum in tutorial 06). Its outputs
    integrated by a continuous Integrator equal the sum of its held outputs."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import ConstantVectorSource, Integrator
    builder = DiagramBuilder()
    dut = builder.AddSystem(MatsuokaCpg(params=MatsuokaParams(
        tau_r=0.1, tau_a=0.2, b=2.5, bias=1.0, weights=np.array([[0.0, 2.0], [2.0, 0.0]])),
        period=0.01, substeps=2, initial_state=[0.1, 0.0, 0.0, 0.0]))
    ones = builder.AddSystem(ConstantVectorSource([1.0, 1.0]))
    zeros = builder.AddSystem(ConstantVectorSource([0.0, 0.0]))
    integral = builder.AddSystem(Integrator(2))
    builder.Connect(ones.get_output_port(), dut.get_external_weights_input_port())
    builder.Connect(zeros.get_output_port(), dut.get_feedback_input_port())
    builder.Connect(dut.get_y_output_port(), integral.get_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    outputs = []
    for k in range(100):  # the y held over each 10-ms period, sampled just after its update
        simulator.AdvanceTo(k * 0.01 + 0.005)
        outputs.append(dut.get_y_output_port().Eval(
            dut.GetMyContextFromRoot(simulator.get_context())))
    simulator.AdvanceTo(1.0)
    state = integral.get_output_port().Eval(integral.GetMyContextFromRoot(
        simulator.get_context()))
    np.testing.assert_allclose(state, 0.01 * np.sum(outputs, axis=0), rtol=1e-6, atol=1e-9)
    assert np.all(state > 0)
