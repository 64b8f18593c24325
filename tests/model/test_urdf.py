"""The biped model: bodies, masses, inertias, joints, actuators, base mobility."""


import numpy as np
import pytest
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.model.biped import BODIES, JOINTS, RobotConfig, add_biped
from nmcpg_drake.model.numerics import PlantConfig
from nmcpg_drake.resources import urdf_path
from nmcpg_drake.model.terrain import Terrain, slope_terrain

MASSES = dict(torso=2.0, waist=1.0, left_thigh=1.0, right_thigh=1.0, left_shank=1.0,
              right_shank=1.0, left_foot=1.0, right_foot=1.0)
SIZES = dict(torso=(0.10, 0.30, 0.56), waist=(0.10, 0.36, 0.10), left_thigh=(0.06, 0.06, 0.44),
             left_shank=(0.05, 0.05, 0.47), left_foot=(0.10, 0.16, 0.04))


@pytest.fixture(scope="module")
def plant():
    dut = MultibodyPlant(0.0)
    Parser(dut).AddModels(str(urdf_path()))
    dut.Finalize()
    return dut


def test_bodies_and_masses(plant):
    names = {plant.get_body(BodyIndex(i)).name() for i in range(plant.num_bodies())} - {"world"}
    assert names == set(BODIES) and len(names) == 8
    for name, mass in MASSES.items():
        assert plant.GetBodyByName(name).default_mass() == pytest.approx(mass)
    assert sum(MASSES.values()) == pytest.approx(9.0)


@pytest.mark.parametrize("name", SIZES)
def test_uniform_density_box_inertia(plant, name):
    x, y, z = SIZES[name]
    m = MASSES[name]
    expected = m / 12 * np.array([y * y + z * z, x * x + z * z, x * x + y * y])
    inertia = plant.GetBodyByName(name).default_spatial_inertia()
    unit = inertia.get_unit_inertia()
    # Moments about the centre of mass: shift the unit inertia from Bo to Bcm.
    about_com = unit.ShiftToCenterOfMass(inertia.get_com()).get_moments()
    np.testing.assert_allclose(m * about_com, expected, rtol=1e-6)


def test_joints_actuators_limits(plant):
    assert plant.num_actuators() == 7
    assert [plant.get_joint_actuator(a).joint().name()
            for a in plant.GetJointActuatorIndices()] == list(JOINTS)
    for name in JOINTS:
        joint = plant.GetJointByName(name)
        assert joint.type_name() == "revolute"
        assert abs(abs(joint.revolute_axis()[1]) - 1) < 1e-12  # about the lateral axis
        assert joint.position_lower_limits()[0] < 0 <= joint.position_upper_limits()[0]
    for side in ("left", "right"):
        knee = plant.GetJointByName(f"{side}_knee")
        assert knee.position_upper_limits()[0] == 0.0  # flexes one way only
    for a in plant.GetJointActuatorIndices():
        assert plant.get_joint_actuator(a).effort_limit() > 0


def test_feet_do_not_overlap():
    text = urdf_path().read_text()
    assert 'size="0.1 0.16 0.04"' in text  # two 0.16-wide feet at +-0.09 m leave a gap


@pytest.mark.parametrize("base, nq, nv", [("planar", 10, 10), ("floating", 14, 13)])
def test_base_mobility(base, nq, nv):
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain(segments=[(1.0, 0.0)]),
                      robot=RobotConfig(base=base))
    assert biped.plant.num_positions() == nq and biped.plant.num_velocities() == nv
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    biped.set_pose(context, joint_angles=np.zeros(7), forward_velocity=0.2)
    q = biped.plant.GetPositions(biped.plant.GetMyContextFromRoot(context))
    x, z = biped.base_xz(q)
    # Standing straight: the waist centre is 1.01 m above the sole (+0.5 mm clearance).
    assert x == 0.0 and z == pytest.approx(1.01 + 0.0005, abs=1e-9)
    # The forward speed set is the waist's, as the plant computes it.
    plant_context = biped.plant.GetMyContextFromRoot(context)
    waist = biped.plant.EvalBodySpatialVelocityInWorld(plant_context, biped.waist)
    assert waist.translational()[0] == pytest.approx(0.2, abs=1e-12)


def test_bad_base_raises():
    with pytest.raises(ValueError, match="unknown base mobility"):
        add_biped(DiagramBuilder(), terrain=Terrain(segments=[(1.0, 0.0)]),
                  robot=RobotConfig(base="wheeled"))


