"""The sagittal-plane biped: the URDF in a MultibodyPlant, its base joint and joint springs.

Joint conventions (see ``models/biped.urdf``): every joint angle and torque is positive in
EXTENSION (torso back, thigh back, knee straightening, toes down) and all joints are 0 when
standing straight. The seven joints, actuators and oscillators share one order,
:data:`JOINTS`.

Base mobility:

* ``"planar"`` (default, the study's): a ``PlanarJoint`` between the world and the waist with
  forward position x (m), *minus* height (m; the joint's y axis points down, which keeps its
  rotation axis on the world's +y) and pitch (rad, positive leaning forward).
* ``"floating"``: a free 6-DoF body (quaternion floating base), for 3D studies.

Passive joint impedance (C++, no Python per step): each joint has a ``RevoluteSpring``
about 0 whose stiffness and the joint's viscous damping are context parameters, so a trial
can set them per genome without rebuilding the diagram.
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import FixedOffsetFrame, PlanarJoint, RevoluteSpring

from ..resources import urdf_path
from .terrain import Terrain

JOINTS = ("torso_joint", "left_hip", "right_hip", "left_knee", "right_knee",
          "left_ankle", "right_ankle")
JOINT_GROUPS = ("torso", "hip", "hip", "knee", "knee", "ankle", "ankle")
BODIES = ("waist", "torso", "left_thigh", "right_thigh", "left_shank", "right_shank",
          "left_foot", "right_foot")
FEET = ("left_foot", "right_foot")
BASE_MOBILITIES = ("planar", "floating")
SOLE_SPHERE_RADIUS_M = 0.01
UPRIGHT_WAIST_HEIGHT_M = 1.01  # m, waist centre above the sole when standing straight


def waist_height_ratio(x, z, terrain):
    """The waist's height above the ground under it, as a fraction of its upright height,
    from the waist's forward position x and height z (m; scalars or arrays alike)."""
    return (z - terrain.height(x)) / UPRIGHT_WAIST_HEIGHT_M

# PlanarJoint frame on the world: x forward, y down, z along the world's +y (pitch axis).
_X_WF = RigidTransform(RollPitchYaw(-np.pi / 2, 0.0, 0.0), [0.0, 0.0, 0.0])


# Sole contact geometry, the (x, y) of each sole sphere's centre in the foot's frame (m):
# "corners", the URDF's four, or "heel_toe", two on the sole's centre line (for the planar
# base the left and right corners are redundant: they lie on the same pitch axis).
SOLE_LAYOUTS = {
    "corners": ((-0.03, 0.07), (-0.03, -0.07), (0.07, 0.07), (0.07, -0.07)),
    "heel_toe": ((-0.03, 0.0), (0.07, 0.0)),
}
SOLE_Z_M = -0.04  # m, the sole spheres' centre height in the foot's frame

# The torso joint's axis in the waist's frame: "lateral" (the URDF's; the torso pitches in
# the sagittal plane, a top-heavy pendulum the CPG must balance) or "forward" (the torso
# rolls out of the sagittal plane, as the study's does, Fig 2's caption: in the plane the
# upper body is then rigid with the waist).
TORSO_AXES = {"lateral": "0 -1 0", "forward": "1 0 0"}


@dataclasses.dataclass(kw_only=True)
class PlantConfig:
    """The plant's numerics (typed config). The defaults are the chosen numerics (since
    2026-12-15, measured by ``nmcpg bench``); :data:`REFERENCE_PLANT` is the set-up every
    genome before then was evolved on. A genome file records the numerics it was evolved on
    (:meth:`numerics`), and is walked on them (``GenomeFile.plant_config``)."""

    time_step: float = 0.004  # s, discrete plant step, (0, 0.01]
    contact_approximation: str = "lagged"  # Drake's discrete contact approximation
    penetration_allowance: float = 0.002  # m, sets point-contact stiffness, (0, 0.05]
    sole_contacts: str = "heel_toe"  # one of SOLE_LAYOUTS
    torso_axis: str = "lateral"  # one of TORSO_AXES: the torso joint's axis
    base: str = "planar"  # one of BASE_MOBILITIES

    def numerics(self) -> dict:
        """The numerics a genome file records (the base mobility is the user's choice)."""
        return {key: getattr(self, field) for key, (field, _) in _NUMERICS_FIELDS.items()}

    @classmethod
    def from_numerics(cls, numerics: dict | None) -> "PlantConfig":
        """The plant a genome file's ``numerics`` record names; what it leaves out is the
        reference's (files written before a field was recorded were made on it)."""
        numerics = numerics or {}
        return cls(**{field: kind(numerics[key]) if key in numerics
                      else getattr(REFERENCE_PLANT, field)
                      for key, (field, kind) in _NUMERICS_FIELDS.items()})


