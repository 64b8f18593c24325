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


import dataclasses
import re

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import AddMultibodyPlant, ExternallyAppliedSpatialForce
from pydrake.multibody.tree import FixedOffsetFrame, PlanarJoint, RevoluteSpring

from ..resources import urdf_path
from .numerics import PlantConfig, contact_properties, sole_material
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


def horizontal_push(body_index, force: float) -> list:
    """The value of the plant's applied-spatial-force input for a horizontal push of
    ``force`` N (+ forward, along the world's x) at the origin of body ``body_index``; no
    force at all (an empty list) for 0."""
    if force == 0.0:
        return []
    push = ExternallyAppliedSpatialForce()
    push.body_index = body_index
    push.p_BoBq_B = np.zeros(3)
    push.F_Bq_W = SpatialForce(np.zeros(3), np.array([force, 0.0, 0.0]))
    return [push]

# PlanarJoint frame on the world: x forward, y down, z along the world's +y (pitch axis).
_X_WF = RigidTransform(RollPitchYaw(-np.pi / 2, 0.0, 0.0), [0.0, 0.0, 0.0])


# Sole contact geometry, the (x, y) of each sole sphere's centre in the foot's frame (m):
# "corners", the URDF's four, or "heel_toe", two on the sole's centre line (for the planar
# base the left and right corners are redundant: they lie on the same pitch axis), both on
# the URDF's 0.10-m-long foot. "long_quarter": heel and toe of the study's foot table read
# as 0.36 m long and 0.10 m wide, the foot modelled whole (FOOT_BOXES: its box, a 1-kg
# uniform box's inertia, drawn as it collides), with the ankle a quarter of the length from
# the heel (as in humans); "long_quarter_corners", the same foot's four corners (the spheres
# 0.01 m inside its 0.10-m width), for the floating base, where two spheres on a centre line
# would roll the robot over: its feet, under hips 0.18 m apart, lie at y 0.04..0.14 and
# -0.14..-0.04, 0.08 m apart, too far for the torso's roll to carry the weight over one
# (support.one_foot_reach); "long_quarter_broad_corners", the same long foot at the URDF
# foot's 0.16-m width, the feet 0.02 m apart (y 0.01..0.17), the inner spheres 0.02 m off
# the midline, as the URDF's feet have them. "wide_corners", the corners of
# a 0.36-m-wide foot (the table read literally: d x w with 0.36 the width), the URDF foot's
# length, mass and inertia. Two such feet overlap under the midline by 0.18 m, so in single
# support the centre of mass lies over the stance foot with no sway (on the URDF's feet the
# inner spheres are 0.02 m off the midline). Only the sole spheres collide, and those of the
# two feet stay 0.16 m apart sideways, so in the model the feet pass through each other; a
# real robot with such feet would have to lift the swing foot over the stance foot. Drawn as
# wide.
SOLE_LAYOUTS = {
    "corners": ((-0.03, 0.07), (-0.03, -0.07), (0.07, 0.07), (0.07, -0.07)),
    "heel_toe": ((-0.03, 0.0), (0.07, 0.0)),
    "long_quarter": ((-0.09, 0.0), (0.27, 0.0)),
    "long_quarter_corners": ((-0.09, 0.04), (-0.09, -0.04), (0.27, 0.04), (0.27, -0.04)),
    "long_quarter_broad_corners": ((-0.09, 0.07), (-0.09, -0.07), (0.27, 0.07),
                                   (0.27, -0.07)),
    "wide_corners": ((-0.03, 0.17), (-0.03, -0.17), (0.07, 0.17), (0.07, -0.17)),
}
SOLE_Z_M = -0.04  # m, the sole spheres' centre height in the foot's frame
FOOT_THICKNESS_M = 0.04  # m, the foot's box, from the spheres' bottom up
FOOT_MASS_KG = 1.0  # kg, each foot (the study's table)
# The layouts whose foot is modelled whole: the foot's box (its centre's x in the foot's
# frame, its length and width; m) spans the sole spheres' centres, and the foot's inertia
# is that box's at FOOT_MASS_KG (the other layouts keep the URDF foot's).
FOOT_BOXES = {"long_quarter": (0.09, 0.36, 0.10),
              "long_quarter_corners": (0.09, 0.36, 0.10),
              "long_quarter_broad_corners": (0.09, 0.36, 0.16)}
