"""Fixed incline feedback: the monolithic baseline's to the hips (SPEC eqs 9-10), from the
incline sensory neuron's reading, and a posture reflex to the torso oscillator from the
torso's pitch (ours, in both controllers)."""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import HIPS, NUM_NEURONS, TORSO, ext, flex


@dataclasses.dataclass(frozen=True, kw_only=True)
class InclineFeedbackParams:
    signal: int  # 1, one of -1, 0, 1
    w_e: float  # 1/rad, extensor weight, >= 0; evolved in [0, 20]
    w_f: float  # 1/rad, flexor weight, >= 0; evolved in [0, 20]
    posture_gain: float = 0.0  # 1/rad, torso posture reflex k_p, >= 0; evolved in [0, 5]

    def __post_init__(self):
        if self.signal not in (-1, 0, 1):
            raise ValueError(f"incline feedback signal must be -1, 0 or 1, got {self.signal}")
        if not (self.w_e >= 0 and self.w_f >= 0):
            raise ValueError("incline feedback weights w_e, w_f must be >= 0")
        if not self.posture_gain >= 0:
            raise ValueError(f"posture gain must be >= 0, got {self.posture_gain}")

    @property
    def kernel_args(self) -> tuple:
        """(signal, w_e, w_f, posture_gain) as the compiled kernel takes them."""
        return (float(self.signal), float(self.w_e), float(self.w_f),
                float(self.posture_gain))


class InclineFeedback(ParamsMixin, LeafSystem):
    """Feedback of the incline reading to the hip and torso oscillators.

    Hips (the baseline, eqs 9-10): feed_Ie = +signal w_e y to each hip extensor,
    feed_If = -signal w_f y to each flexor, y the incline sensory neuron's reading (what
    the neuromodulated controller's NMs are diffused from: the torso's pitch, or the
    ground's incline, through the neuron's own dynamics; ``incline_neuron``). In the
    baseline this is the drop-in alternative to the diffuser and receptor synapses; the
    neuromodulated controller has signal = 0.

    Torso (our posture reflex; the study is silent): +k_p incline to the torso extensor,
    -k_p incline to its flexor, the incline the torso's own pitch, so leaning forward
    drives the torso back (torso extension leans it back). Its output is added to the hip
    feedback.

    .. pydrake_system::

        name: InclineFeedback
        input_ports:
        - incline
        - incline_reading
        output_ports:
        - feedback

    Input ports:
      incline (1): [0] the incline sensor's reading, the torso's pitch (rad).
      incline_reading (1): [0] the incline sensory neuron's reading y (rad).

    Output ports:
      feedback (14): feed per neuron (1); zero except the hip and torso neurons.
    """

    def __init__(self, *, params: InclineFeedbackParams):
        super().__init__()
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline", 1)
        self._reading_input = self.DeclareVectorInputPort("incline_reading", 1)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_incline_input_port(self):
        return self._incline_input

    def get_incline_reading_input_port(self):
        return self._reading_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        output.SetFromVector(incline_feedback(self._incline_input.Eval(context)[0],
                                              self._reading_input.Eval(context)[0],
                                              self.get_params(context)))


_HIP_EXT = np.array([ext(j) for j in HIPS])
_HIP_FLEX = np.array([flex(j) for j in HIPS])


_TORSO_EXT, _TORSO_FLEX = ext(TORSO), flex(TORSO)


@numba.njit(cache=True)
def _incline_feedback(incline, reading, signal, w_e, w_f, posture_gain):
    """Eqs 9-10 from the incline neuron's reading and the posture reflex from the incline
    (compiled, both rad): feed (14)."""
    feed = np.zeros(NUM_NEURONS)
    for k in range(_HIP_EXT.shape[0]):
        feed[_HIP_EXT[k]] = signal * w_e * reading
        feed[_HIP_FLEX[k]] = -signal * w_f * reading
    feed[_TORSO_EXT] = posture_gain * incline
    feed[_TORSO_FLEX] = -posture_gain * incline
    return feed


def incline_feedback(incline: float, reading: float, params: InclineFeedbackParams
                     ) -> np.ndarray:
    """feed (14) to the hip neurons from the incline neuron's ``reading`` and to the torso
    neurons from the ``incline`` (the torso's pitch), both rad."""
    return _incline_feedback(float(incline), float(reading), *params.kernel_args)
