"""The whole CPG controller in one discrete LeafSystem: the fast path trials run on.

The same controller as the diagram of one system per part (``builder`` with
``ControllerConfig(fused=False)``: HipFeedback, InclineSensor, InclineFeedback,
StanceFeedback, NeuromodulatorDiffuser, ReceptorSynapses, MatsuokaCpg,
AntagonisticActuator), computed by the same compiled kernels of those modules (numba), in
the same order, on the same samples: the two give bit-identical trajectories
(``tests/systems/test_cpg_controller.py``). What it saves is the framework's work between
the parts and the interpreter's between the kernels: one Python callback per control
period, which makes one call into compiled code, instead of seven callbacks plus one for
the torques. The torques it holds are state (computed in the same update from the new CPG
state, by the same kernel), so the plant reads them through a
state output port with no Python at all between control updates.
"""

from __future__ import annotations

import numba
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import BasicVector, LeafSystem

from ._params import ParamsMixin
from .actuator import _NO_ANGLES, _antagonistic_torques, antagonistic_torques
from .controller import ControllerParams
from .diffuser import NUM_NMS, _diffused_concentrations, diffused_concentrations
from .ground_incline import (GroundInclineParams, _ground_incline_start,
                             _ground_incline_update)
from .hip_feedback import _hip_feedback, _sensed_angles, check_frame, check_thigh_maps
from .incline_feedback import _incline_feedback
from .incline_neuron import _incline_reading
from .incline_sensor import pitch, state_pitch
from .heading_sensor import heading as body_heading
from .roll_sensor import roll as body_roll
from .matsuoka import _rk4_advance
from ..model.network import NUM_NEURONS, NUM_OSCILLATORS
from .receptor_synapses import _synapse_weights, synapse_weights
from .stance_feedback import _stance_feedback, check_leg_indices

_NO_NEUROMODULATORS = np.zeros(NUM_NMS)
_NO_EXTRA_FEEDBACK = np.zeros(0)

# The parts of ``controller.PARTS`` this system computes (in ``_controller_update``); a
# controller's other parts run beside it as their own systems, their feedback summed in
# after these' (the ``extra_feedback`` input).
COMPUTED = frozenset((
    "incline_sensor", "roll_sensor", "heading_sensor", "speed_sensor", "incline_neuron",
    "hip_feedback", "incline_feedback", "stance_feedback", "feedback_sum", "diffuser",
    "no_neuromodulators", "receptor_synapses", "cpg", "joint_angles", "actuator",
    "ground_incline"))


# The controller's state vector (group 0): the CPG's [u; f], then the incline neuron's r,
# then the ground incline sensor's state (its held reading and the feet's still counts),
# then the speed sensor's mean.
_X = slice(0, 2 * NUM_NEURONS)
_R = 2 * NUM_NEURONS
_G = slice(2 * NUM_NEURONS + 1, 2 * NUM_NEURONS + 4)
_V = 2 * NUM_NEURONS + 4
STATE_SIZE = 2 * NUM_NEURONS + 5