# Layouts retired, with the commit whose code still walks them.
RETIRED_LAYOUTS = {"long_centre": "aa3df56"}  # the long foot with the ankle at its centre

# The torso joint's axis in the waist's frame: "lateral" (the URDF's; the torso pitches in
# the sagittal plane, a top-heavy pendulum the CPG must balance) or "forward" (the torso
# rolls out of the sagittal plane, as the study's does, Fig 2's caption: in the plane the
# upper body is then rigid with the waist).
TORSO_AXES = {"lateral": "0 -1 0", "forward": "1 0 0"}


@dataclasses.dataclass(kw_only=True)
class RobotConfig:
    """The robot a trial walks (typed config): its feet, its torso joint's axis and its
    base, apart from the numerics it is simulated on (``numerics.Numerics``). The defaults
    are the chosen robot; :data:`REFERENCE_ROBOT` is the one older genomes walked. A genome
    file records its robot (:meth:`record`, the metadata's ``robot``) and is walked on it
    (``GenomeFile.robot``)."""

    sole_contacts: str = "heel_toe"  # one of SOLE_LAYOUTS: the feet's sole spheres
    torso_axis: str = "lateral"  # one of TORSO_AXES: the torso joint's axis
    base: str = "planar"  # one of BASE_MOBILITIES: the waist's joint to the world

    def validate(self) -> None:
        for name, choices in (("sole_contacts", SOLE_LAYOUTS), ("torso_axis", TORSO_AXES),
                              ("base", BASE_MOBILITIES)):
            if name == "sole_contacts" and self.sole_contacts in RETIRED_LAYOUTS:
                raise ValueError(f"sole_contacts {self.sole_contacts!r} is retired; the code "
                                 f"of commit {RETIRED_LAYOUTS[self.sole_contacts]} walks it")
            if getattr(self, name) not in choices:
                label = "base mobility" if name == "base" else name
                raise ValueError(f"unknown {label} {getattr(self, name)!r}; choose one of "
                                 f"{', '.join(choices)}")

    def record(self) -> dict:
        """The record a genome file stores."""
        return dataclasses.asdict(self)

    @classmethod
    def from_record(cls, record: dict | None) -> "RobotConfig":
        """The robot a genome file's ``robot`` record names, validated; what it leaves out
        is the reference robot's (files written before a field was recorded were made on
        it)."""
        record = dict(record or {})
        unknown = set(record) - set(ROBOT_KEYS)
        if unknown:
            raise ValueError(f"unknown robot fields {', '.join(sorted(unknown))}")
        robot = dataclasses.replace(REFERENCE_ROBOT, **{k: str(v) for k, v in record.items()})
        robot.validate()
        return robot

    def key(self) -> tuple:
        """A hashable key of this robot (a cache's)."""
        return dataclasses.astuple(self)


ROBOT_KEYS = tuple(field.name for field in dataclasses.fields(RobotConfig))

# The robot the first genomes walked: the URDF's four sole corners.
REFERENCE_ROBOT = RobotConfig(sole_contacts="corners")


