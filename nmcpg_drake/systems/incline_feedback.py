"""Fixed incline feedback: the monolithic baseline's to the hips (SPEC eqs 9-10), from the
incline sensory neuron's reading, a posture reflex to the torso oscillator from the
torso's pitch (ours, in both controllers), the body's lateral sway fed to the hip and
torso oscillators, the body's heading to the hips, the torso's pitch to the ankles' and the
body's excess speed added to the lean those reflexes answer (all ours, for the robot in
3D)."""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import ANKLES, HIPS, NUM_NEURONS, TORSO, ext, flex


@dataclasses.dataclass(frozen=True, kw_only=True)
class InclineFeedbackParams:
    signal: int  # 1, one of -1, 0, 1
    w_e: float  # 1/rad, extensor weight, >= 0; evolved in [0, 20]
    w_f: float  # 1/rad, flexor weight, >= 0; evolved in [0, 20]
    posture_gain: float = 0.0  # 1/rad, torso posture reflex k_p, >= 0; evolved in [0, 5]
    roll_hip_gain: float = 0.0  # 1/rad, the waist's roll to the hips k_rh, signed; in [-8, 8]
    roll_torso_gain: float = 0.0  # 1/rad, the waist's roll to the torso k_rt, signed; [-8, 8]
    posture_site: int = 0  # where the posture reflex acts: 0 the torso oscillator (the torso
    #                        joint pitches), 1 the hips' (it rolls: the hips pitch the torso)
    pitch_ankle_gain: float = 0.0  # 1/rad, the torso's pitch to both ankles k_pa, signed;
    #                                evolved in [-2, 2]
    speed_lean_gain: float = 0.0  # rad s/m, the excess speed's lean k_v, signed; [-0.5, 0.5]
    speed_set: float = 0.0  # m/s, the speed that adds no lean v_s, >= 0; evolved in [0, 1]
    heading_hip_gain: float = 0.0  # 1/rad, the waist's heading to the hips k_yh, signed;
    #                                evolved in [-1, 1]

    def __post_init__(self):
        if self.signal not in (-1, 0, 1):
            raise ValueError(f"incline feedback signal must be -1, 0 or 1, got {self.signal}")
        if not (self.w_e >= 0 and self.w_f >= 0):
            raise ValueError("incline feedback weights w_e, w_f must be >= 0")
        if not self.posture_gain >= 0:
            raise ValueError(f"posture gain must be >= 0, got {self.posture_gain}")
        if self.posture_site not in (0, 1):
            raise ValueError(f"posture site must be 0 (the torso) or 1 (the hips), got "
                             f"{self.posture_site!r}")
        if not (math.isfinite(self.roll_hip_gain) and math.isfinite(self.roll_torso_gain)):
            raise ValueError(f"roll gains must be finite, got {self.roll_hip_gain} and "
                             f"{self.roll_torso_gain}")
        if not math.isfinite(self.pitch_ankle_gain):
            raise ValueError(f"pitch ankle gain must be finite, got {self.pitch_ankle_gain}")
        if not math.isfinite(self.speed_lean_gain):
            raise ValueError(f"speed lean gain must be finite, got {self.speed_lean_gain}")
        if not (math.isfinite(self.speed_set) and self.speed_set >= 0):
            raise ValueError(f"set speed must be >= 0 m/s, got {self.speed_set}")
        if not math.isfinite(self.heading_hip_gain):
            raise ValueError(f"heading hip gain must be finite, got {self.heading_hip_gain}")

    @property
    def sways(self) -> bool:
        """Whether the roll feeds anything (is read) at all."""
        return self.roll_hip_gain != 0.0 or self.roll_torso_gain != 0.0

    @property
    def steers(self) -> bool:
        """Whether the heading feeds anything (is read) at all."""
        return self.heading_hip_gain != 0.0

    @property
    def kernel_args(self) -> tuple:
        """(signal, w_e, w_f, posture_gain, posture_site, roll_hip_gain, roll_torso_gain,
        pitch_ankle_gain, speed_lean_gain, speed_set, heading_hip_gain) as the compiled
        kernel takes them."""
        return (float(self.signal), float(self.w_e), float(self.w_f),
                float(self.posture_gain), int(self.posture_site), float(self.roll_hip_gain),
                float(self.roll_torso_gain), float(self.pitch_ankle_gain),
                float(self.speed_lean_gain), float(self.speed_set),
                float(self.heading_hip_gain))


