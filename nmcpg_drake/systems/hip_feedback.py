"""Hip-angle sensory feedback to the hip oscillators (SPEC eqs 4-5) as a LeafSystem.

The angle fed back is the hip's (the thigh's angle to the waist: the study's) or, with
``HipFeedbackParams.frame`` 1 (ours), the thigh's angle to the vertical,
which carries the body's attitude: a waist pitched forward by a push or a slope reads as
thighs swung back, so the oscillators entrain to the legs' orientation in the world, not
only to the waist (Taga's global entrainment feeds the CPG the limbs' absolute angles).
"""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from .incline_sensor import state_pitch
from ..model.network import HIPS, NUM_NEURONS, ext, flex


FRAMES = (0, 1)  # the angle fed back: 0 the hip's (thigh to waist), 1 the thigh's to
#                  vertical


@dataclasses.dataclass(frozen=True, kw_only=True)
class HipFeedbackParams:
    gain: float  # 1/rad, feedback gain k, >= 0; evolved in [0, 3]
    frame: int = 0  # one of FRAMES: 0 the hip angle (the study's), 1 the thigh to vertical

    def __post_init__(self):
        if not self.gain >= 0:
            raise ValueError(f"hip feedback gain k must be >= 0, got {self.gain}")
        if self.frame not in FRAMES:
            raise ValueError(f"hip feedback frame must be 0 (the hip angle) or 1 (the thigh "
                             f"to the vertical), got {self.frame!r}")


class HipFeedback(ParamsMixin, LeafSystem):
    """feed = +k theta_hip to each hip's extensor, -k theta_hip to its flexor (eqs 4-5).

    theta_hip is the hip's FLEXION angle (rad, thigh forward of the waist positive), i.e.
    minus the plant's extension-positive hip joint angle, so the feedback is entraining:
    a thigh swung forward excites its extensor. With the parameters' ``frame`` 1 it is
    the thigh's flexion from the vertical instead: minus the thigh body's pitch (the
    hip angle plus the waist's pitch on the planar base).

    .. pydrake_system::

        name: HipFeedback
        input_ports:
        - plant_state
        output_ports:
        - feedback

    Input ports:
      plant_state (nq + nv): the MultibodyPlant's state; the hip angles are read at
        ``hip_position_indices`` (left, right), the thighs' pitches through
        ``thigh_pitch_maps`` (left, right rows: ``incline_sensor.planar_pitch_map``; None
        where the base is not planar, and frames 1 and 2 are then refused).

    Output ports:
      feedback (14): feed_i per neuron (1); zero except the four hip neurons.
    """

    def __init__(self, *, params: HipFeedbackParams, num_plant_states: int,
                 hip_position_indices, thigh_pitch_maps=None):
        super().__init__()
        self._hip_q = np.asarray(hip_position_indices, dtype=int)
        if self._hip_q.shape != (2,):
            raise ValueError("hip_position_indices needs the left and right hip indices")
        self._thigh_maps = check_thigh_maps(thigh_pitch_maps, num_plant_states)
        self._declare_params(params)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_plant_state_input_port(self):
        return self._state_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        params = self.get_params(context)
        angles = sensed_angles(self._state_input.Eval(context), self._hip_q, self._thigh_maps,
                               params.frame)
        output.SetFromVector(hip_feedback(angles, params))


def check_thigh_maps(thigh_pitch_maps, num_plant_states: int):
    """The thighs' pitch maps as a (2, n) array, or None."""
    if thigh_pitch_maps is None:
        return None
    maps = np.asarray(thigh_pitch_maps, dtype=float)
    if maps.shape != (2, num_plant_states):
        raise ValueError(f"thigh_pitch_maps needs two rows of {num_plant_states} values")
    return maps


def check_frame(frame: int, thigh_pitch_maps) -> None:
    """Refuses frame 1 (which reads the thigh to the vertical) without the thighs' pitch
    maps."""
    if frame >= 1 and thigh_pitch_maps is None:
        raise ValueError(f"hip feedback frame {frame} (the thigh to the vertical) needs the "
                         f"thighs' pitch maps: a planar base")


@numba.njit(cache=True)
def _sensed_angles(plant_state, hip_position_indices, thigh_pitch_maps, frame):
    """The angles of :func:`sensed_angles` (compiled; ``thigh_pitch_maps`` (2, n), unread
    in frame 0)."""
    if frame == 0:
        return plant_state[hip_position_indices]
    return np.array([state_pitch(plant_state, thigh_pitch_maps[0]),
                     state_pitch(plant_state, thigh_pitch_maps[1])])


_NO_THIGH_MAPS = np.zeros((2, 0))


def sensed_angles(plant_state, hip_position_indices, thigh_pitch_maps, frame: int):
    """The two angles (rad, extension-positive, left and right) the feedback reads: the hip
    joints' (frame 0) or the thighs' pitches (frame 1, which needs the pitch maps)."""
    check_frame(frame, thigh_pitch_maps)
    return _sensed_angles(np.asarray(plant_state, dtype=float),
                          np.asarray(hip_position_indices, dtype=np.int64),
                          _NO_THIGH_MAPS if thigh_pitch_maps is None
                          else np.asarray(thigh_pitch_maps, dtype=float), int(frame))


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
    """feed (14) from the (extension-positive) left and right angles (rad) the frame reads
    (``sensed_angles``)."""
    return _hip_feedback(np.asarray(hip_joint_angles, dtype=float), float(params.gain))