@dataclasses.dataclass
class Biped:
    """Handles into a biped built in a DiagramBuilder."""

    plant: object
    scene_graph: object
    terrain: Terrain
    base: str
    torso_axis: str  # the torso joint's axis, TORSO_AXES: "lateral" pitches, "forward" rolls
    joints: list
    actuators: list
    springs: list
    waist: object
    torso: object
    feet: list
    sole_points: np.ndarray  # (3, n) sole sphere centres in a foot's frame (n = 4 or 2)
    foot_corners: np.ndarray  # (3, 8) the corners of a foot's box (as drawn), same frame

    @property
    def bodies(self) -> list:
        """The robot's links, :data:`BODIES` order."""
        return [self.plant.GetBodyByName(name) for name in BODIES]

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

    def feet_overlap(self, plant_context) -> bool:
        """Whether the two feet's boxes (as drawn) may intersect: in each foot's frame the
        other's corners span a box that overlaps its own (the separating-axis test on the
        six face normals, so an upper bound). Only the sole spheres collide, with the
        ground, so in the model the feet pass through each other; where this is True a
        real robot's feet could touch (#34: the wide feet overlap under the midline)."""
        low, high = self.foot_corners.min(axis=1), self.foot_corners.max(axis=1)
        for a, b in (self.feet, self.feet[::-1]):
            p = self.plant.CalcPointsPositions(plant_context, b.body_frame(), self.foot_corners,
                                               a.body_frame())
            if np.any((p.min(axis=1) >= high) | (p.max(axis=1) <= low)):
                return False
        return True

    def sole_heights(self, plant_context) -> list:
        """Each foot's (``feet`` order) sole spheres' bottoms above the ground under them
        (m, an array in ``sole_points`` order; negative: in the ground), in the plant
        context's configuration."""
        plant = self.plant
        out = []
        for foot in self.feet:
            p = plant.CalcPointsPositions(plant_context, foot.body_frame(), self.sole_points,
                                          plant.world_frame())
            out.append(p[2] - SOLE_SPHERE_RADIUS_M - self.terrain.height(p[0]))
        return out

    def sole_clearances(self, plant_context) -> list:
        """Each foot's (``feet`` order) lowest sole sphere above the ground under it (m;
        negative: in the ground), in the plant context's configuration."""
        return [float(np.min(heights)) for heights in self.sole_heights(plant_context)]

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
# A foot's visual: its origin's x and its box's length and width (the URDF's 0.10 x 0.16 m).
_FOOT_VISUAL_RE = re.compile(
    r"(<visual>\s*<origin xyz=\")[-\d.]+( [^\"]*\"/>\s*<geometry><box size=\")[\d.]+ [\d.]+( )",
    re.S)
_URDF_FOOT_SIZE_M = (0.10, 0.16)
_FOOT_INERTIAL_RE = re.compile(r"<inertial>.*?</inertial>", re.S)


def _box_inertial(centre_x: float, length: float, width: float) -> str:
    """The URDF inertial of a uniform FOOT_MASS_KG box of the foot's thickness, its centre
    at ``centre_x`` and halfway up the foot's box."""
    m, t = FOOT_MASS_KG, FOOT_THICKNESS_M
    ixx, iyy, izz = (m * (width**2 + t**2) / 12, m * (length**2 + t**2) / 12,
                     m * (length**2 + width**2) / 12)
    z = SOLE_Z_M - SOLE_SPHERE_RADIUS_M + t / 2
    return (f'<inertial>\n      <origin xyz="{centre_x:g} 0 {z:g}"/>\n      <mass value="{m:g}"/>'
            f'\n      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" '
            f'izz="{izz!r}"/>\n    </inertial>')


_TORSO_AXIS_RE = re.compile(
    r'(<joint name="torso_joint" type=(?:(?!</joint>).)*?<axis xyz=")[^"]*(")', re.S)


def _foot_box(layout) -> tuple[float, float, float]:
    """The foot's box for a sole layout (its centre's x, its length and width; m): as long
    as its sole (heel sphere to toe sphere) and at least as wide as the URDF's, spanning
    its spheres; the URDF's box for the URDF's own layouts; FOOT_BOXES' for a foot modelled
    whole. The foot is drawn so."""
    for name, box in FOOT_BOXES.items():
        if SOLE_LAYOUTS[name] == layout:
            return box
    xs = [x for x, _ in layout]
    width = max(_URDF_FOOT_SIZE_M[1],
                2 * (max(abs(y) for _, y in layout) + SOLE_SPHERE_RADIUS_M))
    return (max(xs) + min(xs)) / 2, max(xs) - min(xs), width