# A genome file's numerics record: its key -> (PlantConfig field, type).
_NUMERICS_FIELDS = {"plant_time_step_s": ("time_step", float),
                    "contact_approximation": ("contact_approximation", str),
                    "penetration_allowance_m": ("penetration_allowance", float),
                    "sole_contacts": ("sole_contacts", str),
                    "torso_axis": ("torso_axis", str)}


# The numerics every genome until 2026-12-15 was evolved on (the bench times both).
REFERENCE_PLANT = PlantConfig(time_step=0.002, contact_approximation="lagged",
                              penetration_allowance=0.002, sole_contacts="corners")


@dataclasses.dataclass
class Biped:
    """Handles into a biped built in a DiagramBuilder."""

    plant: object
    scene_graph: object
    terrain: Terrain
    base: str
    joints: list
    actuators: list
    springs: list
    waist: object
    torso: object
    feet: list
    sole_points: np.ndarray  # (3, n) sole sphere centres in a foot's frame (n = 4 or 2)

    @property
    def joint_position_indices(self) -> np.ndarray:
        return np.array([j.position_start() for j in self.joints])

    @property
    def joint_velocity_indices(self) -> np.ndarray:
        nq = self.plant.num_positions()
        return nq + np.array([j.velocity_start() for j in self.joints])

    @property
    def shape_position_indices(self) -> np.ndarray:
        """Every position but the forward one (cyclic in a walk): height, attitude, joints."""
        forward = 0 if self.base == "planar" else 4
        return np.delete(np.arange(self.plant.num_positions()), forward)

    def base_xz(self, q: np.ndarray) -> tuple[float, float]:
        """Waist position (x forward, z up) from the plant positions q."""
        if self.base == "planar":
            return q[0], -q[1]
        return q[4], q[6]

    def set_joint_impedance(self, context, *, stiffness, damping) -> None:
        """Sets each joint's passive stiffness (N m/rad) and damping (N m s/rad), JOINTS order."""
        plant_context = self.plant.GetMyMutableContextFromRoot(context)
        for spring, joint, k, d in zip(self.springs, self.joints, stiffness, damping):
            spring.SetStiffness(plant_context, k)
            joint.SetDamping(plant_context, d)

    def sole_clearances(self, plant_context) -> list:
        """Each foot's (``feet`` order) lowest sole sphere above the ground under it (m;
        negative: in the ground), in the plant context's configuration."""
        plant = self.plant
        out = []
        for foot in self.feet:
            p = plant.CalcPointsPositions(plant_context, foot.body_frame(), self.sole_points,
                                          plant.world_frame())
            out.append(float(np.min(p[2] - SOLE_SPHERE_RADIUS_M - self.terrain.height(p[0]))))
        return out

    def set_pose(self, context, *, joint_angles, pitch=0.0, forward_velocity=0.0,
                 clearance=0.0005) -> None:
        """Places the robot at x = 0 with the given joint angles (rad, JOINTS order), base
        pitch (rad) and speed (m/s) along the ground under x = 0, the lowest sole sphere
        just above the ground.
        """
        plant = self.plant
        plant_context = plant.GetMyMutableContextFromRoot(context)
        q = np.zeros(plant.num_positions())
        v = np.zeros(plant.num_velocities())
        if self.base == "planar":
            q[2] = pitch
        else:
            q[:4] = RollPitchYaw(0.0, pitch, 0.0).ToQuaternion().wxyz()
        q[self.joint_position_indices] = joint_angles
        plant.SetPositions(plant_context, q)
        plant.SetVelocities(plant_context, v)
        lift = -min(self.sole_clearances(plant_context)) + clearance
        slope = float(self.terrain.slope_at(0.0))
        vx, vz = forward_velocity * np.cos(slope), forward_velocity * np.sin(slope)
        if self.base == "planar":
            q[1] = -lift
            v[0], v[1] = vx, -vz
        else:
            q[6] = lift
            v[3], v[5] = vx, vz
        plant.SetPositions(plant_context, q)
        plant.SetVelocities(plant_context, v)


