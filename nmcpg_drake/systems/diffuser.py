"""The neuromodulator diffuser of the incline sensory neuron (SPEC section 4)."""

from __future__ import annotations

import dataclasses

import numba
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
        object.__setattr__(self, "_kernel_args", (
            np.array(self.thresholds, dtype=float), np.array(self.concentrations, dtype=float),
            np.array(self.knockout, dtype=bool)))

    @property
    def kernel_args(self) -> tuple:
        """(thresholds, concentrations, knockout) arrays, as the compiled kernel takes them."""
        return self._kernel_args


class NeuromodulatorDiffuser(ParamsMixin, LeafSystem):
    """Concentrations of the four NMs diffused by the incline sensory neuron.

    With y the incline reading: NM1 (NM2) diffuses while y > 0 and y > theta_NM1
    (theta_NM2); NM3 (NM4) while y < 0 and y < theta_NM3 (theta_NM4). The inequalities are
    strict: at the threshold nothing diffuses. A diffusing NM k has concentration c_NMk,
    otherwise 0; a knocked-out NM is always 0.

    .. pydrake_system::

        name: NeuromodulatorDiffuser
        input_ports:
        - incline_reading
        output_ports:
        - concentrations

    Input ports:
      incline_reading (1): [0] the incline sensory neuron's reading y (rad; the incline
        sensor's, the torso's pitch, in the study's circuit: InclineNeuron with tau = 0).

    Output ports:
      concentrations (4): [k] c_NM(k+1)(t) (1), k = 0..3.
    """

    def __init__(self, *, params: DiffuserParams):
        super().__init__()
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline_reading", 1)
        self._concentrations_output = self.DeclareVectorOutputPort(
            "concentrations", NUM_NMS, self._calc_concentrations)

    def get_incline_reading_input_port(self):
        return self._incline_input

    def get_concentrations_output_port(self):
        return self._concentrations_output

    def _calc_concentrations(self, context, output):
        output.SetFromVector(diffused_concentrations(
            self._incline_input.Eval(context)[0], self.get_params(context)))


@numba.njit(cache=True)
def _diffused_concentrations(y, thresholds, concentrations, knockout):
    """c_NM1..4(t) (compiled): NM1, NM2 above their positive thresholds, NM3, NM4 below
    their negative ones, strict inequalities; knocked-out NMs are 0."""
    c = np.zeros(NUM_NMS)
    for k in range(NUM_NMS):
        if k < 2:
            active = y > 0.0 and y > thresholds[k]
        else:
            active = y < 0.0 and y < thresholds[k]
        if active and not knockout[k]:
            c[k] = concentrations[k]
    return c


def diffused_concentrations(y: float, params: DiffuserParams) -> np.ndarray:
    return _diffused_concentrations(float(y), *params.kernel_args)