def _sole_spheres(robot):
    """{foot: sorted sphere centres (x, y, z) in the foot's frame} of a built plant."""
    from pydrake.geometry import Sphere
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain(segments=[(10.0, 0.0)]), robot=robot)
    inspector = biped.scene_graph.model_inspector()
    out = {}
    for foot in biped.feet:
        centres = []
        for geometry in biped.plant.GetCollisionGeometriesForBody(foot):
            shape = inspector.GetShape(geometry)
            assert isinstance(shape, Sphere) and shape.radius() == pytest.approx(0.01)
            centres.append(tuple(np.round(inspector.GetPoseInFrame(geometry).translation(), 6)))
        out[foot.name()] = sorted(centres)
    return out, biped


def _foot_drawings(biped):
    """[(box, pose in the foot's frame)] of each foot's one visual, a Box."""
    from pydrake.geometry import Box, Role
    inspector = biped.scene_graph.model_inspector()
    out = []
    for foot in biped.feet:
        (visual,) = inspector.GetGeometries(biped.plant.GetBodyFrameIdOrThrow(foot.index()),
                                            Role.kIllustration)
        box = inspector.GetShape(visual)
        assert isinstance(box, Box)
        out.append((box, inspector.GetPoseInFrame(visual)))
    return out


def test_sole_contacts_corners_are_the_urdfs_and_heel_toe_their_centre_line():
    corners, biped = _sole_spheres(RobotConfig(sole_contacts="corners"))
    expected = sorted((x, y, -0.04) for x in (-0.03, 0.07) for y in (-0.07, 0.07))
    assert corners == {"left_foot": expected, "right_foot": expected}
    np.testing.assert_allclose(sorted(map(tuple, biped.sole_points.T)), expected)
    heel_toe, biped = _sole_spheres(RobotConfig(sole_contacts="heel_toe"))
    expected = [(-0.03, 0.0, -0.04), (0.07, 0.0, -0.04)]
    assert heel_toe == {"left_foot": expected, "right_foot": expected}
    np.testing.assert_allclose(sorted(map(tuple, biped.sole_points.T)), expected)
    # The long foot, modelled whole: heel and toe of a 0.36 x 0.10 m sole, the ankle a
    # quarter of the length from the heel; drawn as it collides, with a 1-kg uniform box's
    # inertia (oracle: m (a^2 + b^2) / 12 about the box's centre).
    for name, heel, toe in (("long_quarter", -0.09, 0.27),):
        long_foot, biped = _sole_spheres(RobotConfig(sole_contacts=name))
        expected = [(heel, 0.0, -0.04), (toe, 0.0, -0.04)]
        assert long_foot == {"left_foot": expected, "right_foot": expected}
        for box, pose in _foot_drawings(biped):
            assert (box.width(), box.depth()) == pytest.approx((0.36, 0.10))
            assert pose.translation()[0] == pytest.approx((heel + toe) / 2)
        context = biped.plant.CreateDefaultContext()
        for foot in biped.feet:
            assert foot.get_mass(context) == pytest.approx(1.0)
            inertia = foot.CalcSpatialInertiaInBodyFrame(context)
            np.testing.assert_allclose(inertia.get_com(), [(heel + toe) / 2, 0.0,
                                                           inertia.get_com()[2]])
            thickness = SIZES["left_foot"][2]
            about_com = inertia.Shift(inertia.get_com()).CalcRotationalInertia()
            np.testing.assert_allclose(
                np.diag(about_com.CopyToFullMatrix3()),
                [(0.10**2 + thickness**2) / 12, (0.36**2 + thickness**2) / 12,
                 (0.36**2 + 0.10**2) / 12], rtol=1e-12)
        assert RobotConfig.from_record(RobotConfig(sole_contacts=name).record()
                                       ).sole_contacts == name
    # The wide foot: the corners of a 0.36-m-wide sole of the URDF's length, drawn as wide;
    # the two feet's spheres 2 x 0.09 - 2 x 0.17 = -0.16 m apart (they cross the midline).
    wide, biped = _sole_spheres(RobotConfig(sole_contacts="wide_corners", base="floating"))
    expected = sorted((x, y, -0.04) for x in (-0.03, 0.07) for y in (-0.17, 0.17))
    assert wide == {"left_foot": expected, "right_foot": expected}
    for box, _ in _foot_drawings(biped):
        np.testing.assert_allclose((box.width(), box.depth()), (0.10, 0.36))
    with pytest.raises(ValueError, match="unknown sole_contacts 'spikes'"):
        _sole_spheres(RobotConfig(sole_contacts="spikes"))