def _urdf_text(layout, torso_axis: str, material: str = "") -> str:
    """The URDF's text with each foot's sole spheres replaced by ``layout``'s (each with
    the proximity properties ``material``) and the torso joint's axis by
    ``TORSO_AXES[torso_axis]``."""
    text, count = re.subn(_TORSO_AXIS_RE, rf"\g<1>{TORSO_AXES[torso_axis]}\g<2>",
                          urdf_path().read_text())
    if count != 1:
        raise ValueError(f"{urdf_path()}: expected one torso joint axis, found {count}")
    spheres = "".join(
        f'\n    <collision name="sole_{i}">\n      <origin xyz="{x:g} {y:g} {SOLE_Z_M:g}"/>'
        f'\n      <geometry><sphere radius="{SOLE_SPHERE_RADIUS_M:g}"/></geometry>'
        f"\n      {material}\n    </collision>" for i, (x, y) in enumerate(layout))
    centre, length, width = _foot_box(layout)
    out, count = [], 0
    for part in re.split(r"(<link name=\"(?:left|right)_foot\">.*?</link>)", text, flags=re.S):
        if re.match(r"<link name=\"(left|right)_foot\">", part):
            stripped = _SOLE_RE.sub("", part)
            if not np.allclose((length, width), _URDF_FOOT_SIZE_M):
                stripped = _FOOT_VISUAL_RE.sub(
                    rf"\g<1>{centre:g}\g<2>{length:g} {width:g}\g<3>", stripped)
            if layout in [SOLE_LAYOUTS[name] for name in FOOT_BOXES]:
                stripped = _FOOT_INERTIAL_RE.sub(_box_inertial(centre, length, width),
                                                 stripped, count=1)
            part = stripped.replace("</link>", spheres + "\n  </link>")
            count += 1
        out.append(part)
    if count != 2:
        raise ValueError(f"{urdf_path()}: expected two feet, found {count}")
    return "".join(out)


def add_biped(builder, *, terrain: Terrain, robot: RobotConfig = RobotConfig(),
              plant_config: PlantConfig = PlantConfig(), finalize: bool = True) -> Biped:
    """Adds the plant (``robot`` and the terrain, on ``plant_config``'s numerics: Drake's
    ``MultibodyPlantConfig`` and the sole contact) and its SceneGraph to the caller's
    ``builder`` and returns their handles. With ``finalize`` (the default) the plant is
    finalized; without it the plant is left open, as Drake's ``AddMultibodyPlant`` leaves
    it, for a caller who adds models, forces or actuator gains of its own and then calls
    ``plant.Finalize()`` (the handles are valid before and after)."""
    robot.validate()
    plant_config.validate()
    plant, scene_graph = AddMultibodyPlant(plant_config.multibody, builder)
    layout = SOLE_LAYOUTS[robot.sole_contacts]
    sole_friction = plant_config.sole_friction or terrain.friction
    Parser(plant).AddModelsFromString(
        _urdf_text(layout, robot.torso_axis, sole_material(plant_config, sole_friction)),
        "urdf")
    terrain.add_to_plant(plant, contact_properties(plant_config, terrain.friction))
    waist = plant.GetBodyByName("waist")
    if robot.base == "planar":
        # The joint's frames are the world's and the waist's, rotated by _X_WF so that the
        # joint's rotation axis is the world's +y (the sagittal pitch axis).
        frame_f = plant.AddFrame(FixedOffsetFrame("base_F", plant.world_frame(), _X_WF))
        frame_m = plant.AddFrame(FixedOffsetFrame("base_M", waist.body_frame(), _X_WF))
        plant.AddJoint(PlanarJoint("base", frame_f, frame_m, damping=[0.0, 0.0, 0.0]))
    joints = [plant.GetJointByName(name) for name in JOINTS]
    springs = [plant.AddForceElement(RevoluteSpring(joint, 0.0, 0.0)) for joint in joints]
    actuators = [plant.GetJointActuatorByName(f"{name}_motor") for name in JOINTS]
    if finalize:
        plant.Finalize()
    sole = np.array([[x, y, SOLE_Z_M] for x, y in layout]).T
    centre, length, width = _foot_box(layout)
    bottom = SOLE_Z_M - SOLE_SPHERE_RADIUS_M
    corners = np.array([[centre + a * length / 2, b * width / 2, bottom + c * FOOT_THICKNESS_M]
                        for a in (-1, 1) for b in (-1, 1) for c in (0, 1)]).T
    return Biped(plant=plant, scene_graph=scene_graph, terrain=terrain, base=robot.base,
                 torso_axis=robot.torso_axis, joints=joints, actuators=actuators,
                 springs=springs, waist=waist,
                 torso=plant.GetBodyByName("torso"),
                 feet=[plant.GetBodyByName(name) for name in FEET], sole_points=sole,
                 foot_corners=corners)
