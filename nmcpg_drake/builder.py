"""Wires the controller LeafSystems and the MultibodyPlant biped into one Diagram.

Signal flow (neuromodulated controller)::

    plant.state ---> HipFeedback ------------------------------------+
    plant.state ---> InclineSensor -+--------------> InclineFeedback -+-> Adder -> cpg.feedback
    plant.state ---> GroundIncline -+-> InclineNeuron -+--^ (reading)
                                                       +-> NeuromodulatorDiffuser
                                        -> ReceptorSynapses -> cpg.external_weights
    cpg.y ---------> AntagonisticActuator -> plant.actuation

InclineFeedback carries the torso posture reflex (from the torso's pitch) in both
controllers and, in the monolithic baseline, the fixed incline feedback to the hips (eqs
9-10) from the incline neuron's reading, the one the neuromodulated controller's NMs are
diffused from; the baseline replaces the diffuser by a zero concentration source, so its
synapses pass w_d unchanged.

The CPG is discrete by default (the fast path): it samples its inputs once per control
period; the actuator's torques depend on the CPG state alone, so they are held between
control updates (zero-order hold) and no Python runs at the plant steps in between.
The plant's applied-spatial-force input is exported as the diagram's ``push`` input, so a
trial applies a push by fixing that input, without any Python in the loop.

The incline sensor reads the torso's pitch from the plant state (the sum of the joint angles
from the world to the torso, exact for the planar base); with the floating base it reads
the torso's pose (``plant.body_poses``) instead. With the planar base a ground incline
sensor (``ground_incline``: the pitch of a still foot) feeds the incline neuron too, which
reads it where the genome's ``incline_source`` is 1.

With ``ControllerConfig(fused=True)`` the controller is one system instead
(``cpg_controller.CpgController``: the same compiled functions on the same samples,
bit-identical trajectories, much cheaper per plant step, see ``nmcpg bench``); evolution,
the benchmark and the limit-cycle analysis run on it. The diagram of parts is the default: it is the one to read,
draw and probe system by system.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import (Adder, ConstantVectorSource, LogVectorOutput,
                                        MatrixGain)

from .systems.actuator import AntagonisticActuator
from .model.biped import PlantConfig, add_biped
from .systems.controller import ControllerParams, controller_params
from .systems.cpg_controller import CpgController
from .systems.diffuser import NUM_NMS, NeuromodulatorDiffuser
from .systems.foot_contact import FootContactSensor
from .model.genome import CONTROLLERS, Genome
from .systems.ground_incline import GroundInclineSensor, foot_pitch_maps
from .systems.hip_feedback import HipFeedback
from .systems.incline_feedback import InclineFeedback
from .systems.incline_neuron import InclineNeuron
from .systems.incline_sensor import InclineSensor, planar_pitch_map
from .systems.matsuoka import MatsuokaCpg
from .model.network import HIP_L, HIP_R, NUM_NEURONS, ext, flex
from .systems.receptor_synapses import ReceptorSynapses
from .model.terrain import Terrain, TerrainConfig


@dataclasses.dataclass(kw_only=True)
class ControllerConfig:
    """The controller's numerics (typed config)."""

    discrete: bool = True  # fixed-step discrete CPG (fast) or continuous (Drake integrator)
    control_period: float = 0.008  # s, CPG / sensor sampling period (discrete), (0, 0.02]
    cpg_substeps: int = 4  # RK4 steps per control period (discrete), >= 1
    use_cocontraction: bool = False  # actuator co-contraction stiffness (per plant step)
    cocontraction: float = 0.0  # N m/rad, co-contraction stiffness gain, >= 0
    incline_body: str = "torso"  # body whose pitch the incline sensor reads
    log_period: float = 0.01  # s, logger sampling period; <= 0 disables logging
    fused: bool = False  # one CpgController system instead of one system per part


# Initial CPG state: the two legs' hip oscillators start in opposite phases.
INITIAL_CPG_STATE = np.zeros(2 * NUM_NEURONS)
INITIAL_CPG_STATE[[ext(HIP_L), flex(HIP_R)]] = 0.2


