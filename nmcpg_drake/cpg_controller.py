"""The whole CPG controller in one discrete LeafSystem: the fast path trials run on.

The same controller as the diagram of one system per part (``builder`` with
``ControllerConfig(fused=False)``: HipFeedback, InclineSensor, InclineFeedback,
NeuromodulatorDiffuser, ReceptorSynapses, MatsuokaCpg, AntagonisticActuator), computed by
the same functions of those modules, in the same order, on the same samples: the two give
bit-identical trajectories (``tests/test_cpg_controller.py``). What it saves is the
framework's work between the parts: one Python callback per control period instead of
seven, plus one for the torques it then holds. Measured (``nmcpg bench``), that is 7 % of a
plant step: most of the closed loop's extra cost is elsewhere (the RK4 sub-steps, the
plant's outputs evaluated for the controller).
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import BasicVector, LeafSystem

from ._params import ParamsMixin
from .actuator import antagonistic_torques
from .controller import ControllerParams
from .diffuser import NUM_NMS, diffused_concentrations
from .hip_feedback import hip_feedback
from .incline_feedback import incline_feedback
from .incline_sensor import pitch
from .matsuoka import matsuoka_advance
from .network import NUM_NEURONS, NUM_OSCILLATORS
from .receptor_synapses import synapse_weights

_NO_NEUROMODULATORS = np.zeros(NUM_NMS)


class CpgController(ParamsMixin, LeafSystem):
    """Sensors, neuromodulation, Matsuoka CPG and actuators of one controller, fused.

    .. pydrake_system::

        name: CpgController
        input_ports:
        - plant_state
        - body_poses
        output_ports:
        - torques
        - y
        - state
        - incline
        - concentrations
        - weights

    Input ports:
      plant_state (nq + nv): the MultibodyPlant's state; hip angles at
        ``hip_position_indices`` (left, right).
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses``; the incline
        is the pitch of body ``incline_body_index``.

    Output ports:
      torques (7): joint torques T_j (N m), ``biped.JOINTS`` order; depend on the state and
        parameters alone (held between control updates).
      y (14): neuron outputs (1). Depends on the state only.
      state (28): [u (14); f (14)] (1).
      incline (1): [0] the incline reading (rad), from the current inputs.
      concentrations (4): c_NM1..4(t) (1), from the current inputs (zeros in the
        monolithic controller).
      weights (14): external-input synapse weights (1), from the current inputs.

    State: the CPG's [u; f], discrete, advanced every ``period`` s by ``substeps`` RK4
    steps with the inputs sampled at the update. Parameters: one ``ControllerParams``.
    """

    def __init__(self, *, params: ControllerParams, neuromodulated: bool, period: float,
                 substeps: int, initial_state, num_plant_states: int,
                 hip_position_indices, incline_body_index: int):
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
        self._substeps = substeps
        self._hip_q = np.asarray(hip_position_indices, dtype=int)
        self._incline_body = int(incline_body_index)
        self._declare_params(params)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._poses_input = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._state_index = self.DeclareDiscreteState(BasicVector(x0))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
        state_only = {self.xd_ticket(), self.all_parameters_ticket()}
        self._torques_output = self.DeclareVectorOutputPort(
            "torques", NUM_OSCILLATORS, self._calc_torques, prerequisites_of_calc=state_only)
        self._y_output = self.DeclareVectorOutputPort(
            "y", NUM_NEURONS, self._calc_y, prerequisites_of_calc={self.xd_ticket()})
        self._state_output = self.DeclareStateOutputPort("state", self._state_index)
        self._incline_output = self.DeclareVectorOutputPort("incline", 1, self._calc_incline)
        self._concentrations_output = self.DeclareVectorOutputPort(
            "concentrations", NUM_NMS, self._calc_concentrations)
        self._weights_output = self.DeclareVectorOutputPort(
            "weights", NUM_NEURONS, self._calc_weights)

    # Ports.
    def get_plant_state_input_port(self):
        return self._state_input

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_torques_output_port(self):
        return self._torques_output

    def get_y_output_port(self):
        return self._y_output

    def get_state_output_port(self):
        return self._state_output

    def get_incline_output_port(self):
        return self._incline_output

    def get_concentrations_output_port(self):
        return self._concentrations_output

    def get_weights_output_port(self):
        return self._weights_output

    @property
    def num_neurons(self) -> int:
        return NUM_NEURONS

    # State.
    def get_state(self, context) -> np.ndarray:
        return context.get_discrete_state(self._state_index).CopyToVector()

    def set_state(self, context, x) -> None:
        context.SetDiscreteState(self._state_index, x)

    # The controller's signals, in the order the diagram of parts computes them.
    def _incline(self, context) -> float:
        return pitch(self._poses_input.Eval(context)[self._incline_body])

    def _concentrations(self, incline: float, params: ControllerParams) -> np.ndarray:
        if not self._neuromodulated:
            return _NO_NEUROMODULATORS
        return diffused_concentrations(incline, params.diffuser)

    def _discrete_update(self, context, discrete_state):
        params = self.get_params(context)
        incline = self._incline(context)
        feed = (hip_feedback(self._state_input.Eval(context)[self._hip_q], params.hip_feedback)
                + incline_feedback(incline, params.incline_feedback))
        w_ext = synapse_weights(self._concentrations(incline, params), params.synapses)
        x = context.get_discrete_state(self._state_index).value()
        discrete_state.set_value(self._state_index, matsuoka_advance(
            x, feed, w_ext, params.cpg, self._h, self._substeps))

    def _y(self, context) -> np.ndarray:
        return np.maximum(context.get_discrete_state(self._state_index).value()[:NUM_NEURONS],
                          0.0)

    def _calc_torques(self, context, output):
        output.SetFromVector(antagonistic_torques(self._y(context),
                                                  self.get_params(context).actuator))

    def _calc_y(self, context, output):
        output.SetFromVector(self._y(context))

    def _calc_incline(self, context, output):
        output.SetAtIndex(0, self._incline(context))

    def _calc_concentrations(self, context, output):
        output.SetFromVector(self._concentrations(self._incline(context),
                                                  self.get_params(context)))

    def _calc_weights(self, context, output):
        params = self.get_params(context)
        output.SetFromVector(synapse_weights(
            self._concentrations(self._incline(context), params), params.synapses))
