"""Wires the controller LeafSystems and the MultibodyPlant biped into one Diagram.

Signal flow (neuromodulated controller)::

    plant.state ---> HipFeedback ------------------------------------+
    plant.state ---> InclineSensor -+--------------> InclineFeedback -+-> Adder -> cpg.feedback
    plant.state ---> GroundIncline -+-> InclineNeuron -+--^ (reading)
                                                       +-> NeuromodulatorDiffuser
                                        -> ReceptorSynapses -> cpg.external_weights
    cpg.y ---------> AntagonisticActuator -> plant.actuation

InclineFeedback carries the posture reflex (from the torso's pitch, to the torso's
oscillator, or to the hips' where the torso joint rolls) in both controllers and, in the
monolithic baseline, the fixed incline feedback to the hips (eqs 9-10) from the incline
neuron's reading, the one the neuromodulated controller's NMs are diffused from; the
baseline replaces the diffuser by a zero concentration source, so its synapses pass w_d
unchanged.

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

The parts, their order, parameters, connections and logged outputs are one ordered
description, ``systems.controller.PARTS``: the diagram of parts is wired from it, a genome
is written into its parts through it, and both diagrams name their logs by it. Adding a
part is its module and its entry there: a part the fused controller does not compute
runs as its own system in both diagrams (and moving its computation into the fused
update is its kernel there too, which a test holds to the description's order).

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
from pydrake.systems.primitives import LogVectorOutput, Multiplexer

from .model.biped import RobotConfig, add_biped
from .model.numerics import Numerics
from .systems.controller import (ControllerParams, PartContext, controller_params,
                                 inputs_of, parts_of)
from .systems.cpg_controller import COMPUTED, CpgController
from .systems.foot_contact import FootContactSensor
from .model.genome import CONTROLLERS, Genome
from .systems.ground_incline import foot_pitch_maps
from .systems.hip_feedback import check_frame
from .systems.incline_sensor import planar_pitch_map
from .systems.speed_sensor import forward_speed_index
from .model.network import (CONNECTIVITY, HIP_L, HIP_R, LEGS, NUM_NEURONS,
                            ROLLING_TORSO_CONNECTIVITY, ext, flex)
from .model.terrain import Terrain, TerrainConfig


@dataclasses.dataclass(kw_only=True)
class ControllerConfig:
    """How the controller is built (typed config); its numbers, the control period and
    the CPG's substeps, are in the trial's ``numerics.Numerics``."""

    discrete: bool = True  # fixed-step discrete CPG (fast) or continuous (Drake integrator)
    use_cocontraction: bool = False  # actuator co-contraction stiffness (per plant step)
    cocontraction: float = 0.0  # N m/rad, co-contraction stiffness gain, >= 0
    incline_body: str = "torso"  # body whose pitch the incline sensor reads
    log_period: float = 0.01  # s, logger sampling period; <= 0 disables logging
    fused: bool = False  # one CpgController system instead of one system per part


REPLAY_VIEWS = ("side", "behind")  # where a Meshcat replay is seen from (replay_view)

# Initial CPG state: the two legs' hip oscillators start in opposite phases.
INITIAL_CPG_STATE = np.zeros(2 * NUM_NEURONS)
INITIAL_CPG_STATE[[ext(HIP_L), flex(HIP_R)]] = 0.2


class CpgBipedDiagram:
    """A built diagram: the plant, every controller system by name, loggers. A convenience
    on the two functions that add to anyone's builder, ``model.biped.add_biped`` and
    :func:`add_cpg_controller`, with a push input, loggers and an optional Meshcat replay.
    ``robot`` (``biped.RobotConfig``) and ``numerics`` (plant and controller, one
    ``numerics.Numerics``) default to the chosen ones, a robot alone to the chosen numerics;
    numerics alone are refused (a genome's numerics go with its robot):
    :meth:`from_genome_file` takes a genome file's own.

    Attributes:
      diagram: the Drake Diagram.
      robot: the ``RobotConfig`` it was built with.
      numerics: the ``Numerics`` it was built with.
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
                 robot: RobotConfig | None = None, numerics: Numerics | None = None,
                 controller_config: ControllerConfig = ControllerConfig(),
                 genome: Genome = Genome(), meshcat=None):
        if robot is None and numerics is not None:  # a genome's numerics on another robot
            raise ValueError("numerics without a robot: pass the robot they go with "
                             "(robot=genome_file.robot, or from_genome_file)")
        robot, numerics = robot or RobotConfig(), numerics or Numerics()
        if isinstance(terrain, TerrainConfig):
            terrain = Terrain.from_config(terrain)
        cc = controller_config
        self.controller = controller
        self.terrain = terrain
        self.robot = robot
        self.numerics = numerics
        self.controller_config = cc
        builder = DiagramBuilder()
        self.biped = biped = add_biped(builder, terrain=terrain, robot=robot,
                                       plant_config=numerics.plant)
        plant = biped.plant
        self.controller_handles = handles = add_cpg_controller(
            builder, biped, controller=controller, genome=genome, controller_config=cc,
            numerics=numerics)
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
                         meshcat=None, robot: RobotConfig | None = None,
                         numerics: Numerics | None = None) -> "CpgBipedDiagram":
        """The diagram of a loaded genome file (``model.genome.GenomeFile``): its controller
        kind, its genome, the robot and the numerics it records (``GenomeFile.robot``,
        ``GenomeFile.numerics``), so that none of them is copied out of the file by hand
        (or silently left at today's defaults). ``robot``, ``numerics``: others, named by
        the caller (e.g. another base)."""
        return cls(controller=genome_file.controller, terrain=terrain,
                   robot=genome_file.robot if robot is None else robot,
                   numerics=genome_file.numerics if numerics is None else numerics,
                   controller_config=controller_config,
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
        it as one self-contained HTML page (:meth:`replay_view` gives it from behind)."""
        self.visualizer.StopRecording()
        self.visualizer.PublishRecording()
        return self.replay_view(context, "side")

    def replay_view(self, context, view: str) -> str:
        """The published replay as one HTML page seen from ``view`` (REPLAY_VIEWS): the
        side, framing the walk from its start to where the waist is in ``context``, or
        behind, 3 m back from the start along the walk, where a robot that sways out of
        the sagittal plane is seen rocking."""
        if view not in REPLAY_VIEWS:
            raise ValueError(f"unknown view {view!r}; choose one of {', '.join(REPLAY_VIEWS)}")
        plant = self.biped.plant
        x_end, _ = self.biped.base_xz(plant.GetPositions(plant.GetMyContextFromRoot(context)))
        lo, hi = min(0.0, float(x_end)), max(0.0, float(x_end))
        span = max(hi - lo, 2.0)
        ground = float(np.mean(self.terrain.height(np.array([lo, hi]))))
        target = np.array([(lo + hi) / 2, 0.0, ground + 0.6])
        if view == "side":  # 60-deg field of view: the span fits at about 0.9 of it away
            camera = target + [0.0, -0.9 * span - 1.0, 0.25 * span]
        else:
            camera = np.array([lo - 3.0, 0.0, float(self.terrain.height(lo)) + 1.2])
        self.meshcat.SetCameraPose(camera_in_world=camera, target_in_world=target)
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
      parts: the ``controller.PARTS`` entries this controller has (its kind, its plant),
        in their order: the systems of the diagram of parts, the logs of both.
    """

    def __init__(self, builder, biped, *, controller: str, genome: Genome,
                 controller_config: ControllerConfig, numerics: Numerics):
        if controller not in CONTROLLERS:
            raise ValueError(f"unknown controller {controller!r}; choose one of "
                             f"{', '.join(CONTROLLERS)}")
        numerics.validate()
        if biped.plant.time_step() != numerics.plant.multibody.time_step:
            raise ValueError(f"the numerics' plant step ({numerics.plant.multibody.time_step}"
                             f" s) is not the plant's ({biped.plant.time_step()} s): build "
                             "both from one Numerics")
        cc = controller_config
        self.controller = controller
        self.controller_config = cc
        self.numerics = numerics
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
        # Where the plant state holds the waist's forward speed (the speed sensor's).
        self._speed_index = forward_speed_index(plant, biped.waist)
        params = self.params_for(genome)
        if cc.fused:
            if not cc.discrete or cc.use_cocontraction:
                raise ValueError("the fused controller is discrete and has no co-contraction")
            self.log_sources = self._add_fused(builder, params)
        else:
            self.log_sources = self._add_parts(builder, params)
        self.torques_port = self.log_sources["torques"]

    def _part_context(self, params, parts) -> PartContext:
        cc, biped, numerics = self.controller_config, self.biped, self.numerics
        plant = biped.plant
        return PartContext(
            params=params, control_period=numerics.control_period,
            cpg_substeps=numerics.cpg_substeps, discrete=cc.discrete,
            use_cocontraction=cc.use_cocontraction,
            num_plant_states=plant.num_multibody_states(), num_joints=len(biped.joints),
            hip_position_indices=biped.joint_position_indices[[HIP_L, HIP_R]],
            joint_position_indices=biped.joint_position_indices,
            incline_body_index=int(plant.GetBodyByName(cc.incline_body).index()),
            roll_body_index=int(biped.waist.index()), speed_index=self._speed_index,
            pitch_map=self._pitch_map(), foot_maps=self._foot_maps,
            thigh_pitch_maps=self._thigh_maps, initial_state=INITIAL_CPG_STATE,
            num_velocities=plant.num_velocities(self._instance),
            leg_velocity_indices=self._leg_velocity_indices(),
            num_feedback=sum(part.feedback for part in parts))

    def _add_part_systems(self, builder, parts, context, computed=None) -> None:
        """Adds one system per part of ``parts`` to ``self.systems`` and connects every
        input port each declares as :data:`controller.PARTS` says: from the plant, another
        of these parts, or (``computed``: "<part>.<port>" -> output port) the fused
        controller's ports for the parts it computes. An input whose source is not in the
        diagram (e.g. the ground incline of a floating base) stays unconnected; a source
        the diagram has but cannot give (a port the fused controller does not output) is
        refused."""
        plant = self.biped.plant
        added = {part.name: builder.AddNamedSystem(part.name, part.make(context))
                 for part in parts}
        self.systems.update(added)
        ports = {"plant.state": plant.get_state_output_port(),
                 "plant.body_poses": plant.get_body_poses_output_port(),
                 "plant.contact_forces": self._contact_forces_port(), **(computed or {})}
        present = {part.name for part in self.parts}

        def source(names):
            for name in (names,) if isinstance(names, str) else names:
                if name in ports:
                    return ports[name]
                part, port = name.split(".")
                if part in added:
                    return added[part].GetOutputPort(port)
                if part in present:
                    raise ValueError(f"the fused controller does not output {name}: name "
                                     f"it in {part}'s logs in controller.PARTS")
            return None

        for part in parts:
            system = added[part.name]
            named = dict(inputs_of(part, self.parts))
            for i in range(system.num_input_ports()):
                port = system.get_input_port(i)
                if port.get_name() not in named:
                    raise ValueError(f"controller.PARTS gives {part.name}'s input "
                                     f"{port.get_name()!r} no source")
                origin = source(named[port.get_name()])
                if origin is not None:
                    builder.Connect(origin, port)

    def _add_parts(self, builder, params) -> dict:
        """One system per part of :data:`controller.PARTS` (this controller's), wired as
        it says; returns the ports to log by name. Every input port a part declares is
        connected, or named there with no source in this diagram (e.g. the ground
        incline of a floating base)."""
        self.parts = parts_of(self.controller, planar=self._foot_maps is not None,
                              cocontraction=self.controller_config.use_cocontraction)
        self.systems = {}
        self._add_part_systems(builder, self.parts, self._part_context(params, self.parts))
        logs = {name: self.systems[part.name].GetOutputPort(port)
                for part in self.parts for name, port, _ in part.logs}
        # The joint torques the description logs are the plant's actuation.
        builder.Connect(logs["torques"], self.biped.plant.get_actuation_input_port())
        self.cpg = self.systems["cpg"]
        return logs

    def _add_fused(self, builder, params) -> dict:
        """The controller as one CpgController, made from the same PartContext as the
        parts, and beside it, as their own systems, the parts it does not compute (their
        feedback into its ``extra_feedback``); returns the ports to log by name."""
        plant = self.biped.plant
        self.parts = parts_of(self.controller, planar=self._foot_maps is not None,
                              cocontraction=False)
        beside = tuple(part for part in self.parts if part.name not in COMPUTED)
        feedback = [part.name in COMPUTED for part in self.parts if part.feedback]
        if feedback != sorted(feedback, reverse=True):
            raise ValueError("a feedback part the fused controller does not compute comes "
                             "after the ones it does in controller.PARTS (its sum's order)")
        extra = [part for part in beside if part.feedback]
        c = self._part_context(params, self.parts)
        controller = builder.AddNamedSystem("controller", CpgController(
            params=params, neuromodulated=self.controller == "neuromodulated",
            period=c.control_period, substeps=c.cpg_substeps, initial_state=c.initial_state,
            num_plant_states=c.num_plant_states, hip_position_indices=c.hip_position_indices,
            incline_body_index=c.incline_body_index, roll_body_index=c.roll_body_index,
            num_velocities=c.num_velocities, leg_velocity_indices=c.leg_velocity_indices,
            pitch_map=c.pitch_map, foot_maps=c.foot_maps,
            thigh_pitch_maps=c.thigh_pitch_maps, num_extra_feedback=len(extra),
            speed_index=c.speed_index))
        builder.Connect(plant.get_state_output_port(), controller.get_plant_state_input_port())
        builder.Connect(self._contact_forces_port(), controller.get_contact_forces_input_port())
        if controller.get_body_poses_input_port() is not None:
            builder.Connect(plant.get_body_poses_output_port(),
                            controller.get_body_poses_input_port())
        builder.Connect(controller.get_torques_output_port(), plant.get_actuation_input_port())
        self.systems = dict(controller=controller)
        self.cpg = controller
        # The same signals as the parts' logs, by the same names, from its own ports.
        computed = {f"{part.name}.{port}": controller.GetOutputPort(fused_port)
                    for part in self.parts if part.name in COMPUTED
                    for _, port, fused_port in part.logs}
        self._add_part_systems(builder, beside, c, computed)
        if extra:
            terms = [self.systems[part.name].GetOutputPort("feedback") for part in extra]
            if len(terms) > 1:
                mux = builder.AddNamedSystem("extra_feedback",
                                             Multiplexer([NUM_NEURONS] * len(terms)))
                for i, term in enumerate(terms):
                    builder.Connect(term, mux.get_input_port(i))
                terms = [mux.get_output_port(0)]
            builder.Connect(terms[0], controller.get_extra_feedback_input_port())
        return {name: (computed[f"{part.name}.{port}"] if part.name in COMPUTED
                       else self.systems[part.name].GetOutputPort(port))
                for part in self.parts for name, port, _ in part.logs}

    @property
    def _instance(self):
        return self.biped.joints[0].model_instance()

    def _contact_forces_port(self):
        """The plant's generalized contact forces on the robot (its model instance)."""
        return self.biped.plant.get_generalized_contact_forces_output_port(self._instance)

    def _leg_velocity_indices(self) -> np.ndarray:
        """(2, 3): each leg's hip, knee and ankle joints in the robot's velocities (the
        generalized contact forces' order), left then right."""
        plant = self.biped.plant
        own = list(plant.GetVelocitiesFromArray(
            self._instance, np.arange(plant.num_velocities(), dtype=float)).astype(int))
        return np.array([[own.index(self.biped.joints[j].velocity_start()) for j in leg]
                         for leg in LEGS])

    def _pitch_map(self):
        """The incline read from the plant state where the base allows (planar), else None
        (the incline sensor then reads the body's pose)."""
        plant = self.biped.plant
        return planar_pitch_map(plant, plant.GetBodyByName(self.controller_config.incline_body))

    def params_for(self, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> ControllerParams:
        """The controller systems' parameters for ``genome``."""
        cc = self.controller_config
        cocontraction = (np.full(7, cc.cocontraction) if cc.use_cocontraction else None)
        rolls = self.biped.torso_axis == "forward"
        return controller_params(genome, knockout=knockout, cocontraction=cocontraction,
                                 hip_default_weights=hip_default_weights,
                                 posture_site=int(rolls), connectivity=(
                                     ROLLING_TORSO_CONNECTIVITY if rolls else CONNECTIVITY))

    def set_genome(self, context, genome: Genome, *, knockout=(), hip_default_weights=None
                   ) -> None:
        """Writes a genome's parameters into every system's context (``knockout`` and
        ``hip_default_weights`` as in ``controller.controller_params``)."""
        params = self.params_for(genome, knockout=knockout,
                                 hip_default_weights=hip_default_weights)
        if params.incline_neuron.source == 1 and self._foot_maps is None:
            raise ValueError("incline_source 1 (the ground incline) needs the planar base")
        check_frame(params.hip_feedback.frame, self._thigh_maps)
        if self.controller_config.fused:
            controller = self.systems["controller"]
            controller.set_params(controller.GetMyMutableContextFromRoot(context), params)
        for part in self.parts:  # each part's own, as controller.PARTS names them
            system = self.systems.get(part.name)
            if part.params is not None and system is not None:
                system.set_params(system.GetMyMutableContextFromRoot(context),
                                  getattr(params, part.params))
        self.biped.set_joint_impedance(context, stiffness=params.stiffness,
                                       damping=[j.default_damping() for j in self.biped.joints])


def add_cpg_controller(builder, biped, *, controller: str = "neuromodulated",
                       genome: Genome = Genome(),
                       controller_config: ControllerConfig = ControllerConfig(),
                       numerics: Numerics = Numerics()) -> CpgControllerHandles:
    """Adds the CPG controller to the caller's ``builder``, wired to ``biped`` (the handles
    ``model.biped.add_biped`` returned on that builder): the plant's state in, the joint
    torques out to the plant's actuation. Returns the handles (Drake's convention, as
    ``AddMultibodyPlant``): the systems, the ports to log, ``set_genome``. ``genome`` sets
    the parameters' defaults; a trial writes its own with ``set_genome``. ``numerics``'
    control period and CPG substeps are the controller's (its plant part is what
    ``add_biped`` took: pass the same record to both)."""
    return CpgControllerHandles(builder, biped, controller=controller, genome=genome,
                                controller_config=controller_config, numerics=numerics)
