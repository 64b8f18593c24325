import numpy as np
import pytest

from nmcpg_drake.systems.hip_feedback import HipFeedback, HipFeedbackParams


def test_feedback_hand_computed():
    dut = HipFeedback(params=HipFeedbackParams(gain=1.5), num_plant_states=20,
                      hip_position_indices=[4, 5])
    context = dut.CreateDefaultContext()
    state = np.zeros(20)
    state[4], state[5] = 0.2, -0.1  # left hip extended 0.2 rad, right flexed 0.1 rad
    dut.get_plant_state_input_port().FixValue(context, state)
    expected = np.zeros(14)
    # theta_hip (flexion) = -q: left -0.2, right +0.1; ext +k theta, flex -k theta.
    expected[2], expected[3] = 1.5 * -0.2, -1.5 * -0.2
    expected[4], expected[5] = 1.5 * 0.1, -1.5 * 0.1
    np.testing.assert_allclose(dut.get_feedback_output_port().Eval(context), expected)


def test_bad_params_raise():
    with pytest.raises(ValueError, match="gain k must be >= 0"):
        HipFeedbackParams(gain=-1.0)
    with pytest.raises(ValueError, match="left and right"):
        HipFeedback(params=HipFeedbackParams(gain=1.0), num_plant_states=20,
                    hip_position_indices=[1])


def _planar_biped():
    from pydrake.systems.framework import DiagramBuilder
    from nmcpg_drake.model.biped import add_biped
    from nmcpg_drake.model.terrain import Terrain, TerrainConfig
    from nmcpg_drake.systems.incline_sensor import planar_pitch_map
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig()))
    plant = biped.plant
    maps = np.array([planar_pitch_map(plant, plant.GetBodyByName(name))
                     for name in ("left_thigh", "right_thigh")])
    return biped, maps


def test_frame_1_feeds_the_thighs_angle_to_the_vertical_from_the_plants_kinematics():
    """The oracle: each thigh body's pitch from Drake's forward kinematics (its rotation
    about the world's lateral axis), at random configurations; frame 0 at the same state
    still reads the hip joints alone."""
    from nmcpg_drake.model.biped import JOINTS
    from nmcpg_drake.systems.incline_sensor import pitch
    biped, maps = _planar_biped()
    plant = biped.plant
    hips = biped.joint_position_indices[[JOINTS.index("left_hip"), JOINTS.index("right_hip")]]
    n = plant.num_multibody_states()
    dut = HipFeedback(params=HipFeedbackParams(gain=0.7, frame=1), num_plant_states=n,
                      hip_position_indices=hips, thigh_pitch_maps=maps)
    study = HipFeedback(params=HipFeedbackParams(gain=0.7), num_plant_states=n,
                        hip_position_indices=hips, thigh_pitch_maps=maps)
    plant_context = plant.CreateDefaultContext()
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = rng.uniform(-0.6, 0.6, plant.num_positions())
        plant.SetPositions(plant_context, q)
        state = plant.GetPositionsAndVelocities(plant_context)
        thighs = [pitch(plant.EvalBodyPoseInWorld(plant_context, plant.GetBodyByName(name)))
                  for name in ("left_thigh", "right_thigh")]
        # The waist's pitch is q[2]: a thigh's pitch is it plus the hip angle.
        np.testing.assert_allclose(thighs, q[2] + q[hips], atol=1e-12)
        for system, angles in ((dut, thighs), (study, q[hips])):
            context = system.CreateDefaultContext()
            system.get_plant_state_input_port().FixValue(context, state)
            expected = np.zeros(14)
            for ext_i, flex_i, angle in ((2, 3, angles[0]), (4, 5, angles[1])):
                expected[ext_i], expected[flex_i] = 0.7 * -angle, -0.7 * -angle
            np.testing.assert_allclose(system.get_feedback_output_port().Eval(context),
                                       expected, atol=1e-12)


def test_frame_1_without_pitch_maps_and_bad_frames_raise():
    with pytest.raises(ValueError, match="frame must be 0 .* or 1 .*, got 2"):
        HipFeedbackParams(gain=1.0, frame=2)
    dut = HipFeedback(params=HipFeedbackParams(gain=1.0, frame=1), num_plant_states=20,
                      hip_position_indices=[4, 5])
    context = dut.CreateDefaultContext()
    dut.get_plant_state_input_port().FixValue(context, np.zeros(20))
    with pytest.raises(ValueError, match="needs the thighs' pitch maps"):
        dut.get_feedback_output_port().Eval(context)
    with pytest.raises(ValueError, match="two rows of 20"):
        HipFeedback(params=HipFeedbackParams(gain=1.0), num_plant_states=20,
                    hip_position_indices=[4, 5], thigh_pitch_maps=np.zeros((2, 19)))
