"""Hip-angle sensory feedback to the hip oscillators (SPEC eqs 4-5) as a LeafSystem."""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import HIPS, NUM_NEURONS, ext, flex


@dataclasses.dataclass(frozen=True, kw_only=True)
class HipFeedbackParams:
    gain: float  # 1/rad, feedback gain k, >= 0; evolved in [0, 3]

    def __post_init__(self):
        if not self.gain >= 0:
            raise ValueError(f"hip feedback gain k must be >= 0, got {self.gain}")


class HipFeedback(ParamsMixin, LeafSystem):
    """feed = +k theta_hip to each hip's extensor, -k theta_hip to its flexor (eqs 4-5).

    theta_hip is the hip's FLEXION angle (rad, thigh forward of the waist positive), i.e.
    minus the plant's extension-positive hip joint angle, so the feedback is entraining:
    a thigh swung forward excites its extensor.

    .. pydrake_system::

        name: HipFeedback
        input_ports:
        - plant_state
        output_ports:
        - feedback

    Input ports:
      plant_state (nq + nv): the MultibodyPlant's state; the hip angles are read at
        ``hip_position_indices`` (left, right).

    Output ports:
      feedback (14): feed_i per neuron (1); zero except the four hip neurons.
    """

    def __init__(self, *, params: HipFeedbackParams, num_plant_states: int,
                 hip_position_indices):
        super().__init__()
        self._hip_q = np.asarray(hip_position_indices, dtype=int)
        if self._hip_q.shape != (2,):
            raise ValueError("hip_position_indices needs the left and right hip indices")
        self._declare_params(params)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_plant_state_input_port(self):
        return self._state_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        output.SetFromVector(hip_feedback(self._state_input.Eval(context)[self._hip_q],
                                          self.get_params(context)))


_HIP_EXT = np.array([ext(j) for j in HIPS])
_HIP_FLEX = np.array([flex(j) for j in HIPS])


@numba.njit(cache=True)
def _hip_feedback(hip_joint_angles, gain):
    """Eqs 4-5 (compiled): feed (14) from the left and right hip joint angles (rad)."""
    feed = np.zeros(NUM_NEURONS)
    for k in range(_HIP_EXT.shape[0]):
        theta = -hip_joint_angles[k]  # flexion angle
        feed[_HIP_EXT[k]] = gain * theta
        feed[_HIP_FLEX[k]] = -gain * theta
    return feed


def hip_feedback(hip_joint_angles, params: HipFeedbackParams) -> np.ndarray:
    """feed (14) from the plant's (extension-positive) left and right hip angles (rad)."""
    return _hip_feedback(np.asarray(hip_joint_angles, dtype=float), float(params.gain))