class InclineFeedback(ParamsMixin, LeafSystem):
    """Feedback of the incline reading to the hip and torso oscillators.

    Hips (the baseline, eqs 9-10): feed_Ie = +signal w_e y to each hip extensor,
    feed_If = -signal w_f y to each flexor, y the incline sensory neuron's reading (what
    the neuromodulated controller's NMs are diffused from: the torso's pitch, or the
    ground's incline, through the neuron's own dynamics; ``incline_neuron``). In the
    baseline this is the drop-in alternative to the diffuser and receptor synapses; the
    neuromodulated controller has signal = 0.

    Posture (our reflex; the study is silent): +k_p incline to the torso extensor, -k_p
    incline to its flexor, the incline the torso's own pitch, so leaning forward drives the
    torso back (torso extension leans it back). Where the torso joint turns about the
    forward axis (the study's torso, ``posture_site`` 1) it cannot pitch the torso, so the
    same terms go to both hips' extensors and flexors instead: the standing hip's extension
    is what leans the waist and torso back then. Its output is added to the hip feedback.

    Ankles (ours, ``pitch_ankle_gain`` k_pa; the design's ``pitch_feedback``): +k_pa incline
    to both ankles' extensors, -k_pa incline to their flexors, so that leaning forward
    presses the standing foot's toe down, which pushes the body back (the ankle's reflex,
    the torque a standing human's calf answers a lean with).

    Speed (ours, ``speed_lean_gain`` k_v and ``speed_set`` v_s; the design's
    ``pitch_feedback`` 2): the posture and ankle reflexes answer the lean
    incline + k_v (v - v_s), v the waist's forward speed (``SpeedSensor``), instead of the
    incline alone: a body faster than v_s (k_v > 0) is answered as if it leaned further
    forward, so the reflexes brake a walker that festinates (leans and speeds up
    together); the incline neuron and the hips' eqs 9-10 still read the pitch alone.

    Sway (ours, for the robot in 3D, where the study's torso joint turns about the forward
    axis): the waist's roll phi (``roll_sensor``; 0 on the planar base) fed to the hips
    antisymmetrically, +k_rh phi to the left hip's flexor and the right hip's extensor and
    -k_rh phi to the left hip's extensor and the right hip's flexor (leaning right, onto
    the right foot, swings the left leg forward), and +k_rt phi to the torso extensor, -k_rt
    phi to its flexor: how a 3D CPG walker locks its stepping to its lateral rocking
    (Miyakoshi, Taga et al. 1998).

    Heading (ours, ``heading_hip_gain`` k_yh; the design's ``roll_feedback`` 3): the waist's
    heading psi (``HeadingSensor``, from the course's direction, + turned left) to the hips
    in the sway's antisymmetric pattern, +k_yh psi to the left hip's flexor and the right
    hip's extensor and -k_yh psi to the others, so that the legs' unequal swings steer the
    walk back; a robot whose legs only pitch has no other way to turn.

    .. pydrake_system::

        name: InclineFeedback
        input_ports:
        - incline
        - incline_reading
        - roll
        - forward_speed
        - heading
        output_ports:
        - feedback

    Input ports:
      incline (1): [0] the incline sensor's reading, the torso's pitch (rad).
      incline_reading (1): [0] the incline sensory neuron's reading y (rad).
      roll (1): [0] the waist's roll phi (rad, positive leaning right; ``RollSensor``).
      forward_speed (1): [0] the waist's forward speed v (m/s; ``SpeedSensor``); read only
        where k_v is not 0.
      heading (1): [0] the waist's heading psi (rad, + turned left; ``HeadingSensor``); read
        only where k_yh is not 0.

    Output ports:
      feedback (14): feed per neuron (1); zero except the hip, torso and ankle neurons.
    """

    def __init__(self, *, params: InclineFeedbackParams):
        super().__init__()
        self._declare_params(params)
        self._incline_input = self.DeclareVectorInputPort("incline", 1)
        self._reading_input = self.DeclareVectorInputPort("incline_reading", 1)
        self._roll_input = self.DeclareVectorInputPort("roll", 1)
        self._speed_input = self.DeclareVectorInputPort("forward_speed", 1)
        self._heading_input = self.DeclareVectorInputPort("heading", 1)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_incline_input_port(self):
        return self._incline_input

    def get_incline_reading_input_port(self):
        return self._reading_input

    def get_roll_input_port(self):
        return self._roll_input

    def get_forward_speed_input_port(self):
        return self._speed_input

    def get_heading_input_port(self):
        return self._heading_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        params = self.get_params(context)
        speed = (self._speed_input.Eval(context)[0] if params.speed_lean_gain != 0.0
                 else 0.0)
        heading = self._heading_input.Eval(context)[0] if params.steers else 0.0
        output.SetFromVector(incline_feedback(self._incline_input.Eval(context)[0],
                                              self._reading_input.Eval(context)[0],
                                              self._roll_input.Eval(context)[0], params,
                                              speed=speed, heading=heading))