def test_numerics_round_trip_and_what_a_genome_file_reads():
    from nmcpg_drake.model.biped import REFERENCE_ROBOT
    from nmcpg_drake.model.genome import Genome, GenomeError, GenomeFile
    from nmcpg_drake.model.numerics import REFERENCE_PLANT
    chosen = PlantConfig()
    assert PlantConfig.from_record(chosen.record()) == chosen
    # A file that records no numerics, or only some, was made on the reference robot
    # and numerics.
    assert GenomeFile(genome=Genome()).numerics.plant == REFERENCE_PLANT
    assert GenomeFile(genome=Genome()).robot == REFERENCE_ROBOT
    partial = GenomeFile(genome=Genome(), metadata={"numerics": {"plant_time_step_s": 0.003}})
    assert partial.numerics.plant == REFERENCE_PLANT.replace(time_step=0.003)
    with pytest.raises(GenomeError, match="bad numerics"):
        GenomeFile(genome=Genome(),
                   metadata={"numerics": {"plant_time_step_s": "fast"}}).numerics


def test_a_genome_file_records_its_robot_apart_and_reads_an_older_files_mix():
    """Today's files hold the robot and the numerics as two records; a file written before
    holds the robot's fields in its numerics record, read as the same two."""
    from nmcpg_drake.model.genome import Genome, GenomeError, GenomeFile
    from nmcpg_drake.model.numerics import Numerics
    robot = RobotConfig(sole_contacts="long_quarter", torso_axis="forward")
    numerics = Numerics(control_period=0.01)
    today = GenomeFile(genome=Genome(), metadata={"robot": robot.record(),
                                                  "numerics": numerics.record()})
    older = GenomeFile(genome=Genome(), metadata={"numerics": {
        **numerics.record(), "sole_contacts": "long_quarter", "torso_axis": "forward"}})
    for file in (today, older):
        assert file.robot == robot and file.numerics == numerics
    assert older.robot.base == "planar"  # left out: the reference's
    with pytest.raises(GenomeError, match="bad robot in genome metadata: unknown robot "
                                          "fields feet"):
        GenomeFile(genome=Genome(), metadata={"robot": {"feet": 2}}).robot
    with pytest.raises(GenomeError, match="bad numerics"):  # the robot only in its own
        GenomeFile(genome=Genome(), metadata={"robot": robot.record(), "numerics": {
            **numerics.record(), "torso_axis": "forward"}}).numerics


def test_torso_axis_lateral_pitches_in_the_plane_and_forward_rolls_out_of_it():
    """The torso joint's axis: the URDF's lateral one (the torso pitches, and so does the
    incline the torso reads), or the forward one (the study's: the torso rolls, and in the
    sagittal plane the upper body is rigid with the waist)."""
    from nmcpg_drake.model.biped import TORSO_AXES
    from nmcpg_drake.systems.incline_sensor import planar_pitch_map
    torso_q = None
    for axis, expected in (("lateral", [0.0, -1.0, 0.0]), ("forward", [1.0, 0.0, 0.0])):
        biped = add_biped(DiagramBuilder(), terrain=Terrain(segments=[(10.0, 0.0)]),
                          robot=RobotConfig(torso_axis=axis))
        joint = biped.plant.GetJointByName("torso_joint")
        np.testing.assert_allclose(joint.revolute_axis(), expected)
        assert np.array_equal(TORSO_AXES[axis].split(), [f"{v:g}" for v in expected])
        # The torso's pitch is the waist's plus the torso joint's (lateral: its angle
        # counts, with the sign of its -y axis) or the waist's alone (forward).
        row = planar_pitch_map(biped.plant, biped.torso)
        torso_q = joint.position_start()
        assert row[torso_q] == (-1.0 if axis == "lateral" else 0.0)
        assert row[2] == 1.0  # the base's pitch
    with pytest.raises(ValueError, match="unknown torso_axis 'up'"):
        add_biped(DiagramBuilder(), terrain=Terrain(segments=[(10.0, 0.0)]),
                  robot=RobotConfig(torso_axis="up"))
    # A genome file records the axis; a file without it was made with the lateral one.
    assert RobotConfig.from_record({"torso_axis": "forward"}).torso_axis == "forward"
    assert RobotConfig.from_record({}).torso_axis == "lateral"


