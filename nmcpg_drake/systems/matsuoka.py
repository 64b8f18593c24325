"""Matsuoka oscillator network (SPEC eqs 1-3) as a Drake LeafSystem.

For neuron i of N::

    tau_r du_i/dt = -u_i - sum_j w_ij y_j + feed_i - b f_i + s_i      (1)
    tau_a df_i/dt = -f_i + y_i                                         (2)
    y_i = max(0, u_i)                                                  (3)

with the tonic input s_i = bias * w_ext_i: the constant output ``bias`` of a bias neuron
through neuron i's external-input synapse, whose weight w_ext_i arrives on an input port
(so that receptors can modulate it). The equations are written once, in
:func:`_rates`, compiled by numba (the GA spends most of a control update here: two RK4
steps cost about 100 us in numpy and 5 us compiled, timed alone); the continuous form hands them to
Drake's integrators and the discrete form advances them with fixed-step RK4 at a fixed
control period.
"""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ._params import ParamsMixin


@dataclasses.dataclass(frozen=True, kw_only=True)
class MatsuokaParams:
    """Parameters of a network of Matsuoka neurons."""

    tau_r: float  # s, rise time constant, (0, inf); evolved in [0.01, 0.075]
    tau_a: float  # s, adaptation time constant, (0, inf); evolved in [0.04, 0.75]
    b: float  # 1, adaptation strength, >= 0; evolved in [1.25, 2.0]
    bias: float  # 1, bias neuron output s (tonic input per unit weight), >= 0; in [0, 5]
    weights: np.ndarray  # 1, (N, N) inhibitory weights w_ij >= 0 (row i receives from j)

    def __post_init__(self):
        weights = np.asarray(self.weights, dtype=float)
        if weights.ndim != 2 or weights.shape[0] != weights.shape[1]:
            raise ValueError(f"weights must be a square matrix, got shape {weights.shape}")
        if np.any(weights < 0):
            raise ValueError("Matsuoka weights w_ij are inhibitory and must be >= 0")
        for name in ("tau_r", "tau_a"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0 s, got {getattr(self, name)}")
        if not self.b >= 0:
            raise ValueError(f"adaptation strength b must be >= 0, got {self.b}")
        if not self.bias >= 0:
            raise ValueError(f"bias neuron output must be >= 0, got {self.bias}")
        object.__setattr__(self, "weights", weights)

    @property
    def num_neurons(self) -> int:
        return self.weights.shape[0]


@numba.njit(cache=True)
def _rates(u, f, feed, w_ext, weights, b, bias, tau_r, tau_a, du, df):
    """Eqs 1-2, the only place they are written: fills du/dt and df/dt (compiled)."""
    n = u.shape[0]
    for i in range(n):
        inhibition = 0.0
        for j in range(n):
            inhibition += weights[i, j] * max(u[j], 0.0)
        du[i] = (-u[i] - inhibition + feed[i] - b * f[i] + bias * w_ext[i]) / tau_r
        df[i] = (max(u[i], 0.0) - f[i]) / tau_a


@numba.njit(cache=True)
def _rk4_advance(x, feed, w_ext, weights, b, bias, tau_r, tau_a, h, substeps):
    """``substeps`` classical RK4 steps of size h on x = [u; f] (compiled)."""
    n = weights.shape[0]
    x = x.copy()
    z = np.empty_like(x)
    k1, k2, k3, k4 = np.empty_like(x), np.empty_like(x), np.empty_like(x), np.empty_like(x)
    for _ in range(substeps):
        _rates(x[:n], x[n:], feed, w_ext, weights, b, bias, tau_r, tau_a, k1[:n], k1[n:])
        z[:] = x + 0.5 * h * k1
        _rates(z[:n], z[n:], feed, w_ext, weights, b, bias, tau_r, tau_a, k2[:n], k2[n:])
        z[:] = x + 0.5 * h * k2
        _rates(z[:n], z[n:], feed, w_ext, weights, b, bias, tau_r, tau_a, k3[:n], k3[n:])
        z[:] = x + h * k3
        _rates(z[:n], z[n:], feed, w_ext, weights, b, bias, tau_r, tau_a, k4[:n], k4[n:])
        x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return x


def _as_vector(value, n):
    vector = np.asarray(value, dtype=float)
    return vector if vector.shape == (n,) else np.full(n, vector, dtype=float)


def matsuoka_derivatives(u, f, feed, w_ext, params: MatsuokaParams):
    """(du/dt, df/dt) of eqs 1-2 for membrane potentials u and adaptation states f."""
    n = params.num_neurons
    du, df = np.empty(n), np.empty(n)
    _rates(np.asarray(u, dtype=float), np.asarray(f, dtype=float), _as_vector(feed, n),
           _as_vector(w_ext, n), params.weights, params.b, params.bias, params.tau_r,
           params.tau_a, du, df)
    return du, df


def matsuoka_advance(x, feed, w_ext, params: MatsuokaParams, h: float, substeps: int):
    """``substeps`` RK4 steps of size h (s) on the stacked state x = [u; f], inputs held:
    one control period."""
    n = params.num_neurons
    return _rk4_advance(np.asarray(x, dtype=float), _as_vector(feed, n), _as_vector(w_ext, n),
                        params.weights, params.b, params.bias, params.tau_r, params.tau_a,
                        float(h), int(substeps))


class MatsuokaCpg(ParamsMixin, LeafSystem):
    """A network of N Matsuoka neurons (eqs 1-3).

    .. pydrake_system::

        name: MatsuokaCpg
        input_ports:
        - feedback
        - external_weights
        output_ports:
        - y
        - state

    Input ports:
      feedback (N): sensory feedback feed_i (1), neuron order.
      external_weights (N): external-input synapse weights w_ext_i (1); s_i = bias w_ext_i.

    Output ports:
      y (N): neuron outputs y_i = max(0, u_i) (1). Depends on the state only.
      state (2N): [u_0..u_{N-1}, f_0..f_{N-1}] (1).

    State: [u (N); f (N)], continuous (``period=None``) or discrete (``period`` in s,
    advanced by ``substeps`` RK4 steps per period, the fast path).

    Neuron order in this project: oscillator j (the order of ``biped.JOINTS``) owns neurons
    2j (extensor) and 2j+1 (flexor). The parameters are an abstract context parameter, so a
    built diagram can take a new genome with :meth:`set_params`.
    """

    def __init__(self, *, params: MatsuokaParams, period: float | None = None,
                 substeps: int = 1, initial_state=None):
        super().__init__()
        n = params.num_neurons
        if period is not None and not period > 0:
            raise ValueError(f"period must be > 0 s or None, got {period}")
        if not (isinstance(substeps, int) and substeps >= 1):
            raise ValueError(f"substeps must be a positive integer, got {substeps}")
        self._n = n
        self._period = period
        self._h = None if period is None else period / substeps
        self._substeps = substeps
        x0 = np.zeros(2 * n) if initial_state is None else np.asarray(initial_state, float)
        if x0.shape != (2 * n,):
            raise ValueError(f"initial_state must have {2 * n} elements, got {x0.shape}")
        self._declare_params(params)
        self._feedback_input = self.DeclareVectorInputPort("feedback", n)
        self._weights_input = self.DeclareVectorInputPort("external_weights", n)
        if period is None:
            self._state_index = None
            self.DeclareContinuousState(BasicVector(x0), 0, 0, 2 * n)
            state_ticket = self.xc_ticket()
            self._state_output = self.DeclareVectorOutputPort(
                "state", 2 * n, self._calc_state_continuous,
                prerequisites_of_calc={state_ticket})
        else:
            self._state_index = self.DeclareDiscreteState(BasicVector(x0))
            self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
            state_ticket = self.xd_ticket()
            self._state_output = self.DeclareStateOutputPort("state", self._state_index)
        self._y_output = self.DeclareVectorOutputPort(
            "y", n, self._calc_y, prerequisites_of_calc={state_ticket})

    # Ports.
    def get_feedback_input_port(self):
        return self._feedback_input

    def get_external_weights_input_port(self):
        return self._weights_input

    def get_y_output_port(self):
        return self._y_output

    def get_state_output_port(self):
        return self._state_output

    @property
    def num_neurons(self) -> int:
        return self._n

    @property
    def is_discrete(self) -> bool:
        return self._period is not None

    # Parameters and state.
    def _check_params(self, params: MatsuokaParams) -> None:
        if params.num_neurons != self._n:
            raise ValueError(f"expected {self._n} neurons, got {params.num_neurons}")

    def get_state(self, context) -> np.ndarray:
        if self.is_discrete:
            return context.get_discrete_state(self._state_index).CopyToVector()
        return context.get_continuous_state_vector().CopyToVector()

    def set_state(self, context, x) -> None:
        if self.is_discrete:
            context.SetDiscreteState(self._state_index, x)
        else:
            context.SetContinuousState(x)

    # Dynamics.
    def DoCalcTimeDerivatives(self, context, derivatives):
        if self._period is not None:  # discrete: no continuous state (a diagram with a
            return  #                   continuous plant still asks every system)
        x = context.get_continuous_state_vector().CopyToVector()
        du, df = matsuoka_derivatives(
            x[:self._n], x[self._n:], self._feedback_input.Eval(context),
            self._weights_input.Eval(context), self.get_params(context))
        derivatives.get_mutable_vector().SetFromVector(np.concatenate([du, df]))

    def _discrete_update(self, context, discrete_state):
        x = context.get_discrete_state(self._state_index).value()
        feed = self._feedback_input.Eval(context)
        w_ext = self._weights_input.Eval(context)
        discrete_state.set_value(self._state_index, matsuoka_advance(
            x, feed, w_ext, self.get_params(context), self._h, self._substeps))

    def _calc_state_continuous(self, context, output):
        output.SetFromVector(context.get_continuous_state_vector().CopyToVector())

    def _calc_y(self, context, output):
        if self.is_discrete:
            u = context.get_discrete_state(self._state_index).value()[:self._n]
        else:
            u = context.get_continuous_state_vector().CopyToVector()[:self._n]
        output.SetFromVector(np.maximum(u, 0.0))
