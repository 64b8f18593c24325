"""The neuromodulator diffuser of the incline sensory neuron (SPEC section 4)."""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin

NUM_NMS = 4
THRESHOLD_RANGES = ((0.0, 1.0), (0.0, 1.0), (-1.0, 0.0), (-1.0, 0.0))
CONCENTRATION_RANGE = (-1.5, 4.0)


@dataclasses.dataclass(frozen=True, kw_only=True)
class DiffuserParams:
    thresholds: tuple  # rad, theta_NM1..4: NM1, NM2 in [0, 1]; NM3, NM4 in [-1, 0]
    concentrations: tuple  # 1, c_NM1..4, each in [-1.5, 4.0]
    knockout: tuple = (False, False, False, False)  # True removes NM k altogether

    def __post_init__(self):
        for name in ("thresholds", "concentrations", "knockout"):
            value = tuple(getattr(self, name))
            if len(value) != NUM_NMS:
                raise ValueError(f"{name} needs {NUM_NMS} values, got {len(value)}")
            object.__setattr__(self, name, value)
        for k, (theta, (lo, hi)) in enumerate(zip(self.thresholds, THRESHOLD_RANGES)):
            if not lo <= theta <= hi:
                raise ValueError(f"theta_NM{k + 1} must be in [{lo}, {hi}], got {theta}")
        lo, hi = CONCENTRATION_RANGE
        for k, c in enumerate(self.concentrations):
            if not lo <= c <= hi:
                raise ValueError(f"c_NM{k + 1} must be in [{lo}, {hi}], got {c}")


class NeuromodulatorDiffuser(ParamsMixin, LeafSystem):
    """Concentrations of the four NMs diffused by the incline sensory neuron.

    With y the incline reading: NM1 (NM2) diffuses while y > 0 and y > theta_NM1
    (theta_NM2); NM3 (NM4) while y < 0 and y < theta_NM3 (theta_NM4). The inequalities are
    strict: at the threshold nothing diffuses. A diffusing NM k has concentration c_NMk,
    otherwise 0; a knocked-out NM is always 0.

    .. pydrake_system::

        name: NeuromodulatorDiffuser
        input_ports:
        - incline
        output_ports:
        - concentrations

    Input ports:
      incline (1): [0] incline sensor activity y (rad).

    Output ports:
      concentrations (4): [k] c_NM(k+1)(t) (1), k = 0..3.
    """

    def __init__(self, *, params: DiffuserParams):
        super().__init__()
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline", 1)
        self._concentrations_output = self.DeclareVectorOutputPort(
            "concentrations", NUM_NMS, self._calc_concentrations)

    def get_incline_input_port(self):
        return self._incline_input

    def get_concentrations_output_port(self):
        return self._concentrations_output

    def _calc_concentrations(self, context, output):
        output.SetFromVector(diffused_concentrations(
            self._incline_input.Eval(context)[0], self.get_params(context)))


def diffused_concentrations(y: float, params: DiffuserParams) -> np.ndarray:
    t = params.thresholds
    active = (y > 0 and y > t[0], y > 0 and y > t[1], y < 0 and y < t[2], y < 0 and y < t[3])
    return np.array([c if on and not out else 0.0
                     for c, on, out in zip(params.concentrations, active, params.knockout)])
