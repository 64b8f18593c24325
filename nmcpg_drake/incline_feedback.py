"""The monolithic baseline's fixed incline feedback to the hips (SPEC eqs 9-10)."""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from .network import HIPS, NUM_NEURONS, ext, flex


@dataclasses.dataclass(frozen=True, kw_only=True)
class InclineFeedbackParams:
    signal: int  # 1, one of -1, 0, 1
    w_e: float  # 1/rad, extensor weight, >= 0; evolved in [0, 20]
    w_f: float  # 1/rad, flexor weight, >= 0; evolved in [0, 20]

    def __post_init__(self):
        if self.signal not in (-1, 0, 1):
            raise ValueError(f"incline feedback signal must be -1, 0 or 1, got {self.signal}")
        if not (self.w_e >= 0 and self.w_f >= 0):
            raise ValueError("incline feedback weights w_e, w_f must be >= 0")


class InclineFeedback(ParamsMixin, LeafSystem):
    """feed_Ie = +signal w_e incline (hip extensors), feed_If = -signal w_f incline (flexors).

    The baseline's drop-in alternative to the diffuser and receptor synapses: its output is
    added to the hip feedback.

    .. pydrake_system::

        name: InclineFeedback
        input_ports:
        - incline
        output_ports:
        - feedback

    Input ports:
      incline (1): [0] incline reading (rad).

    Output ports:
      feedback (14): feed per neuron (1); zero except the four hip neurons.
    """

    def __init__(self, *, params: InclineFeedbackParams):
        super().__init__()
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline", 1)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)
        self._ext = np.array([ext(j) for j in HIPS])
        self._flex = np.array([flex(j) for j in HIPS])

    def get_incline_input_port(self):
        return self._incline_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        params = self.get_params(context)
        incline = self._incline_input.Eval(context)[0]
        feed = np.zeros(NUM_NEURONS)
        feed[self._ext] = params.signal * params.w_e * incline
        feed[self._flex] = -params.signal * params.w_f * incline
        output.SetFromVector(feed)