_HIP_EXT = np.array([ext(j) for j in HIPS])
_HIP_FLEX = np.array([flex(j) for j in HIPS])


_TORSO_EXT, _TORSO_FLEX = ext(TORSO), flex(TORSO)
_ANKLE_EXT = np.array([ext(j) for j in ANKLES])
_ANKLE_FLEX = np.array([flex(j) for j in ANKLES])


_HIP_SIDE = np.array([1.0, -1.0])  # the sway's sign at each hip (HIPS: left, right)


@numba.njit(cache=True)
def _incline_feedback(incline, reading, roll, speed, heading, signal, w_e, w_f, posture_gain,
                      posture_site, roll_hip, roll_torso, pitch_ankle, speed_lean, speed_set,
                      heading_hip):
    """Eqs 9-10 from the incline neuron's reading, the posture reflex from the lean (to
    the torso, or with ``posture_site`` 1 to the hips), the sway from the roll (and the
    heading, with ``heading_hip``) and the ankles' reflex from the lean, the lean the
    incline plus ``speed_lean`` times the speed's excess over ``speed_set`` (compiled;
    angles rad, speeds m/s): feed (14)."""
    feed = np.zeros(NUM_NEURONS)
    lean = incline + speed_lean * (speed - speed_set) if speed_lean != 0.0 else incline
    posture = posture_gain * lean
    hip_posture, torso_posture = (posture, 0.0) if posture_site == 1 else (0.0, posture)
    for k in range(_HIP_EXT.shape[0]):
        sway = _HIP_SIDE[k] * roll_hip * roll
        if heading_hip != 0.0:
            sway += _HIP_SIDE[k] * heading_hip * heading
        feed[_HIP_EXT[k]] = signal * w_e * reading - sway + hip_posture
        feed[_HIP_FLEX[k]] = -signal * w_f * reading + sway - hip_posture
    feed[_TORSO_EXT] = torso_posture + roll_torso * roll
    feed[_TORSO_FLEX] = -torso_posture - roll_torso * roll
    ankle = pitch_ankle * lean
    for k in range(_ANKLE_EXT.shape[0]):
        feed[_ANKLE_EXT[k]] = ankle
        feed[_ANKLE_FLEX[k]] = -ankle
    return feed


def incline_feedback(incline: float, reading: float, roll: float,
                     params: InclineFeedbackParams, *, speed: float = 0.0,
                     heading: float = 0.0) -> np.ndarray:
    """feed (14) to the hip neurons from the incline neuron's ``reading``, the waist's
    ``roll`` and its ``heading``, and to the torso (or hip) and ankle neurons from the lean
    (the ``incline``, the torso's pitch, and the waist's forward ``speed``) and the roll
    (rad, m/s)."""
    return _incline_feedback(float(incline), float(reading), float(roll), float(speed),
                             float(heading), *params.kernel_args)