class CpgBipedDiagram:
    """A built diagram: the plant, every controller system by name, loggers. A convenience
    on the two functions that add to anyone's builder, ``model.biped.add_biped`` and
    :func:`add_cpg_controller`, with a push input, loggers and an optional Meshcat replay.

    Attributes:
      diagram: the Drake Diagram.
      controller_handles: what :func:`add_cpg_controller` returned.
      biped: handles into the plant (``biped.Biped``).
      systems: dict name -> LeafSystem of the controller (names as in the diagram).
      cpg: the system holding the CPG state (``systems["cpg"]``, or the fused
        ``systems["controller"]``): ``get_state`` / ``set_state`` / ``num_neurons``.
      loggers: dict name -> VectorLogSink (empty when logging is off).
      push_port: the diagram input port for external spatial forces.
    """

    def __init__(self, *, controller: str = "neuromodulated",
                 terrain: Terrain | TerrainConfig = TerrainConfig(),
                 plant_config: PlantConfig = PlantConfig(),
                 controller_config: ControllerConfig = ControllerConfig(),
                 genome: Genome = Genome(), meshcat=None):
        if isinstance(terrain, TerrainConfig):
            terrain = Terrain.from_config(terrain)
        cc = controller_config
        self.controller = controller
        self.terrain = terrain
        self.plant_config = plant_config
        self.controller_config = cc
        builder = DiagramBuilder()
        self.biped = biped = add_biped(builder, terrain=terrain, config=plant_config)
        plant = biped.plant
        self.controller_handles = handles = add_cpg_controller(
            builder, biped, controller=controller, genome=genome, controller_config=cc)
        self.systems = dict(handles.systems)  # the controller's, and the diagram's own
        self.cpg = handles.cpg
        sources = handles.log_sources
        self.push_port_index = builder.ExportInput(
            plant.get_applied_spatial_force_input_port(), "push")
        self.loggers = {}
        if cc.log_period > 0:
            feet = builder.AddNamedSystem("foot_contact", FootContactSensor(
                foot_body_indices=[int(foot.index()) for foot in biped.feet]))
            self.systems["foot_contact"] = feet
            builder.Connect(plant.get_contact_results_output_port(),
                            feet.get_contact_results_input_port())
            sources = dict(plant_state=plant.get_state_output_port(), **sources,
                           foot_forces=feet.get_forces_output_port())
            for name, port in sources.items():
                logger = LogVectorOutput(port, builder, cc.log_period)
                logger.set_name(f"log_{name}")
                self.loggers[name] = logger
        self.meshcat = meshcat
        self.visualizer = None
        if meshcat is not None:
            from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams
            self.visualizer = MeshcatVisualizer.AddToBuilder(
                builder, biped.scene_graph, meshcat, MeshcatVisualizerParams(publish_period=1 / 32))
        self.diagram = builder.Build()
        self.diagram.set_name("nmcpg_biped")

    @classmethod
    def from_genome_file(cls, genome_file, *, terrain: Terrain | TerrainConfig = TerrainConfig(),
                         controller_config: ControllerConfig = ControllerConfig(),
                         meshcat=None) -> "CpgBipedDiagram":
        """The diagram of a loaded genome file (``model.genome.GenomeFile``): its controller
        kind, its genome, the plant numerics it records and its control period and CPG
        substeps (``GenomeFile.control_numerics``, over ``controller_config``'s), so that
        none of them is copied out of the file by hand (or silently left at today's
        defaults)."""
        return cls(controller=genome_file.controller, terrain=terrain,
                   plant_config=genome_file.plant_config,
                   controller_config=dataclasses.replace(controller_config,
                                                         **genome_file.control_numerics),
                   genome=genome_file.genome, meshcat=meshcat)

    @property
    def push_port(self):
        return self.diagram.get_input_port(self.push_port_index)

    def start_replay(self) -> None:
        """Starts recording a Meshcat replay (a diagram built with ``meshcat``)."""
        self.visualizer.StartRecording(False)

    def finish_replay(self, context) -> str:
        """Stops the recording, publishes it with the camera framing the whole walk (from
        the start to where the waist is in ``context``, seen from the side), and returns
        it as one self-contained HTML page."""
        self.visualizer.StopRecording()
        self.visualizer.PublishRecording()
        plant = self.biped.plant
        x_end, _ = self.biped.base_xz(plant.GetPositions(plant.GetMyContextFromRoot(context)))
        lo, hi = min(0.0, float(x_end)), max(0.0, float(x_end))
        span = max(hi - lo, 2.0)
        ground = float(np.mean(self.terrain.height(np.array([lo, hi]))))
        target = np.array([(lo + hi) / 2, 0.0, ground + 0.6])
        # 60-deg field of view: the span fits at about 0.9 of its length away.
        self.meshcat.SetCameraPose(camera_in_world=target + [0.0, -0.9 * span - 1.0,
                                                             0.25 * span],
                                   target_in_world=target)
        return self.meshcat.StaticHtml()

    def params_for(self, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> ControllerParams:
        return self.controller_handles.params_for(genome, knockout=knockout,
                                                  hip_default_weights=hip_default_weights)

    def set_genome(self, context, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> None:
        """Writes a genome's parameters into every system's context (``knockout`` and
        ``hip_default_weights`` as in ``controller.controller_params``)."""
        self.controller_handles.set_genome(context, genome, knockout=knockout,
                                           hip_default_weights=hip_default_weights)


class CpgControllerHandles:
    """The controller :func:`add_cpg_controller` added to a builder: its systems and the
    ports and calls a user needs.

    Attributes:
      systems: dict name -> LeafSystem of the controller (names as in the diagram).
      cpg: the system holding the CPG state (``systems["cpg"]``, or the fused
        ``systems["controller"]``): ``get_state`` / ``set_state`` / ``num_neurons``.
      log_sources: dict name -> output port worth logging (cpg_state, neuron_outputs,
        weights, incline, torques, incline_reading, and concentrations and ground_incline
        where the controller has them).
      torques_port: the output port of the joint torques (connected to the plant's
        actuation input).
    """

    def __init__(self, builder, biped, *, controller: str, genome: Genome,
                 controller_config: ControllerConfig):
        if controller not in CONTROLLERS:
            raise ValueError(f"unknown controller {controller!r}; choose one of "
                             f"{', '.join(CONTROLLERS)}")
        cc = controller_config
        if cc.discrete and not 0 < cc.control_period <= 0.02:
            raise ValueError(f"control_period must be in (0, 0.02] s, got {cc.control_period}")
        self.controller = controller
        self.controller_config = cc
        self.biped = biped
        plant = biped.plant
        # The feet's pitch maps of the ground incline sensor (planar base), else None (no
        # ground incline: a genome with incline_source 1 is then refused).
        self._foot_maps = (foot_pitch_maps(plant, biped.feet) if biped.base == "planar"
                           else None)
        # The thighs' pitch maps (planar base), for the hip feedback's frame 1.
        self._thigh_maps = (np.array([planar_pitch_map(plant, plant.GetBodyByName(name))
                                      for name in ("left_thigh", "right_thigh")])
                            if biped.base == "planar" else None)
        params = self.params_for(genome)
        if cc.fused:
            if not cc.discrete or cc.use_cocontraction:
                raise ValueError("the fused controller is discrete and has no co-contraction")
            self.log_sources = self._add_fused(builder, params)
        else:
            self.log_sources = self._add_parts(builder, params)
        self.torques_port = self.log_sources["torques"]

    def _add_parts(self, builder, params) -> dict:
        """One LeafSystem per part; returns the ports to log by name."""
        cc, biped = self.controller_config, self.biped
        plant = biped.plant
        add = builder.AddNamedSystem
        cpg = add("cpg", MatsuokaCpg(
            params=params.cpg, period=cc.control_period if cc.discrete else None,
            substeps=cc.cpg_substeps, initial_state=INITIAL_CPG_STATE))
        hip_feedback = add("hip_feedback", HipFeedback(
            params=params.hip_feedback,
            num_plant_states=plant.num_multibody_states(),
            hip_position_indices=biped.joint_position_indices[[HIP_L, HIP_R]],
            thigh_pitch_maps=self._thigh_maps))
        incline = add("incline_sensor", InclineSensor(
            body_index=int(plant.GetBodyByName(cc.incline_body).index()),
            pitch_map=self._pitch_map()))
        synapses = add("receptor_synapses", ReceptorSynapses(params=params.synapses))
        actuator = add("actuator", AntagonisticActuator(
            params=params.actuator, use_cocontraction=cc.use_cocontraction))
        self.systems = dict(cpg=cpg, hip_feedback=hip_feedback, incline_sensor=incline,
                            receptor_synapses=synapses, actuator=actuator)
        connect = builder.Connect
        connect(plant.get_state_output_port(), hip_feedback.get_plant_state_input_port())
        if incline.get_body_poses_input_port() is not None:
            connect(plant.get_body_poses_output_port(), incline.get_body_poses_input_port())
        else:
            connect(plant.get_state_output_port(), incline.get_plant_state_input_port())
        connect(synapses.get_weights_output_port(), cpg.get_external_weights_input_port())
        incline_feedback = add("incline_feedback", InclineFeedback(
            params=params.incline_feedback))
        self.systems["incline_feedback"] = incline_feedback
        feedback_sum = add("feedback_sum", Adder(2, NUM_NEURONS))
        connect(incline.get_incline_output_port(), incline_feedback.get_incline_input_port())
        connect(hip_feedback.get_feedback_output_port(), feedback_sum.get_input_port(0))
        connect(incline_feedback.get_feedback_output_port(), feedback_sum.get_input_port(1))
        connect(feedback_sum.get_output_port(), cpg.get_feedback_input_port())
        # The incline sensory neuron, in both controllers: the NMs are diffused from its
        # reading, and the baseline's fixed hip feedback is fed with it.
        neuron = add("incline_neuron", InclineNeuron(params=params.incline_neuron,
                                                     period=cc.control_period))
        self.systems["incline_neuron"] = neuron
        connect(incline.get_incline_output_port(), neuron.get_incline_input_port())
        if self._foot_maps is not None:
            ground = add("ground_incline", GroundInclineSensor(
                foot_maps=self._foot_maps, period=cc.control_period))
            self.systems["ground_incline"] = ground
            connect(plant.get_state_output_port(), ground.get_plant_state_input_port())
            connect(ground.get_ground_incline_output_port(),
                    neuron.get_ground_incline_input_port())
        connect(neuron.get_reading_output_port(), incline_feedback.get_reading_input_port())
        if self.controller == "neuromodulated":
            diffuser = add("diffuser", NeuromodulatorDiffuser(params=params.diffuser))
            self.systems["diffuser"] = diffuser
            connect(neuron.get_reading_output_port(), diffuser.get_incline_input_port())
            connect(diffuser.get_concentrations_output_port(),
                    synapses.get_concentrations_input_port())
        else:
            no_nm = add("no_neuromodulators", ConstantVectorSource(np.zeros(NUM_NMS)))
            connect(no_nm.get_output_port(), synapses.get_concentrations_input_port())
        connect(cpg.get_y_output_port(), actuator.get_neuron_outputs_input_port())
        if cc.use_cocontraction:
            select = np.zeros((len(biped.joints), plant.num_multibody_states()))
            select[np.arange(len(biped.joints)), biped.joint_position_indices] = 1.0
            angles = add("joint_angles", MatrixGain(select))
            connect(plant.get_state_output_port(), angles.get_input_port())
            connect(angles.get_output_port(), actuator.get_joint_angles_input_port())
        connect(actuator.get_torques_output_port(), plant.get_actuation_input_port())
        self.cpg = cpg
        neuromodulated = self.controller == "neuromodulated"
        ground = self.systems.get("ground_incline")
        return self._log_sources(
            cpg, weights=synapses, incline=incline, torques=actuator,
            concentrations=diffuser if neuromodulated else None,
            reading=neuron.get_reading_output_port(),
            ground=None if ground is None else ground.get_ground_incline_output_port())

    def _add_fused(self, builder, params) -> dict:
        """The controller as one CpgController; returns the ports to log by name."""
        cc, biped = self.controller_config, self.biped
        plant = biped.plant
        controller = builder.AddNamedSystem("controller", CpgController(
            params=params, neuromodulated=self.controller == "neuromodulated",
            period=cc.control_period, substeps=cc.cpg_substeps,
            initial_state=INITIAL_CPG_STATE, num_plant_states=plant.num_multibody_states(),
            hip_position_indices=biped.joint_position_indices[[HIP_L, HIP_R]],
            incline_body_index=int(plant.GetBodyByName(cc.incline_body).index()),
            pitch_map=self._pitch_map(), foot_maps=self._foot_maps,
            thigh_pitch_maps=self._thigh_maps))
        builder.Connect(plant.get_state_output_port(), controller.get_plant_state_input_port())
        if controller.get_body_poses_input_port() is not None:
            builder.Connect(plant.get_body_poses_output_port(),
                            controller.get_body_poses_input_port())
        builder.Connect(controller.get_torques_output_port(), plant.get_actuation_input_port())
        self.systems = dict(controller=controller)
        self.cpg = controller
        neuromodulated = self.controller == "neuromodulated"
        return self._log_sources(
            controller, weights=controller, incline=controller, torques=controller,
            concentrations=controller if neuromodulated else None,
            reading=controller.get_incline_reading_output_port(),
            ground=(controller.get_ground_incline_output_port()
                    if self._foot_maps is not None else None))

    def _pitch_map(self):
        """The incline read from the plant state where the base allows (planar), else None
        (the incline sensor then reads the body's pose)."""
        plant = self.biped.plant
        return planar_pitch_map(plant, plant.GetBodyByName(self.controller_config.incline_body))

    @staticmethod
    def _log_sources(cpg, *, weights, incline, torques, concentrations, reading,
                     ground) -> dict:
        """The controller's ports to log by name, from the systems that own them."""
        sources = dict(cpg_state=cpg.get_state_output_port(),
                       neuron_outputs=cpg.get_y_output_port(),
                       weights=weights.get_weights_output_port(),
                       incline=incline.get_incline_output_port(),
                       torques=torques.get_torques_output_port())
        sources["incline_reading"] = reading  # the incline neuron's: what the NMs or the
        #                                       baseline's hip feedback read
        if concentrations is not None:
            sources["concentrations"] = concentrations.get_concentrations_output_port()
        if ground is not None:
            sources["ground_incline"] = ground  # the ground incline sensor's reading
        return sources

    def params_for(self, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> ControllerParams:
        """The controller systems' parameters for ``genome``."""
        cc = self.controller_config
        cocontraction = (np.full(7, cc.cocontraction) if cc.use_cocontraction else None)
        return controller_params(genome, knockout=knockout, cocontraction=cocontraction,
                                 hip_default_weights=hip_default_weights)

    def set_genome(self, context, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> None:
        """Writes a genome's parameters into every system's context (``knockout`` and
        ``hip_default_weights`` as in ``controller.controller_params``)."""
        params = self.params_for(genome, knockout=knockout,
                                 hip_default_weights=hip_default_weights)
        if params.incline_neuron.source == 1 and self._foot_maps is None:
            raise ValueError("incline_source 1 (the ground incline) needs the planar base")
        if params.hip_feedback.frame == 1 and self._thigh_maps is None:
            raise ValueError("hip_feedback_frame 1 (the thigh to the vertical) needs the "
                             "planar base")
        if self.controller_config.fused:
            controller = self.systems["controller"]
            controller.set_params(controller.GetMyMutableContextFromRoot(context), params)
        for name, value in (("cpg", params.cpg), ("hip_feedback", params.hip_feedback),
                            ("receptor_synapses", params.synapses),
                            ("actuator", params.actuator), ("diffuser", params.diffuser),
                            ("incline_feedback", params.incline_feedback),
                            ("incline_neuron", params.incline_neuron)):
            system = self.systems.get(name)
            if system is not None:
                system.set_params(system.GetMyMutableContextFromRoot(context), value)
        self.biped.set_joint_impedance(context, stiffness=params.stiffness,
                                       damping=[j.default_damping() for j in self.biped.joints])


def add_cpg_controller(builder, biped, *, controller: str = "neuromodulated",
                       genome: Genome = Genome(),
                       controller_config: ControllerConfig = ControllerConfig()
                       ) -> CpgControllerHandles:
    """Adds the CPG controller to the caller's ``builder``, wired to ``biped`` (the handles
    ``model.biped.add_biped`` returned on that builder): the plant's state in, the joint
    torques out to the plant's actuation. Returns the handles (Drake's convention, as
    ``AddMultibodyPlant``): the systems, the ports to log, ``set_genome``. ``genome`` sets
    the parameters' defaults; a trial writes its own with ``set_genome``."""
    return CpgControllerHandles(builder, biped, controller=controller, genome=genome,
                                controller_config=controller_config)
