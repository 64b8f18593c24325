"""The controller's Drake LeafSystems, one a module (SPEC sections 3-4).

* :mod:`.matsuoka`: the Matsuoka oscillator network (``MatsuokaCpg``).
* :mod:`.hip_feedback`: hip-angle sensory feedback to the hip oscillators (``HipFeedback``).
* :mod:`.incline_sensor`: a body's sagittal pitch relative to gravity (``InclineSensor``).
* :mod:`.roll_sensor`: a body's lateral tilt relative to gravity (``RollSensor``; ours, for
  the robot in 3D).
* :mod:`.heading_sensor`: a body's turn from the course's direction (``HeadingSensor``;
  ours, for the robot in 3D).
* :mod:`.speed_sensor`: a body's forward speed or its leaky mean (``SpeedSensor``; ours,
  for the robot in 3D).
* :mod:`.incline_neuron`: the incline sensory neuron's leaky, offset reading
  (``InclineNeuron``; the study's instantaneous reading with tau = 0, offset = 0).
* :mod:`.diffuser`: the incline neuron's neuromodulator diffusion (``NeuromodulatorDiffuser``).
* :mod:`.receptor_synapses`: receptor-carrying hip input synapses (``ReceptorSynapses``).
* :mod:`.incline_feedback`: the monolithic baseline's fixed incline feedback, the torso's
  posture reflex and the sway feedback (``InclineFeedback``).
* :mod:`.ground_incline`: the ground's incline under a standing foot, and which feet stand
  (``GroundInclineSensor``; ours).
* :mod:`.stance_feedback`: a standing leg's feedback to its oscillators
  (``StanceFeedback``; ours).
* :mod:`.actuator`: antagonistic muscle-like actuators (``AntagonisticActuator``).
* :mod:`.foot_contact`: foot contact forces for logging (``FootContactSensor``).
* :mod:`.noop_event`: a periodic event that does nothing, the benchmark's probe of what one
  Python event costs (``NoOpEvent``).
* :mod:`.cpg_controller`: all of the above fused into one discrete system (``CpgController``),
  the fast path that trials run on.

Shared helpers: :mod:`._params` (genome-dependent parameters held in the context) and
:mod:`.controller` (from a genome to each system's parameters). Modules here may import from
:mod:`nmcpg_drake.model`, never from :mod:`nmcpg_drake.evolve` or :mod:`nmcpg_drake.stability`.
"""

from .actuator import ActuatorParams, AntagonisticActuator
from .controller import ControllerParams, controller_params
from .cpg_controller import CpgController
from .diffuser import DiffuserParams, NeuromodulatorDiffuser
from .foot_contact import FootContactSensor
from .ground_incline import GroundInclineParams, GroundInclineSensor
from .heading_sensor import HeadingSensor
from .hip_feedback import HipFeedback, HipFeedbackParams
from .incline_feedback import InclineFeedback, InclineFeedbackParams
from .incline_neuron import InclineNeuron, InclineNeuronParams
from .incline_sensor import InclineSensor
from .matsuoka import MatsuokaCpg, MatsuokaParams
from .noop_event import NoOpEvent
from .receptor_synapses import ReceptorParams, ReceptorSynapses
from .roll_sensor import RollSensor
from .speed_sensor import SpeedSensor, SpeedSensorParams
from .stance_feedback import StanceFeedback, StanceFeedbackParams

# The public surface: every LeafSystem and its parameters' class, for one's own diagram.
__all__ = [
    "ActuatorParams", "AntagonisticActuator", "ControllerParams", "CpgController",
    "DiffuserParams", "FootContactSensor", "GroundInclineParams", "GroundInclineSensor",
    "HeadingSensor", "HipFeedback", "HipFeedbackParams", "InclineFeedback",
    "InclineFeedbackParams", "InclineNeuron", "InclineNeuronParams", "InclineSensor",
    "MatsuokaCpg", "MatsuokaParams", "NeuromodulatorDiffuser", "NoOpEvent", "ReceptorParams",
    "ReceptorSynapses", "RollSensor", "SpeedSensor", "SpeedSensorParams", "StanceFeedback",
    "StanceFeedbackParams", "controller_params",
]