_SOLE_RE = re.compile(r"\s*<collision name=\"sole_\d+\">.*?</collision>", re.S)


_TORSO_AXIS_RE = re.compile(
    r'(<joint name="torso_joint" type=(?:(?!</joint>).)*?<axis xyz=")[^"]*(")', re.S)


def _urdf_text(layout, torso_axis: str) -> str:
    """The URDF's text with each foot's sole spheres replaced by ``layout``'s and the torso
    joint's axis by ``TORSO_AXES[torso_axis]``."""
    text, count = re.subn(_TORSO_AXIS_RE, rf"\g<1>{TORSO_AXES[torso_axis]}\g<2>",
                          urdf_path().read_text())
    if count != 1:
        raise ValueError(f"{urdf_path()}: expected one torso joint axis, found {count}")
    spheres = "".join(
        f'\n    <collision name="sole_{i}">\n      <origin xyz="{x:g} {y:g} {SOLE_Z_M:g}"/>'
        f'\n      <geometry><sphere radius="{SOLE_SPHERE_RADIUS_M:g}"/></geometry>'
        f"\n    </collision>" for i, (x, y) in enumerate(layout))
    out, count = [], 0
    for part in re.split(r"(<link name=\"(?:left|right)_foot\">.*?</link>)", text, flags=re.S):
        if re.match(r"<link name=\"(left|right)_foot\">", part):
            stripped = _SOLE_RE.sub("", part)
            part = stripped.replace("</link>", spheres + "\n  </link>")
            count += 1
        out.append(part)
    if count != 2:
        raise ValueError(f"{urdf_path()}: expected two feet, found {count}")
    return "".join(out)


def add_biped(builder, *, terrain: Terrain, config: PlantConfig = PlantConfig()) -> Biped:
    """Adds the plant (biped + terrain) and its SceneGraph to ``builder``; finalizes it."""
    if config.base not in BASE_MOBILITIES:
        raise ValueError(f"unknown base mobility {config.base!r}; choose one of "
                         f"{', '.join(BASE_MOBILITIES)}")
    if not 0 < config.time_step <= 0.01:
        raise ValueError(f"plant time_step must be in (0, 0.01] s, got {config.time_step}")
    if config.sole_contacts not in SOLE_LAYOUTS:
        raise ValueError(f"unknown sole_contacts {config.sole_contacts!r}; choose one of "
                         f"{', '.join(SOLE_LAYOUTS)}")
    if config.torso_axis not in TORSO_AXES:
        raise ValueError(f"unknown torso_axis {config.torso_axis!r}; choose one of "
                         f"{', '.join(TORSO_AXES)}")
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=config.time_step,
                             discrete_contact_approximation=config.contact_approximation,
                             penetration_allowance=config.penetration_allowance),
        builder)
    layout = SOLE_LAYOUTS[config.sole_contacts]
    Parser(plant).AddModelsFromString(_urdf_text(layout, config.torso_axis), "urdf")
    terrain.add_to_plant(plant)
    waist = plant.GetBodyByName("waist")
    if config.base == "planar":
        # The joint's frames are the world's and the waist's, rotated by _X_WF so that the
        # joint's rotation axis is the world's +y (the sagittal pitch axis).
        frame_f = plant.AddFrame(FixedOffsetFrame("base_F", plant.world_frame(), _X_WF))
        frame_m = plant.AddFrame(FixedOffsetFrame("base_M", waist.body_frame(), _X_WF))
        plant.AddJoint(PlanarJoint("base", frame_f, frame_m, damping=[0.0, 0.0, 0.0]))
    joints = [plant.GetJointByName(name) for name in JOINTS]
    springs = [plant.AddForceElement(RevoluteSpring(joint, 0.0, 0.0)) for joint in joints]
    actuators = [plant.GetJointActuatorByName(f"{name}_motor") for name in JOINTS]
    plant.Finalize()
    sole = np.array([[x, y, SOLE_Z_M] for x, y in layout]).T
    return Biped(plant=plant, scene_graph=scene_graph, terrain=terrain, base=config.base,
                 joints=joints, actuators=actuators, springs=springs, waist=waist,
                 torso=plant.GetBodyByName("torso"),
                 feet=[plant.GetBodyByName(name) for name in FEET], sole_points=sole)