@numba.njit(cache=True)
def _controller_update(state, plant_state, incline, roll, heading, contact_forces,
                       extra_feedback, pitch_map, speed_index, hip_q,
                       thigh_maps, frame, foot_maps, leg_v, still_rate, still_periods,
                       neuromodulated, h, substeps, alpha, offset, source, speed_alpha,
                       hip_gain, signal,
                       w_e, w_f, posture_gain, posture_site, roll_hip, roll_torso, pitch_ankle,
                       speed_lean, speed_set, heading_hip,
                       stance_threshold, stance_gains, stance_torso,
                       thresholds, concentrations, knockout, default_weights, receptors,
                       weights, b, bias, tau_r, tau_a, gains, effort_limits, cocontraction):
    """One control update (compiled), made of the parts' own kernels in the description's
    order (``controller.PARTS``): the incline (from the plant state through ``pitch_map``,
    or, with an empty map, ``incline`` as read from the body's pose), the waist's forward
    speed (the plant state at ``speed_index``; 0 where it is -1) and its leaky mean
    (``speed_sensor``, ``speed_alpha`` 1: the speed itself), the sensed hip angles
    (``hip_feedback._sensed_angles``: the hip joints at ``hip_q``, with ``frame`` 1 the
    thighs' pitches), then the incline neuron's reading
    (of the incline, or with source 1 of the ground incline held in the state), feedback
    (the hips' from their angles, the fixed incline feedback from the reading and the sway
    from the waist's ``roll`` and ``heading`` (0 on the planar base), the legs' stance
    feedback from the generalized ``contact_forces`` at ``leg_v``, then the terms of the
    parts run beside this system, ``extra_feedback``: 14 values a part), diffusion,
    synapses, the CPG's RK4 steps, then the torques of the new CPG state, and the ground
    incline sensor's next state (kept as is without foot maps: a (2, 0) array).
    ``state`` is [x; r; g; m] (``STATE_SIZE``); returns (the next state, torques)."""
    n = 2 * NUM_NEURONS
    x, r, g = state[:n], state[n], state[n + 1:n + 4]
    if pitch_map.shape[0] > 0:
        incline = state_pitch(plant_state, pitch_map)
    speed = _incline_reading(  # the mean (offset 0: the reading is the next state)
        state[n + 4], plant_state[speed_index] if speed_index >= 0 else 0.0, speed_alpha,
        0.0)[1]
    hip_joint_angles = _sensed_angles(plant_state, hip_q, thigh_maps, frame)
    reading, r = _incline_reading(r, g[0] if source == 1 else incline, alpha, offset)
    feed = (_hip_feedback(hip_joint_angles, hip_gain)
            + _incline_feedback(incline, reading, roll, speed, heading, signal, w_e, w_f,
                                posture_gain, posture_site, roll_hip, roll_torso,
                                pitch_ankle, speed_lean, speed_set, heading_hip)
            + _stance_feedback(contact_forces, leg_v, stance_threshold, stance_gains,
                               stance_torso))
    for k in range(extra_feedback.shape[0] // NUM_NEURONS):
        feed = feed + extra_feedback[k * NUM_NEURONS:(k + 1) * NUM_NEURONS]
    if neuromodulated:
        c = _diffused_concentrations(reading, thresholds, concentrations, knockout)
    else:
        c = np.zeros(NUM_NMS)
    w_ext = _synapse_weights(c, default_weights, receptors)
    x = _rk4_advance(x, feed, w_ext, weights, b, bias, tau_r, tau_a, h, substeps)
    torques = _antagonistic_torques(np.maximum(x[:NUM_NEURONS], 0.0), gains, effort_limits,
                                    cocontraction, _NO_ANGLES, False)
    if foot_maps.shape[1] > 0:
        g = _ground_incline_update(g, plant_state, foot_maps, still_rate, still_periods)
    out = np.empty(n + 5)
    out[:n] = x
    out[n] = r
    out[n + 1:n + 4] = g
    out[n + 4] = speed
    return out, torques


def _kernel_args(params: ControllerParams) -> tuple:
    """The parameters of :func:`_controller_update` from one ControllerParams, packed once
    per parameter object (a genome's) and kept on it."""
    args = params.__dict__.get("_kernel_args")
    if args is None:
        cpg, actuator = params.cpg, params.actuator
        args = ((float(params.hip_feedback.gain),) + params.incline_feedback.kernel_args
                + params.stance_feedback.kernel_args + params.diffuser.kernel_args
                + (params.synapses.default_weights, params.synapses.receptors, cpg.weights,
                   float(cpg.b), float(cpg.bias), float(cpg.tau_r), float(cpg.tau_a),
                   actuator.gains, actuator.effort_limits, actuator.cocontraction))
        object.__setattr__(params, "_kernel_args", args)
    return args


class CpgController(ParamsMixin, LeafSystem):
    """Sensors, neuromodulation, Matsuoka CPG and actuators of one controller, fused.

    .. pydrake_system::

        name: CpgController
        input_ports:
        - plant_state
        - contact_forces
        - body_poses (without a pitch_map)
        - extra_feedback (with num_extra_feedback > 0)
        output_ports:
        - torques
        - y
        - state
        - incline
        - incline_reading
        - ground_incline
        - concentrations
        - weights

    Input ports:
      plant_state (nq + nv): the MultibodyPlant's state; hip angles at
        ``hip_position_indices`` (left, right), or the thighs' pitches through
        ``thigh_pitch_maps`` where the hip feedback's frame is 1 (``HipFeedback``); the
        waist's forward speed at ``speed_index`` (``SpeedSensor``; -1: none, read as 0).
      contact_forces (nv): the plant's generalized contact forces on the robot (N m), for
        the stance feedback (``StanceFeedback``: the legs' joints at
        ``leg_velocity_indices``); read only where a stance gain (the legs' or the torso's)
        is not zero, so it may stay unconnected in a controller without stance feedback.
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses``; the incline
        is the pitch of body ``incline_body_index``, the sway the roll of body
        ``roll_body_index`` (``RollSensor``; read only where the sway gains are not both
        zero, and taken as 0 with a pitch map: the planar base, where it is 0), its
        heading that body's (``HeadingSensor``; read only where the heading gain is not
        zero, 0 with a pitch map). Declared only without a ``pitch_map``;
        with one (``incline_sensor.planar_pitch_map``) the incline is read from
        plant_state, as ``InclineSensor`` does with the same map.
      extra_feedback (14 ``num_extra_feedback``): the feedback terms (1) of the parts
        that run beside this system (``controller.PARTS`` entries not in
        :data:`COMPUTED`), 14 a part in their order, added to the CPG's feedback after
        this system's own. Declared only with ``num_extra_feedback`` > 0.

    Output ports:
      torques (7): joint torques T_j (N m), ``biped.JOINTS`` order, held between control
        updates: a state output port (the torque state below).
      y (14): neuron outputs (1). Depends on the state only.
      state (28): [u (14); f (14)] (1), from the state.
      incline (1): [0] the incline sensor's reading (rad), from the current inputs.
      incline_reading (1): [0] the incline neuron's reading (rad), what the NMs are
        diffused from and the monolithic baseline's hip feedback reads
        (``incline_neuron.InclineNeuron``: the incline itself with tau = 0,
        offset = 0 and source 0), from the current inputs and the neuron's state.
      ground_incline (1): [0] the ground incline sensor's held reading (rad, positive on a
        downhill; ``ground_incline.GroundInclineSensor``), from the state (0 without
        ``foot_maps``).
      concentrations (4): c_NM1..4(t) (1), from the current inputs (zeros in the
        monolithic controller).
      weights (14): external-input synapse weights (1), from the current inputs.

    State (discrete), two groups (one read and two writes an update: each costs a call
    into Drake): group 0 (``STATE_SIZE`` = 33), [0:28] the CPG's [u; f], advanced every
    ``period`` s by ``substeps`` RK4 steps with the inputs sampled at the update, [28] the
    incline neuron's state r (rad), advanced by the same update and set to the incline by
    an initialization event (to the ground incline where the neuron's source is 1),
    [29:32] the ground incline sensor's state (its held reading, rad, and the two feet's
    still counts, ``ground_incline``), kept given ``foot_maps`` (the planar base) and set
    at initialization to [the feet's mean pitch, 0, 0], and [32] the speed sensor's mean
    m (m/s, ``SpeedSensor``), advanced by the same update and set to the speed at
    initialization; group 1, the torques (7, N m) of
    the actuators for the CPG state, T = antagonistic_torques(max(u, 0)), written by the
    same update, by :meth:`set_state`, and by the initialization event (so that a context
    reset to its defaults and given new parameters holds the right torques once the
    Simulator is initialized). Parameters: one ``ControllerParams``.
    """

    def __init__(self, *, params: ControllerParams, neuromodulated: bool, period: float,
                 substeps: int, initial_state, num_plant_states: int,
                 hip_position_indices, incline_body_index: int, roll_body_index: int,
                 num_velocities: int, leg_velocity_indices,
                 pitch_map=None, foot_maps=None, thigh_pitch_maps=None,
                 num_extra_feedback: int = 0, speed_index: int = -1):
        super().__init__()
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period}")
        if not (isinstance(substeps, int) and substeps >= 1):
            raise ValueError(f"substeps must be a positive integer, got {substeps}")
        x0 = np.asarray(initial_state, dtype=float)
        if x0.shape != (2 * NUM_NEURONS,):
            raise ValueError(f"initial_state must have {2 * NUM_NEURONS} elements")
        self._neuromodulated = bool(neuromodulated)
        self._h = period / substeps
        self._period = float(period)
        self._substeps = substeps
        self._hip_q = np.asarray(hip_position_indices, dtype=int)
        self._thigh_maps = check_thigh_maps(thigh_pitch_maps, num_plant_states)
        self._kernel_thigh_maps = (np.zeros((2, 0)) if self._thigh_maps is None
                                   else np.ascontiguousarray(self._thigh_maps, dtype=float))
        self._cached_args = (None, False, False, False, ())
        self._incline_body = int(incline_body_index)
        self._roll_body = int(roll_body_index)
        if not (isinstance(speed_index, int) and -1 <= speed_index < num_plant_states):
            raise ValueError(f"speed_index must be -1 or in [0, {num_plant_states}), got "
                             f"{speed_index!r}")
        self._speed_index = speed_index
        self._declare_params(params)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._legs = check_leg_indices(leg_velocity_indices, num_velocities)
        self._no_contact = np.zeros(num_velocities)
        self._forces_input = self.DeclareVectorInputPort("contact_forces", num_velocities)
        self._pitch_map = None if pitch_map is None else np.asarray(pitch_map, dtype=float)
        if self._pitch_map is not None and self._pitch_map.size != num_plant_states:
            raise ValueError(f"pitch_map needs {num_plant_states} values")
        self._kernel_pitch_map = (np.zeros(0) if self._pitch_map is None
                                  else self._pitch_map)
        self._poses_input = None
        if pitch_map is None:
            self._poses_input = self.DeclareAbstractInputPort(
                "body_poses", AbstractValue.Make([RigidTransform()]))
        if not (isinstance(num_extra_feedback, int) and num_extra_feedback >= 0):
            raise ValueError(f"num_extra_feedback must be an integer >= 0, got "
                             f"{num_extra_feedback!r}")
        self._extra_input = None
        if num_extra_feedback > 0:
            self._extra_input = self.DeclareVectorInputPort(
                "extra_feedback", NUM_NEURONS * num_extra_feedback)
        state0 = np.zeros(STATE_SIZE)
        state0[_X] = x0
        self._state_index = self.DeclareDiscreteState(BasicVector(state0))
        self._torques_index = self.DeclareDiscreteState(NUM_OSCILLATORS)
        self._foot_maps = None if foot_maps is None else np.asarray(foot_maps, dtype=float)
        self._kernel_foot_maps = (np.zeros((2, 0)) if self._foot_maps is None
                                  else self._foot_maps)
        self._ground = GroundInclineParams()
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize_torques)
        self._torques_output = self.DeclareStateOutputPort("torques", self._torques_index)
        self._y_output = self.DeclareVectorOutputPort(
            "y", NUM_NEURONS, self._calc_y, prerequisites_of_calc={self.xd_ticket()})
        self._state_output = self.DeclareVectorOutputPort(
            "state", 2 * NUM_NEURONS, self._calc_state, prerequisites_of_calc={self.xd_ticket()})
        self._incline_output = self.DeclareVectorOutputPort("incline", 1, self._calc_incline)
        self._reading_output = self.DeclareVectorOutputPort(
            "incline_reading", 1, self._calc_incline_reading)
        self._ground_output = self.DeclareVectorOutputPort(
            "ground_incline", 1, self._calc_ground_incline,
            prerequisites_of_calc={self.discrete_state_ticket(self._state_index)})
        self._concentrations_output = self.DeclareVectorOutputPort(
            "concentrations", NUM_NMS, self._calc_concentrations)
        self._weights_output = self.DeclareVectorOutputPort(
            "weights", NUM_NEURONS, self._calc_weights)

    # Ports.
    def get_plant_state_input_port(self):
        return self._state_input

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_contact_forces_input_port(self):
        return self._forces_input

    def get_extra_feedback_input_port(self):
        return self._extra_input

    def get_torques_output_port(self):
        return self._torques_output

    def get_y_output_port(self):
        return self._y_output

    def get_state_output_port(self):
        return self._state_output

    def get_incline_output_port(self):
        return self._incline_output

    def get_incline_reading_output_port(self):
        return self._reading_output

    def get_ground_incline_output_port(self):
        return self._ground_output

    def get_concentrations_output_port(self):
        return self._concentrations_output

    def get_weights_output_port(self):
        return self._weights_output

    @property
    def num_neurons(self) -> int:
        return NUM_NEURONS

    # State.
    def get_state(self, context) -> np.ndarray:
        return context.get_discrete_state(self._state_index).value()[_X].copy()

    def set_state(self, context, x) -> None:
        """Sets the CPG state [u; f] and the torques it commands (with the context's
        parameters)."""
        state = context.get_discrete_state(self._state_index).CopyToVector()
        state[_X] = x
        context.SetDiscreteState(self._state_index, state)
        context.SetDiscreteState(self._torques_index, self._torques(
            np.asarray(x, dtype=float), self.get_params(context)))

    # The controller's signals, in the order the diagram of parts computes them.
    def _incline(self, context) -> float:
        if self._poses_input is None:
            return state_pitch(self._state_input.Eval(context), self._pitch_map)
        return pitch(self._poses_input.Eval(context)[self._incline_body])

    def _neuron_args(self, params: ControllerParams) -> tuple:
        """(alpha, offset, source) of the incline neuron, per parameter object."""
        args = params.__dict__.get("_neuron_args")
        if args is None:
            neuron = params.incline_neuron
            args = (neuron.alpha(self._period), float(neuron.offset), int(neuron.source))
            object.__setattr__(params, "_neuron_args", args)
        return args

    def _neuron_input(self, context, params: ControllerParams) -> float:
        """The incline neuron's input: the incline, or (source 1) the ground incline held
        in the state."""
        if params.incline_neuron.source == 1:
            return context.get_discrete_state(self._state_index).GetAtIndex(_G.start)
        return self._incline(context)

    def _reading(self, context, params: ControllerParams) -> float:
        alpha, offset, _ = self._neuron_args(params)
        return _incline_reading(context.get_discrete_state(self._state_index).GetAtIndex(_R),
                                self._neuron_input(context, params), alpha, offset)[0]

    def _concentrations(self, incline: float, params: ControllerParams) -> np.ndarray:
        if not self._neuromodulated:
            return _NO_NEUROMODULATORS
        return diffused_concentrations(incline, params.diffuser)

    def _update_args(self, params: ControllerParams) -> tuple:
        """(whether the update reads the contact forces, whether it reads the roll, whether
        the heading, the arguments of :func:`_controller_update` after the state, the plant
        state, the incline, the roll, the heading and the contact forces): this system's
        maps and numerics and ``params``' values, packed once per parameter object (a
        trial's) and kept. The forces are read only where the stance feedback acts (a gain
        not 0), the roll only where the sway feedback does, the heading only where its gain
        is not 0."""
        cached, reads_forces, reads_roll, reads_heading, args = self._cached_args
        if cached is not params:
            check_frame(params.hip_feedback.frame, self._thigh_maps)
            reads_forces = params.stance_feedback.active
            reads_roll = params.incline_feedback.sways
            reads_heading = params.incline_feedback.steers
            args = ((self._kernel_pitch_map, self._speed_index, self._hip_q,
                     self._kernel_thigh_maps,
                     int(params.hip_feedback.frame), self._kernel_foot_maps,
                     self._legs, self._ground.still_rate, self._ground.still_periods,
                     self._neuromodulated, self._h, self._substeps)
                    + self._neuron_args(params)
                    + (params.speed_sensor.alpha(self._period),) + _kernel_args(params))
            self._cached_args = (params, reads_forces, reads_roll, reads_heading, args)
        return reads_forces, reads_roll, reads_heading, args

    def _discrete_update(self, context, discrete_state):
        # One read of the plant state (the incline and the hip angles come from it in the
        # kernel; with a floating base the incline, and where the sway feedback acts the
        # roll, from the bodies' poses, here), one of the contact forces where the stance
        # feedback acts, one of the parts beside it where there are any, one of the
        # state, one write of each state group.
        reads_forces, reads_roll, reads_heading, args = self._update_args(
            self.get_params(context))
        plant_state = self._state_input.Eval(context)
        incline = roll = heading = 0.0
        if self._poses_input is not None:
            poses = self._poses_input.Eval(context)
            incline = pitch(poses[self._incline_body])
            if reads_roll:
                roll = body_roll(poses[self._roll_body])
            if reads_heading:
                heading = body_heading(poses[self._roll_body])
        forces = self._forces_input.Eval(context) if reads_forces else self._no_contact
        extra = (_NO_EXTRA_FEEDBACK if self._extra_input is None
                 else self._extra_input.Eval(context))
        state, torques = _controller_update(
            context.get_discrete_state(self._state_index).value(), plant_state, incline,
            roll, heading, forces, extra, *args)
        discrete_state.set_value(self._state_index, state)
        discrete_state.set_value(self._torques_index, torques)

    @staticmethod
    def _torques(x, params: ControllerParams) -> np.ndarray:
        return antagonistic_torques(np.maximum(x[:NUM_NEURONS], 0.0), params.actuator)

    def _initialize_torques(self, context, discrete_state):
        state = context.get_discrete_state(self._state_index).CopyToVector()
        params = self.get_params(context)
        discrete_state.set_value(self._torques_index, self._torques(state, params))
        if self._foot_maps is not None:
            state[_G] = _ground_incline_start(self._state_input.Eval(context), self._foot_maps)
        elif params.incline_neuron.source == 1:
            raise ValueError("the ground incline (source 1) needs foot_maps (a planar base)")
        state[_R] = state[_G.start] if params.incline_neuron.source == 1 else self._incline(
            context)
        state[_V] = (self._state_input.Eval(context)[self._speed_index]
                     if self._speed_index >= 0 else 0.0)
        discrete_state.set_value(self._state_index, state)

    def _y(self, context) -> np.ndarray:
        return np.maximum(context.get_discrete_state(self._state_index).value()[:NUM_NEURONS],
                          0.0)

    def _calc_y(self, context, output):
        output.SetFromVector(self._y(context))

    def _calc_incline(self, context, output):
        output.SetAtIndex(0, self._incline(context))

    def _calc_ground_incline(self, context, output):
        output.SetAtIndex(0, context.get_discrete_state(self._state_index).GetAtIndex(
            _G.start))

    def _calc_state(self, context, output):
        output.SetFromVector(context.get_discrete_state(self._state_index).value()[_X])

    def _calc_incline_reading(self, context, output):
        output.SetAtIndex(0, self._reading(context, self.get_params(context)))

    def _calc_concentrations(self, context, output):
        params = self.get_params(context)
        output.SetFromVector(self._concentrations(self._reading(context, params), params))

    def _calc_weights(self, context, output):
        params = self.get_params(context)
        output.SetFromVector(synapse_weights(
            self._concentrations(self._reading(context, params), params), params.synapses))