def test_the_feet_overlap_only_when_wide_and_side_by_side():
    # Standing straight the feet are side by side at the same x and height. The URDF's
    # 0.16-m feet lie at y 0.01..0.17 and -0.17..-0.01 (apart); the 0.36-m feet at
    # -0.09..0.27 and -0.27..0.09 (overlapping by 0.18 m).
    for sole_contacts, side_by_side in (("corners", False), ("wide_corners", True)):
        builder = DiagramBuilder()
        biped = add_biped(builder, terrain=Terrain(segments=[(10.0, 0.0)]),
                          robot=RobotConfig(sole_contacts=sole_contacts, base="floating"))
        np.testing.assert_allclose(np.ptp(biped.foot_corners, axis=1),
                                   (0.10, 0.16 if not side_by_side else 0.36, 0.04))
        context = biped.plant.CreateDefaultContext()
        assert biped.feet_overlap(context) is side_by_side
        # A stride apart: thighs +-0.3 rad put the feet about 2 x 0.91 x sin 0.3 = 0.54 m
        # apart in x, beyond their 0.10-m length, so the boxes cannot meet.
        for joint, angle in zip(biped.joints, (0.0, 0.3, -0.3, 0.0, 0.0, 0.0, 0.0)):
            joint.set_angle(context, angle)
        assert not biped.feet_overlap(context)


@pytest.mark.parametrize("layout, width, gap", [("long_quarter_corners", 0.10, 0.08),
                                                 ("long_quarter_broad_corners", 0.16, 0.02)])
def test_the_long_foots_corners_stand_apart_in_3d(layout, width, gap):
    """The long foot with four corners (the floating base's), at the study's 0.10-m width
    or the URDF foot's 0.16 m: modelled whole as the two-sphere long foot is, its spheres
    0.01 m inside its width, and the two feet, centred under hips 0.18 m apart, ``gap``
    apart standing side by side (#46: at least 0.01 m)."""
    spheres, biped = _sole_spheres(RobotConfig(sole_contacts=layout, base="floating"))
    half = width / 2 - 0.01
    expected = sorted((x, y, -0.04) for x in (-0.09, 0.27) for y in (-half, half))
    assert spheres.keys() == {"left_foot", "right_foot"}
    for got in spheres.values():
        np.testing.assert_allclose(got, expected, atol=1e-12)
    for box, pose in _foot_drawings(biped):
        assert (box.width(), box.depth()) == pytest.approx((0.36, width))
        assert pose.translation()[0] == pytest.approx(0.09)
    context = biped.plant.CreateDefaultContext()
    assert not biped.feet_overlap(context)
    inner = []
    for foot in biped.feet:
        corners = biped.plant.CalcPointsPositions(context, foot.body_frame(),
                                                  biped.foot_corners, biped.plant.world_frame())
        inner.append(np.min(np.abs(corners[1])))
    assert min(inner) == pytest.approx(gap / 2, abs=1e-9)  # each foot's inner edge, m
    for foot in biped.feet:
        assert foot.get_mass(context) == pytest.approx(1.0)


def test_add_biped_can_leave_the_plant_open_for_the_callers_models():
    """Drake's AddMultibodyPlant leaves Finalize to the caller: so does add_biped with
    finalize=False, and a second model joins the same plant before it is finalized."""
    from pydrake.math import RigidTransform
    from pydrake.multibody.tree import SpatialInertia, UnitInertia
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(slope_terrain(0.0)), finalize=False)
    plant = biped.plant
    assert not plant.is_finalized()
    instance = plant.AddModelInstance("payload")
    payload = plant.AddRigidBody("payload", instance, SpatialInertia(
        mass=0.5, p_PScm_E=np.zeros(3), G_SP_E=UnitInertia.SolidSphere(0.05)))
    plant.WeldFrames(biped.waist.body_frame(), payload.body_frame(),
                     RigidTransform([0.0, 0.0, 0.1]))
    plant.Finalize()
    diagram = builder.Build()
    context = plant.GetMyContextFromRoot(diagram.CreateDefaultContext())
    assert plant.num_model_instances() == 4  # world, default, the biped, the payload
    assert plant.CalcTotalMass(context) == pytest.approx(sum(MASSES.values()) + 0.5)
    # Finalized by default, as before.
    assert add_biped(DiagramBuilder(), terrain=Terrain.from_config(slope_terrain(0.0))
                     ).plant.is_finalized()


def test_a_retired_sole_layout_is_refused_with_the_commit_that_walks_it():
    with pytest.raises(ValueError, match="'long_centre' is retired; the code of commit "
                                         "aa3df56 walks it"):
        RobotConfig.from_record({"sole_contacts": "long_centre"})
