"""From a genome to the parameters of each controller LeafSystem, and the controller's
parts in one ordered description (:data:`PARTS`)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from pydrake.systems.primitives import Adder, ConstantVectorSource, MatrixGain

from .actuator import ActuatorParams, AntagonisticActuator
from ..model.biped import JOINT_GROUPS
from .diffuser import NUM_NMS, DiffuserParams, NeuromodulatorDiffuser
from ..model.genome import Genome
from .ground_incline import GroundInclineSensor
from .hip_feedback import HipFeedback, HipFeedbackParams
from .incline_feedback import InclineFeedback, InclineFeedbackParams
from .incline_neuron import InclineNeuron, InclineNeuronParams
from .incline_sensor import InclineSensor
from .matsuoka import MatsuokaCpg, MatsuokaParams
from ..model.network import (CONNECTIVITY, HIP_L, HIP_R, NUM_NEURONS, ext, flex, per_neuron,
                             receptor_matrix,
                             weight_matrix)
from .receptor_synapses import ReceptorParams, ReceptorSynapses
from .heading_sensor import HeadingSensor
from .roll_sensor import RollSensor
from .speed_sensor import SpeedSensor, SpeedSensorParams
from .stance_feedback import StanceFeedback, StanceFeedbackParams

EFFORT_LIMITS = np.array([30.0, 40.0, 40.0, 40.0, 40.0, 20.0, 20.0])  # N m, as the URDF


def per_joint(genome: Genome, prefix: str, suffix: str = "") -> np.ndarray:
    """A per-joint-group gene (prefix "p" -> p_torso, p_hip, ...) in JOINTS order."""
    return np.array([getattr(genome, f"{prefix}_{group}{suffix}") for group in JOINT_GROUPS])


@dataclasses.dataclass(frozen=True)
class ControllerParams:
    cpg: MatsuokaParams
    hip_feedback: HipFeedbackParams
    diffuser: DiffuserParams
    synapses: ReceptorParams
    actuator: ActuatorParams
    incline_feedback: InclineFeedbackParams
    stiffness: np.ndarray  # N m/rad, (7,) passive joint stiffness, JOINTS order
    incline_neuron: InclineNeuronParams = InclineNeuronParams()
    stance_feedback: StanceFeedbackParams = StanceFeedbackParams()
    speed_sensor: SpeedSensorParams = SpeedSensorParams()


def controller_params(genome: Genome, *, knockout=(), connectivity=CONNECTIVITY,
                      cocontraction=None, hip_default_weights=None, posture_site=0
                      ) -> ControllerParams:
    """Parameters of every controller system; ``knockout`` lists NM numbers (1-4) removed;
    ``hip_default_weights`` (ext, flex), if given, replaces both hips' w_d (any real value:
    the weights the receptors could reach, beyond the gene's range); ``posture_site``: the
    posture reflex's oscillators, 0 the torso's, 1 the hips' (a robot whose torso joint
    turns about the forward axis: ``InclineFeedback``)."""
    for k in knockout:
        if k not in (1, 2, 3, 4):
            raise ValueError(f"knock-out takes NM numbers 1-4, got {k!r}")
    values = genome.to_dict()
    cpg = MatsuokaParams(tau_r=genome.tau_r, tau_a=genome.tau_a, b=genome.b, bias=genome.bias,
                         weights=weight_matrix(values, connectivity))
    default_weights = per_neuron(per_joint(genome, "wd", "_ext"), per_joint(genome, "wd", "_flex"))
    if hip_default_weights is not None:
        w_ext, w_flex = (float(w) for w in hip_default_weights)
        if not (math.isfinite(w_ext) and math.isfinite(w_flex)):
            raise ValueError(f"hip default weights must be finite, got {hip_default_weights}")
        default_weights[[ext(HIP_L), ext(HIP_R)]] = w_ext
        default_weights[[flex(HIP_L), flex(HIP_R)]] = w_flex
    return ControllerParams(
        cpg=cpg,
        hip_feedback=HipFeedbackParams(gain=genome.feedback_gain,
                                       frame=genome.hip_feedback_frame),
        diffuser=DiffuserParams(
            thresholds=(genome.theta_nm1, genome.theta_nm2, genome.theta_nm3, genome.theta_nm4),
            concentrations=(genome.c_nm1, genome.c_nm2, genome.c_nm3, genome.c_nm4),
            knockout=tuple(k in knockout for k in (1, 2, 3, 4))),
        synapses=ReceptorParams(default_weights=default_weights,
                                receptors=receptor_matrix(genome.receptor_site_34)),
        actuator=ActuatorParams(gains=per_joint(genome, "p"), effort_limits=EFFORT_LIMITS,
                                cocontraction=cocontraction),
        incline_feedback=InclineFeedbackParams(
            signal=genome.signal, w_e=genome.w_e, w_f=genome.w_f,
            posture_gain=genome.posture_gain, posture_site=posture_site,
            roll_hip_gain=genome.roll_hip if genome.roll_feedback else 0.0,
            roll_torso_gain=genome.roll_torso if genome.roll_feedback else 0.0,
            pitch_ankle_gain=genome.pitch_ankle if genome.pitch_feedback else 0.0,
            speed_lean_gain=genome.speed_lean if genome.pitch_feedback >= 2 else 0.0,
            speed_set=genome.speed_set if genome.pitch_feedback >= 2 else 0.0,
            heading_hip_gain=genome.heading_hip if genome.roll_feedback >= 3 else 0.0),
        stiffness=per_joint(genome, "k"),
        incline_neuron=InclineNeuronParams(tau=genome.tau_incline, offset=genome.incline_offset,
                                           source=genome.incline_source),
        stance_feedback=StanceFeedbackParams(
            gains=(genome.stance_hip, genome.stance_knee, genome.stance_ankle)
            if genome.stance_feedback >= 1 else (0.0, 0.0, 0.0),
            torso_gain=genome.stance_torso if genome.roll_feedback >= 2 else 0.0),
        speed_sensor=SpeedSensorParams(
            time_constant=genome.speed_tau if genome.pitch_feedback >= 2 else 0.0))


# ------------------------------------------------------------------------ the wiring
@dataclasses.dataclass(frozen=True)
class Part:
    """One part of the controller, as the one ordered description (:data:`PARTS`) has it.

    ``name``: its system's name in the diagram of parts; ``params``: its field of
    :class:`ControllerParams` (None: it has none); ``inputs``: (input port, source) pairs,
    a source being "plant.state", "plant.body_poses", "plant.contact_forces" (the robot's
    generalized contact forces) or "<part>.<output port>", or a tuple
    of such, the first whose part is in the diagram (an input with no source present, or
    a port the system does not declare, stays unconnected: e.g. the ground incline of a
    floating base), or :data:`FEEDBACK_TERMS` (u0, u1, ... the feedback parts' outputs:
    :func:`inputs_of`); ``logs``: (log name, its output port, the fused controller's port
    of the same signal); ``controllers``: the controller kinds it is in; ``needs``:
    "planar" (the ground incline sensor: the feet's pitch from the planar state) or
    "cocontraction"; ``feedback``: its ``feedback`` output (14, one value a neuron) is a
    term of the CPG's feedback, the terms summed in this order; ``kernel``: the compiled
    function that computes it in the fused update (``cpg_controller._controller_update``,
    which calls them in this order: a test holds the two to it); ``make``: (a
    :class:`PartContext`) -> its system.

    A part the fused controller does not compute (not in ``cpg_controller.COMPUTED``)
    runs as its own system in both diagrams, beside the fused controller in its diagram,
    with its feedback summed after the fused terms: so adding a part is its module and its
    entry here, and both controllers run it."""

    name: str
    make: object
    params: str | None = None
    inputs: tuple = ()
    logs: tuple = ()
    controllers: tuple = ("neuromodulated", "monolithic")
    needs: str = ""
    feedback: bool = False
    kernel: str = ""


FEEDBACK_TERMS = "the feedback parts"  # the inputs of a part that sums the feedback terms


@dataclasses.dataclass(frozen=True)
class PartContext:
    """What a part's ``make`` builds from: the parameters, the numerics and the plant."""

    params: ControllerParams
    control_period: float  # s
    cpg_substeps: int
    discrete: bool
    use_cocontraction: bool
    num_plant_states: int
    num_joints: int
    hip_position_indices: np.ndarray
    joint_position_indices: np.ndarray
    incline_body_index: int
    roll_body_index: int  # the body whose roll (and heading) the sway feedback reads (the
    #                       waist)
    speed_index: int  # where the plant state holds the waist's forward speed
    pitch_map: object  # the incline's planar pitch map, or None (read the body's pose)
    foot_maps: object  # the ground incline sensor's, or None
    thigh_pitch_maps: object  # the hip feedback's frames 1 and 2, or None
    initial_state: np.ndarray
    num_velocities: int  # of the robot's generalized contact forces
    leg_velocity_indices: np.ndarray  # (2, 3) the legs' hip, knee, ankle in those forces
    num_feedback: int  # the feedback terms the controller sums (its parts with feedback)


def _make_cpg(c):
    return MatsuokaCpg(params=c.params.cpg, period=c.control_period if c.discrete else None,
                       substeps=c.cpg_substeps, initial_state=c.initial_state)


def _make_hip_feedback(c):
    return HipFeedback(params=c.params.hip_feedback, num_plant_states=c.num_plant_states,
                       hip_position_indices=c.hip_position_indices,
                       thigh_pitch_maps=c.thigh_pitch_maps)


def _make_incline_sensor(c):
    return InclineSensor(body_index=c.incline_body_index, pitch_map=c.pitch_map)


def _make_roll_sensor(c):
    return RollSensor(body_index=c.roll_body_index)


def _make_heading_sensor(c):
    return HeadingSensor(body_index=c.roll_body_index)


def _make_speed_sensor(c):
    return SpeedSensor(num_plant_states=c.num_plant_states, speed_index=c.speed_index,
                       period=c.control_period, params=c.params.speed_sensor)


def _make_ground_incline(c):
    return GroundInclineSensor(foot_maps=c.foot_maps, period=c.control_period)


def _make_incline_neuron(c):
    return InclineNeuron(params=c.params.incline_neuron, period=c.control_period)


def _make_incline_feedback(c):
    return InclineFeedback(params=c.params.incline_feedback)


def _make_stance_feedback(c):
    return StanceFeedback(params=c.params.stance_feedback, num_velocities=c.num_velocities,
                          leg_velocity_indices=c.leg_velocity_indices)


def _make_feedback_sum(c):
    return Adder(c.num_feedback, NUM_NEURONS)


def _make_diffuser(c):
    return NeuromodulatorDiffuser(params=c.params.diffuser)


def _make_no_neuromodulators(c):
    return ConstantVectorSource(np.zeros(NUM_NMS))


def _make_synapses(c):
    return ReceptorSynapses(params=c.params.synapses)


def _make_joint_angles(c):
    select = np.zeros((c.num_joints, c.num_plant_states))
    select[np.arange(c.num_joints), c.joint_position_indices] = 1.0
    return MatrixGain(select)


def _make_actuator(c):
    return AntagonisticActuator(params=c.params.actuator,
                                use_cocontraction=c.use_cocontraction)


# The controller, part by part, in the order the fused update computes them: the one
# description the diagram of parts is wired from, genomes are written through and logs
# are named by (builder.add_cpg_controller). A part whose output depends on its state
# alone (the ground incline sensor's held reading) may come after the parts that read it.
PARTS = (
    Part("incline_sensor", _make_incline_sensor,
         inputs=(("plant_state", "plant.state"), ("body_poses", "plant.body_poses")),
         logs=(("incline", "incline", "incline"),)),
    Part("roll_sensor", _make_roll_sensor, inputs=(("body_poses", "plant.body_poses"),)),
    Part("heading_sensor", _make_heading_sensor,
         inputs=(("body_poses", "plant.body_poses"),)),
    Part("speed_sensor", _make_speed_sensor, params="speed_sensor",
         inputs=(("plant_state", "plant.state"),), kernel="_incline_reading"),
    Part("incline_neuron", _make_incline_neuron, params="incline_neuron",
         inputs=(("incline", "incline_sensor.incline"),
                 ("ground_incline", "ground_incline.ground_incline")),
         logs=(("incline_reading", "incline_reading", "incline_reading"),),
         kernel="_incline_reading"),
    Part("hip_feedback", _make_hip_feedback, params="hip_feedback",
         inputs=(("plant_state", "plant.state"),), feedback=True, kernel="_hip_feedback"),
    Part("incline_feedback", _make_incline_feedback, params="incline_feedback",
         inputs=(("incline", "incline_sensor.incline"),
                 ("incline_reading", "incline_neuron.incline_reading"),
                 ("roll", "roll_sensor.roll"),
                 ("forward_speed", "speed_sensor.forward_speed"),
                 ("heading", "heading_sensor.heading")),
         feedback=True, kernel="_incline_feedback"),
    Part("stance_feedback", _make_stance_feedback, params="stance_feedback",
         inputs=(("contact_forces", "plant.contact_forces"),), feedback=True,
         kernel="_stance_feedback"),
    Part("feedback_sum", _make_feedback_sum, inputs=FEEDBACK_TERMS),
    Part("diffuser", _make_diffuser, params="diffuser",
         inputs=(("incline_reading", "incline_neuron.incline_reading"),),
         logs=(("concentrations", "concentrations", "concentrations"),),
         controllers=("neuromodulated",), kernel="_diffused_concentrations"),
    Part("no_neuromodulators", _make_no_neuromodulators, controllers=("monolithic",)),
    Part("receptor_synapses", _make_synapses, params="synapses",
         inputs=(("concentrations", ("diffuser.concentrations", "no_neuromodulators.y0")),),
         logs=(("weights", "weights", "weights"),), kernel="_synapse_weights"),
    Part("cpg", _make_cpg, params="cpg",
         inputs=(("feedback", "feedback_sum.sum"),
                 ("external_weights", "receptor_synapses.weights")),
         logs=(("cpg_state", "state", "state"), ("neuron_outputs", "y", "y")),
         kernel="_rk4_advance"),
    Part("joint_angles", _make_joint_angles, inputs=(("u0", "plant.state"),),
         needs="cocontraction"),
    Part("actuator", _make_actuator, params="actuator",
         inputs=(("neuron_outputs", "cpg.y"), ("joint_angles", "joint_angles.y0")),
         logs=(("torques", "torques", "torques"),), kernel="_antagonistic_torques"),
    Part("ground_incline", _make_ground_incline,
         inputs=(("plant_state", "plant.state"),),
         logs=(("ground_incline", "ground_incline", "ground_incline"),), needs="planar",
         kernel="_ground_incline_update"),
)


def parts_of(controller: str, *, planar: bool, cocontraction: bool) -> tuple:
    """The parts of one controller kind, in :data:`PARTS` order."""
    have = {"": True, "planar": planar, "cocontraction": cocontraction}
    return tuple(p for p in PARTS if controller in p.controllers and have[p.needs])


def inputs_of(part: Part, parts: tuple) -> tuple:
    """``part``'s (input port, source) pairs among ``parts`` (a controller's): its own, or
    where it sums the feedback terms (:data:`FEEDBACK_TERMS`) u0, u1, ... from the
    feedback parts, in their order."""
    if part.inputs == FEEDBACK_TERMS:
        return tuple((f"u{i}", f"{p.name}.feedback")
                     for i, p in enumerate(p for p in parts if p.feedback))
    return part.inputs
