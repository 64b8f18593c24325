"""The incline sensory neuron's own dynamics (ours): a leaky reading of the incline.

The study's incline sensory neuron diffuses its NMs from the incline reading itself
(SPEC section 4). On this biped that reading, the torso's pitch, swings through every
threshold within each stride, so the receptors cannot tell the slope from the stride
(docs/research-log.md). This neuron leaks: sampled every control period P,

    r_k = r_{k-1} + alpha (x_k - r_{k-1}),   alpha = 1 - exp(-P / tau),
    y_k = r_k - offset,

the exact discretization of tau dr/dt = -r + x for an input held over the period, read
about an offset (the walk's own mean lean, say, so that the NMs of a backward lean can
diffuse too). tau = 0 and offset = 0 give the study's instantaneous reading exactly.
The state starts at the first reading (an initialization event), so a trial starts
without a transient. Its input x is one of two sensors' (``source``): the incline sensor's,
the body's pitch (0, the study's), or the ground incline sensor's (1,
``ground_incline.GroundInclineSensor``, ours).
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ._params import ParamsMixin

TAU_RANGE = (0.0, 2.0)  # s
OFFSET_RANGE = (-0.6, 0.6)  # rad
SOURCES = ("body", "ground")  # the reading's input, by InclineNeuronParams.source


@dataclasses.dataclass(frozen=True, kw_only=True)
class InclineNeuronParams:
    tau: float = 0.0  # s, the leak's time constant, [0, 2]; 0: no leak (the study's)
    offset: float = 0.0  # rad, subtracted from the leaky reading, [-0.6, 0.6]
    source: int = 0  # 1, the input read: 0 the body's pitch (the study's), 1 the ground's

    def __post_init__(self):
        if isinstance(self.source, bool) or self.source not in range(len(SOURCES)):
            raise ValueError(f"incline neuron source must be 0 (body) or 1 (ground), got "
                             f"{self.source!r}")
        for name, (lo, hi) in (("tau", TAU_RANGE), ("offset", OFFSET_RANGE)):
            value = getattr(self, name)
            if not (math.isfinite(value) and lo <= value <= hi):
                raise ValueError(f"incline neuron {name} must be in [{lo}, {hi}], got {value}")

    def alpha(self, period: float) -> float:
        """The fraction of the gap to the input closed per period (1: no leak)."""
        return leak_alpha(self.tau, period)


def leak_alpha(tau: float, period: float) -> float:
    """alpha = 1 - exp(-period / tau), the fraction of the gap to a held input that a leak
    of time constant ``tau`` (s) closes in one ``period`` (s); 1 (no leak) where tau is 0."""
    return 1.0 if tau == 0.0 else -math.expm1(-period / tau)


@numba.njit(cache=True)
def _incline_reading(r, x, alpha, offset):
    """(reading y, next state r) of one sample x (compiled); alpha 1 passes x exactly."""
    r_next = x if alpha >= 1.0 else r + alpha * (x - r)
    return r_next - offset, r_next


class InclineNeuron(ParamsMixin, LeafSystem):
    """The incline sensory neuron with a leak and an offset, between the incline sensor
    and the NM diffuser.

    .. pydrake_system::

        name: InclineNeuron
        input_ports:
        - incline
        - ground_incline
        output_ports:
        - incline_reading

    Input ports:
      incline (1): [0] the incline sensor's reading (rad, positive leaning forward): x
        where the parameters' source is 0.
      ground_incline (1): [0] the ground incline sensor's reading (rad, positive on a
        downhill): x where the source is 1. Only the one read need be connected.

    Output ports:
      incline_reading (1): [0] y = r_k - offset (rad), with r_k the state the current input
        advances it to (so with tau = 0 and offset = 0, y = x, the study's reading).

    State (discrete, 1): r (rad), advanced every ``period`` s and set to the input by an
    initialization event. Parameters: one ``InclineNeuronParams``.
    """

    def __init__(self, *, params: InclineNeuronParams, period: float):
        super().__init__()
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period}")
        self._period = float(period)
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline", 1)
        self._ground_input = self.DeclareVectorInputPort("ground_incline", 1)
        self._inputs = (self._incline_input, self._ground_input)  # by source
        self._state_index = self.DeclareDiscreteState(BasicVector(np.zeros(1)))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self._reading_output = self.DeclareVectorOutputPort("incline_reading", 1,
                                                           self._calc_incline_reading)

    def get_incline_input_port(self):
        return self._incline_input

    def get_ground_incline_input_port(self):
        return self._ground_input

    def get_incline_reading_output_port(self):
        return self._reading_output

    def _input(self, context, params) -> float:
        return self._inputs[params.source].Eval(context)[0]

    def _step(self, context):
        params = self.get_params(context)
        return _incline_reading(context.get_discrete_state(self._state_index).GetAtIndex(0),
                                self._input(context, params), params.alpha(self._period),
                                params.offset)

    def _calc_incline_reading(self, context, output):
        output.SetAtIndex(0, self._step(context)[0])

    def _discrete_update(self, context, discrete_state):
        discrete_state.get_mutable_vector(self._state_index).SetAtIndex(0, self._step(context)[1])

    def _initialize(self, context, discrete_state):
        discrete_state.get_mutable_vector(self._state_index).SetAtIndex(
            0, self._input(context, self.get_params(context)))
