"""The fused controller: on its own against an independent oracle, then bit for bit
against the diagram of one system per part."""

import dataclasses
import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import LeafSystem
from scipy.integrate import solve_ivp

from nmcpg_drake.builder import INITIAL_CPG_STATE, ControllerConfig, CpgBipedDiagram
from nmcpg_drake.systems.controller import controller_params
from nmcpg_drake.systems.cpg_controller import CpgController
from nmcpg_drake.systems._params import ParamsMixin
from nmcpg_drake.systems.hip_feedback import hip_feedback
from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.genome import Genome
from nmcpg_drake.model.network import (CONNECTIVITY, HIP_L, HIP_R, LEGS, NUM_NEURONS,
                                       ROLLING_TORSO_CONNECTIVITY, TORSO, ext, flex,
                                       weight_matrix)
from nmcpg_drake.model.terrain import TerrainConfig
from nmcpg_drake.trial import PushConfig, TrialConfig, TrialRunner

NUM_STATES = 20
HIP_INDICES = (4, 5)  # where this test puts the hips in its made-up plant state
NUM_VELOCITIES = 10
LEG_VELOCITIES = ((2, 4, 6), (3, 5, 7))  # its legs' hip, knee, ankle in the contact forces
PERIOD = 0.004
SPEED_INDEX = 15  # where it puts the waist's forward speed

# NMs that do diffuse at a forward lean of 0.1 rad (NM1, NM2) and not the others.
ACTIVE_NM = dict(theta_nm1=0.05, theta_nm2=0.2, theta_nm3=-0.05, theta_nm4=-0.3,
                 c_nm1=1.5, c_nm2=-1.0, c_nm3=2.0, c_nm4=0.7)


def make_dut(genome, *, neuromodulated=True, substeps=2):
    return CpgController(params=controller_params(genome), neuromodulated=neuromodulated,
                         period=PERIOD, substeps=substeps, initial_state=INITIAL_CPG_STATE,
                         num_plant_states=NUM_STATES, hip_position_indices=HIP_INDICES,
                         incline_body_index=1, roll_body_index=2,
                         num_velocities=NUM_VELOCITIES,
                         leg_velocity_indices=LEG_VELOCITIES, speed_index=SPEED_INDEX)


def fix_inputs(dut, context, *, hips, lean, contact_forces=None, roll=0.0, speed=0.0,
               heading=0.0):
    state = np.zeros(NUM_STATES)
    state[list(HIP_INDICES)] = hips
    state[SPEED_INDEX] = speed
    dut.get_plant_state_input_port().FixValue(context, state)
    if contact_forces is not None:
        dut.get_contact_forces_input_port().FixValue(context, contact_forces)
    poses = [RigidTransform(), RigidTransform(RotationMatrix.MakeYRotation(lean), [0, 0, 1]),
             RigidTransform(RollPitchYaw(roll, 0.0, heading), [0, 0, 1])]  # body 2 rolls, turns
    dut.get_body_poses_input_port().FixValue(context, poses)


def oracle_step(genome, x0, *, hips, lean, neuromodulated=True, standing=(False, False),
                roll=0.0, speed=0.0, heading=0.0):
    """x after one control period, by solve_ivp on eqs 1-3 with hand-built inputs (the
    legs ``standing`` fed the stance feedback's gains, the torso the lateral load's, the
    reflexes with pitch_feedback 2 the lean plus the excess ``speed``'s)."""
    feed = np.zeros(NUM_NEURONS)
    if genome.pitch_feedback >= 2:  # (the incline neuron reads the pitch alone)
        lean = lean + genome.speed_lean * (speed - genome.speed_set)
    for hip, angle in zip((HIP_L, HIP_R), hips):
        feed[ext(hip)] = genome.feedback_gain * -angle  # hip flexion = -joint angle
        feed[flex(hip)] = -genome.feedback_gain * -angle
    gains = (genome.stance_hip, genome.stance_knee, genome.stance_ankle)
    for leg, stands in zip(LEGS, standing):
        for joint, gain in zip(leg, gains):
            feed[ext(joint)] += gain * stands * (genome.stance_feedback >= 1)
            feed[flex(joint)] -= gain * stands * (genome.stance_feedback >= 1)
    feed[ext(TORSO)] = genome.posture_gain * lean
    feed[flex(TORSO)] = -genome.posture_gain * lean
    if genome.roll_feedback:  # leaning right (roll > 0) swings the left leg
        feed[flex(HIP_L)] += genome.roll_hip * roll
        feed[ext(HIP_L)] -= genome.roll_hip * roll
        feed[flex(HIP_R)] -= genome.roll_hip * roll
        feed[ext(HIP_R)] += genome.roll_hip * roll
        feed[ext(TORSO)] += genome.roll_torso * roll
        feed[flex(TORSO)] -= genome.roll_torso * roll
    if genome.roll_feedback >= 3:  # turned left (heading > 0): as leaning right
        feed[flex(HIP_L)] += genome.heading_hip * heading
        feed[ext(HIP_L)] -= genome.heading_hip * heading
        feed[flex(HIP_R)] -= genome.heading_hip * heading
        feed[ext(HIP_R)] += genome.heading_hip * heading
    if genome.pitch_feedback:  # the torso's lean to both ankles
        for leg in LEGS:
            feed[ext(leg[2])] += genome.pitch_ankle * lean
            feed[flex(leg[2])] -= genome.pitch_ankle * lean
    if genome.roll_feedback >= 2:  # the right foot alone standing rolls the torso right
        load = genome.stance_torso * (int(standing[1]) - int(standing[0]))
        feed[ext(TORSO)] += load
        feed[flex(TORSO)] -= load
    w_ext = controller_params(genome).synapses.default_weights.copy()
    if neuromodulated:  # lean 0.1 > theta_nm1 = 0.05, < theta_nm2 = 0.2: only NM1 diffuses
        for hip in (HIP_L, HIP_R):
            w_ext[ext(hip)] += genome.c_nm1  # R1 sits on the extensor's synapse
    weights = controller_params(genome).cpg.weights

    def rate(_, x):
        u, f = x[:NUM_NEURONS], x[NUM_NEURONS:]
        y = np.maximum(u, 0)
        du = (-u - weights @ y + feed - genome.b * f + genome.bias * w_ext) / genome.tau_r
        return np.concatenate([du, (y - f) / genome.tau_a])

    return solve_ivp(rate, (0, PERIOD), x0, rtol=1e-12, atol=1e-12, method="DOP853").y[:, -1]


def _started(genome, *, neuromodulated):
    """(dut, simulator, context, x0): the controller set to the CPG state x0, whose
    membrane potentials are well away from 0 (y = max(0, u) has a kink there, which would
    limit RK4's accuracy): some neurons firing, some silent."""
    dut = make_dut(genome, neuromodulated=neuromodulated)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    u0 = np.where(np.arange(NUM_NEURONS) % 3 == 0, -1.5, np.linspace(0.8, 1.6, NUM_NEURONS))
    x0 = np.concatenate([u0, np.linspace(0.1, 0.5, NUM_NEURONS)])
    dut.set_state(context, x0)
    return dut, simulator, context, x0


@pytest.mark.parametrize("neuromodulated", [True, False])
def test_one_control_period_against_solve_ivp(neuromodulated):
    genome = Genome(**ACTIVE_NM, posture_gain=2.0, feedback_gain=1.5)
    dut, simulator, context, x0 = _started(genome, neuromodulated=neuromodulated)
    hips, lean = (0.2, -0.1), 0.1
    fix_inputs(dut, context, hips=hips, lean=lean)
    simulator.AdvanceTo(PERIOD / 2)  # the update at t = 0 has happened, the next not yet
    expected = oracle_step(genome, x0, hips=hips, lean=lean, neuromodulated=neuromodulated)
    # RK4's truncation error: h lambda = 0.002 s x (1 + w) / tau_r = 0.15 for an oscillator
    # with both neurons firing, ~1e-6; each input's contribution is >= 1e-2 here.
    np.testing.assert_allclose(dut.get_state(context), expected, rtol=0, atol=1e-5)
    # The reported signals are the ones it used.
    assert dut.get_incline_output_port().Eval(context)[0] == pytest.approx(lean, abs=1e-12)
    c = dut.get_concentrations_output_port().Eval(context)
    np.testing.assert_allclose(c, [1.5, 0, 0, 0] if neuromodulated else [0, 0, 0, 0])


def _one_period(genome, *, lean=0.0, contact_forces=None, standing=(False, False), roll=0.0,
                speed=0.0, heading=0.0):
    """(x0, x): the controller's CPG state after one control period from x0 with these
    inputs (the hips at 0.2 and -0.1 rad), checked against :func:`oracle_step`'s."""
    dut, simulator, context, x0 = _started(genome, neuromodulated=False)
    fix_inputs(dut, context, hips=(0.2, -0.1), lean=lean, contact_forces=contact_forces,
               roll=roll, speed=speed, heading=heading)
    simulator.AdvanceTo(PERIOD / 2)
    expected = oracle_step(genome, x0, hips=(0.2, -0.1), lean=lean, neuromodulated=False,
                           standing=standing, roll=roll, speed=speed, heading=heading)
    np.testing.assert_allclose(dut.get_state(context), expected, rtol=0, atol=1e-5)
    return x0, expected


def _effect(genome, x0, other, **inputs) -> float:
    """How far the oracle's state after one period moves from ``genome`` to ``other``."""
    step = [oracle_step(g, x0, hips=(0.2, -0.1), neuromodulated=False, **inputs)
            for g in (genome, other)]
    return float(np.max(np.abs(step[0] - step[1])))


def test_a_standing_leg_feeds_its_oscillators_against_solve_ivp():
    """The stance feedback on: the left leg's contact torques sum to 1.3 N m (> 1 N m, it
    stands), the right's to 0.9 (it does not); a force at a torso index counts for neither."""
    genome = Genome(feedback_gain=1.5, stance_feedback=1, stance_hip=1.2, stance_knee=0.4,
                    stance_ankle=2.0)
    forces = np.zeros(NUM_VELOCITIES)
    forces[[2, 4, 6]] = (0.5, -0.3, 0.5)
    forces[[3, 5, 7]] = (0.3, 0.3, -0.3)
    forces[0] = 50.0
    x0, _ = _one_period(genome, contact_forces=forces, standing=(True, False))
    # the feedback's effect is measurable
    assert _effect(genome, x0, genome.replace(stance_feedback=0), lean=0.0,
                   standing=(True, False)) > 1e-3


def test_the_lateral_load_feeds_the_torso_against_solve_ivp():
    """The sway feedback with the feet's load (roll_feedback 2), the legs' stance gains off:
    the left leg alone stands (1.3 N m of contact torques), which drives the torso's
    flexor by k_t and inhibits its extensor; both legs standing drive it not at all."""
    genome = Genome(feedback_gain=1.5, roll_feedback=2, stance_torso=2.5)
    for right, standing in ((0.0, (True, False)), (5.0, (True, True))):
        forces = np.zeros(NUM_VELOCITIES)
        forces[[2, 4, 6]] = (0.5, -0.3, 0.5)
        forces[3] = right
        x0, _ = _one_period(genome, contact_forces=forces, standing=standing)
    without = genome.replace(roll_feedback=1)
    assert _effect(genome, x0, without, lean=0.0, standing=(True, False)) > 1e-3  # one foot
    assert _effect(genome, x0, without, lean=0.0, standing=(True, True)) == 0.0  # both: none


def test_the_waists_roll_feeds_the_hips_and_torso_against_solve_ivp():
    """The sway feedback on: body 2 (the waist here) rolls 0.12 rad to the right."""
    genome = Genome(feedback_gain=1.5, posture_gain=2.0, roll_feedback=1, roll_hip=3.0,
                    roll_torso=-2.5)
    x0, _ = _one_period(genome, lean=0.05, roll=0.12)
    assert _effect(genome, x0, genome.replace(roll_feedback=0), lean=0.05, roll=0.12) > 1e-3


def test_the_waists_heading_feeds_the_hips_against_solve_ivp():
    """The heading feedback on (roll_feedback 3): body 2 (the waist here) rolls 0.12 rad
    and has turned 0.3 rad to the left; the heading acts as the roll does at the hips (the
    oracle's terms), and not at all with its gain 0 or with roll_feedback 2."""
    genome = Genome(feedback_gain=1.5, roll_feedback=3, roll_hip=3.0, roll_torso=-2.5,
                    heading_hip=-0.8)
    x0, _ = _one_period(genome, roll=0.12, heading=0.3)
    assert _effect(genome, x0, genome.replace(roll_feedback=2), lean=0.0, roll=0.12,
                   heading=0.3) > 1e-3
    _one_period(genome.replace(roll_feedback=2), roll=0.12, heading=0.3)
    _one_period(genome.replace(heading_hip=0.0), roll=0.12, heading=0.3)


def test_the_torsos_pitch_feeds_the_ankles_against_solve_ivp():
    """The pitch feedback on (pitch_feedback 1): the torso (body 1) leans 0.1 rad forward,
    which excites both ankles' extensors by k_pa times the lean and inhibits their flexors."""
    genome = Genome(feedback_gain=1.5, posture_gain=2.0, pitch_feedback=1, pitch_ankle=1.2)
    x0, _ = _one_period(genome, lean=0.1)
    assert _effect(genome, x0, genome.replace(pitch_feedback=0), lean=0.1) > 1e-3


def test_the_excess_speed_adds_to_the_lean_against_solve_ivp():
    """pitch_feedback 2: the waist 0.5 m/s fast against a set speed of 0.2 adds
    0.3 x 0.3 rad to the torso's 0.05-rad lean that the posture reflex (here the torso's)
    and the ankles' answer; at the set speed it adds nothing."""
    genome = Genome(feedback_gain=1.5, posture_gain=2.0, pitch_feedback=2, pitch_ankle=1.2,
                    speed_lean=0.3, speed_set=0.2)
    for speed in (0.5, 0.2):
        x0, _ = _one_period(genome, lean=0.05, speed=speed)
    without = genome.replace(pitch_feedback=1)
    assert _effect(genome, x0, without, lean=0.05, speed=0.2) == 0.0  # at the set speed
    assert _effect(genome, x0, without, lean=0.05, speed=0.5) > 1e-3  # faster: measurable


def test_the_mean_speed_adds_to_the_lean_against_solve_ivp():
    """pitch_feedback 2 with speed_tau 0.5 s: the mean starts at the 0.25 m/s read at
    initialization; the update then reads 0.9 m/s and the reflexes answer the mean that
    speed advances it to, m = 0.25 + (1 - exp(-P / 0.5)) (0.9 - 0.25), not the speed."""
    genome = Genome(feedback_gain=1.5, posture_gain=2.0, pitch_feedback=2, pitch_ankle=1.2,
                    speed_lean=0.3, speed_set=0.2, speed_tau=0.5)
    dut, simulator, context, x0 = _started(genome, neuromodulated=False)
    fix_inputs(dut, context, hips=(0.2, -0.1), lean=0.05, speed=0.25)
    simulator.Initialize()
    fix_inputs(dut, context, hips=(0.2, -0.1), lean=0.05, speed=0.9)
    simulator.AdvanceTo(PERIOD / 2)
    mean = 0.25 + (1 - math.exp(-PERIOD / 0.5)) * (0.9 - 0.25)
    expected = oracle_step(genome, x0, hips=(0.2, -0.1), lean=0.05, neuromodulated=False,
                           speed=mean)
    np.testing.assert_allclose(dut.get_state(context), expected, rtol=0, atol=1e-5)
    raw = oracle_step(genome, x0, hips=(0.2, -0.1), lean=0.05, neuromodulated=False,
                      speed=0.9)
    assert np.max(np.abs(raw - expected)) > 1e-3  # the speed itself: measurably another


def test_torques_and_outputs_by_hand():
    genome = Genome(p_torso=1.0, p_hip=30.0, p_knee=5.0, p_ankle=2.0)
    dut = make_dut(genome)
    context = dut.CreateDefaultContext()
    u = np.array([0.5, -0.2, 3.0, 0.1, -1.0, 2.0, 0.3, 0.3, 0.0, 0.4, 1.0, 0.0, 0.2, 0.1])
    dut.set_state(context, np.concatenate([u, np.zeros(NUM_NEURONS)]))
    y = np.maximum(u, 0)
    np.testing.assert_allclose(dut.get_y_output_port().Eval(context), y)
    # p (y_ext - y_flex), saturated at the URDF's effort limits (hips 40 N m: 90 and -60).
    expected = [1.0 * 0.5, 40.0, -40.0, 5.0 * 0.0, 5.0 * -0.4, 2.0 * 1.0, 2.0 * 0.1]
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context), expected)


def test_torques_are_set_at_initialization():
    """The torque state follows the CPG state and parameters once the Simulator is
    initialized, whatever it held before (a context reset to its defaults)."""
    genome = Genome(p_torso=1.0, p_hip=5.0, p_knee=5.0, p_ankle=2.0)
    dut = make_dut(genome)
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    fix_inputs(dut, context, hips=(0.0, 0.0), lean=0.0)
    np.testing.assert_array_equal(dut.get_torques_output_port().Eval(context), np.zeros(7))
    simulator.Initialize()
    y = np.maximum(INITIAL_CPG_STATE[:NUM_NEURONS], 0)
    expected = np.clip([1.0, 5.0, 5.0, 5.0, 5.0, 2.0, 2.0] * (y[0::2] - y[1::2]), -40, 40)
    np.testing.assert_allclose(dut.get_torques_output_port().Eval(context), expected)


def test_incline_from_a_pitch_map():
    """With a pitch map the controller reads the incline from the plant state: the same
    period as the pose-reading controller, on the same lean."""
    genome = Genome(**ACTIVE_NM, posture_gain=2.0, feedback_gain=1.5)
    pitch_map = np.zeros(NUM_STATES)
    pitch_map[[2, 3]] = (1.0, -1.0)
    dut = CpgController(params=controller_params(genome), neuromodulated=True, period=PERIOD,
                        substeps=2, initial_state=INITIAL_CPG_STATE,
                        num_plant_states=NUM_STATES, hip_position_indices=HIP_INDICES,
                        incline_body_index=1, roll_body_index=2,
                        num_velocities=NUM_VELOCITIES,
                        leg_velocity_indices=LEG_VELOCITIES, pitch_map=pitch_map)
    assert dut.get_body_poses_input_port() is None
    simulator = Simulator(dut)
    context = simulator.get_mutable_context()
    state = np.zeros(NUM_STATES)
    state[list(HIP_INDICES)] = (0.2, -0.1)
    state[[2, 3]] = (0.3, 0.2)  # base pitch 0.3, torso extended 0.2: a lean of 0.1 rad
    dut.get_plant_state_input_port().FixValue(context, state)
    simulator.AdvanceTo(PERIOD / 2)
    assert dut.get_incline_output_port().Eval(context)[0] == pytest.approx(0.1, abs=1e-12)
    expected = oracle_step(genome, INITIAL_CPG_STATE, hips=(0.2, -0.1), lean=0.1)
    np.testing.assert_allclose(dut.get_state(context), expected, rtol=0, atol=1e-5)


def test_bad_parameters():
    with pytest.raises(ValueError, match="period must be > 0"):
        CpgController(params=controller_params(Genome()), neuromodulated=True, period=0.0,
                      substeps=2, initial_state=INITIAL_CPG_STATE, num_plant_states=20,
                      hip_position_indices=HIP_INDICES, incline_body_index=1, roll_body_index=2,
                      num_velocities=NUM_VELOCITIES, leg_velocity_indices=LEG_VELOCITIES)
    with pytest.raises(ValueError, match="leg_velocity_indices"):
        CpgController(params=controller_params(Genome()), neuromodulated=True, period=PERIOD,
                      substeps=2, initial_state=INITIAL_CPG_STATE, num_plant_states=20,
                      hip_position_indices=HIP_INDICES, incline_body_index=1, roll_body_index=2,
                      num_velocities=NUM_VELOCITIES, leg_velocity_indices=((2, 4, 10),) * 2)
    with pytest.raises(ValueError, match="substeps"):
        make_dut(Genome(), substeps=0)
    with pytest.raises(ValueError, match="fused controller is discrete"):
        CpgBipedDiagram(controller_config=ControllerConfig(fused=True, discrete=False))
    with pytest.raises(ValueError, match="fused controller is discrete"):
        CpgBipedDiagram(controller_config=ControllerConfig(fused=True, use_cocontraction=True))
    dut = make_dut(Genome())
    with pytest.raises(TypeError, match="ControllerParams"):
        dut.set_params(dut.CreateDefaultContext(), controller_params(Genome()).cpg)


CASES = [
    ("neuromodulated", dict(kind="flat"), {}, TrialConfig(duration=3.0)),
    ("neuromodulated", dict(kind="slope", slope_deg=5.0), ACTIVE_NM,
     TrialConfig(duration=2.0, push=PushConfig(force=30.0, start=0.5, end=0.8))),
    ("neuromodulated", dict(kind="slope", slope_deg=-5.0), ACTIVE_NM,
     TrialConfig(duration=2.0, knockout=[1])),
    ("neuromodulated", dict(kind="slope", slope_deg=5.0), ACTIVE_NM,
     TrialConfig(duration=2.0, hip_default_weights=[3.5, -0.5])),
    ("monolithic", dict(kind="slope", slope_deg=-5.0), dict(signal=1, w_e=5.0, w_f=2.0),
     TrialConfig(duration=2.0)),
    # The incline neuron leaking and offset: its state is part of both controllers.
    ("neuromodulated", dict(kind="slope", slope_deg=5.0),
     ACTIVE_NM | dict(tau_incline=0.4, incline_offset=0.05), TrialConfig(duration=2.0)),
    # The neuron reading the ground incline: the ground sensor's state is in both too.
    ("neuromodulated", dict(kind="slope", slope_deg=-5.0),
     ACTIVE_NM | dict(incline_source=1, tau_incline=0.2), TrialConfig(duration=2.0)),
    # R3 and R4 on the knees' synapses: the up-slope NMs act there in both controllers.
    ("neuromodulated", dict(kind="slope", slope_deg=5.0),
     ACTIVE_NM | dict(incline_source=1, receptor_site_34=1, theta_nm4=-0.04),
     TrialConfig(duration=2.0)),
    # The hip feedback reading the thighs' angles to the vertical (frame 1), with a push.
    ("neuromodulated", dict(kind="slope", slope_deg=3.0), dict(hip_feedback_frame=1),
     TrialConfig(duration=2.0, push=PushConfig(force=-20.0, start=0.5, end=0.9))),
    # The stance feedback on (its gains), with a push: the feet's stance in both.
    ("neuromodulated", dict(kind="flat"),
     dict(stance_feedback=1, stance_hip=1.5, stance_knee=0.5, stance_ankle=1.0),
     TrialConfig(duration=2.0, push=PushConfig(force=20.0, start=0.5, end=0.9))),
    # And a negative gain, up a slope with a push back.
    ("neuromodulated", dict(kind="slope", slope_deg=2.0),
     dict(stance_feedback=1, stance_knee=-0.2),
     TrialConfig(duration=2.0, push=PushConfig(force=-20.0, start=0.5, end=0.9))),
    # The baseline's fixed hip feedback reading the ground through the same neuron.
    ("monolithic", dict(kind="slope", slope_deg=-5.0),
     dict(signal=-1, w_e=8.0, w_f=3.0, incline_source=1, tau_incline=0.2),
     TrialConfig(duration=2.0)),
]


def test_fused_equals_parts_bit_for_bit_in_3d_with_the_sway_feedback(example_genome):
    """The floating base, the study's torso axis, corner soles: the incline and the roll
    read from the bodies' poses in both, the roll acting on the hips and torso; and with the
    sway feedback off (the fused controller then does not read the roll, the parts do);
    the posture reflex goes to the hips in both (the rolling torso cannot pitch)."""
    robot = RobotConfig(base="floating", torso_axis="forward", sole_contacts="corners")
    genome = example_genome.replace(roll_hip=4.0, roll_torso=-3.0, stance_torso=2.0,
                                    posture_gain=2.0, w_hip_torso_same=1.5,
                                    w_hip_torso_cross=0.2, pitch_ankle=0.5,
                                    speed_lean=0.3, speed_set=0.2, heading_hip=-0.9)
    trial = TrialConfig(duration=1.5, push=PushConfig(force=15.0, start=0.3, end=0.6))
    built = [CpgBipedDiagram(robot=robot, controller_config=ControllerConfig(
        log_period=0.01, fused=fused)) for fused in (False, True)]
    assert [b.params_for(genome).incline_feedback.posture_site for b in built] == [1, 1]
    pitching = CpgBipedDiagram(robot=dataclasses.replace(robot, torso_axis="lateral"))
    assert pitching.params_for(genome).incline_feedback.posture_site == 0
    # The rolling torso's drive from the hips: the right hip's pairs swapped.
    values = genome.to_dict()
    np.testing.assert_array_equal(built[1].params_for(genome).cpg.weights,
                                  weight_matrix(values, ROLLING_TORSO_CONNECTIVITY))
    np.testing.assert_array_equal(pitching.params_for(genome).cpg.weights,
                                  weight_matrix(values, CONNECTIVITY))
    assert not np.array_equal(weight_matrix(values, CONNECTIVITY),
                              weight_matrix(values, ROLLING_TORSO_CONNECTIVITY))
    runners = [TrialRunner(b) for b in built]
    states = {}
    # 2: the feet's lateral load to the torso as well; pitch 1: the lean to the ankles,
    # 2: the excess speed in the lean
    # (speed_tau: the speed's mean, 0 none); roll 3: the heading to the hips as well
    for roll_feedback, pitch_feedback, speed_tau in ((3, 2, 0.3), (2, 2, 0.3), (2, 2, 0.0),
                                                     (2, 1, 0.0),
                                                     (2, 0, 0.0), (1, 0, 0.0), (0, 0, 0.0)):
        design = dict(roll_feedback=roll_feedback, pitch_feedback=pitch_feedback,
                      speed_tau=speed_tau)
        parts, fused = (runner.run(genome.replace(**design), trial) for runner in runners)
        assert fused.distance_m == parts.distance_m and fused.fell == parts.fell
        for name in parts.logs:
            np.testing.assert_array_equal(fused.logs[name], parts.logs[name], err_msg=name)
        states[roll_feedback, pitch_feedback, speed_tau] = fused.logs["cpg_state"]
    assert not np.array_equal(states[0, 0, 0.0], states[1, 0, 0.0])  # the sway acts
    assert not np.array_equal(states[1, 0, 0.0], states[2, 0, 0.0])  # and the load
    assert not np.array_equal(states[2, 0, 0.0], states[2, 1, 0.0])  # and the ankles' reflex
    assert not np.array_equal(states[2, 1, 0.0], states[2, 2, 0.0])  # the speed in the lean
    assert not np.array_equal(states[2, 2, 0.0], states[2, 2, 0.3])  # and its mean
    assert not np.array_equal(states[2, 2, 0.3], states[3, 2, 0.3])  # and the heading


@pytest.mark.parametrize("controller, terrain, genes, trial", CASES)
def test_fused_equals_parts_bit_for_bit(controller, terrain, genes, trial, example_genome):
    genome = example_genome.replace(**genes)
    results = []
    for fused in (False, True):
        built = CpgBipedDiagram(controller=controller, terrain=TerrainConfig(**terrain),
                                controller_config=ControllerConfig(log_period=0.01,
                                                                   fused=fused))
        results.append(TrialRunner(built).run(genome, trial))
    parts, fused = results
    assert fused.distance_m == parts.distance_m and fused.fell == parts.fell
    if genes.get("stance_feedback"):  # the feet stand and the gains act: not the walk without
        off = TrialRunner(built).run(genome.replace(stance_feedback=0), trial)
        assert not np.array_equal(off.logs["cpg_state"], fused.logs["cpg_state"])
    assert set(fused.logs) == set(parts.logs)
    for name in parts.logs:
        np.testing.assert_array_equal(fused.logs[name], parts.logs[name], err_msg=name)
    if set(ACTIVE_NM) <= set(genes):  # the case exercises the neuromodulators
        assert np.any(parts.logs["concentrations"] != 0)
    if genes.get("tau_incline"):  # the neuron's reading is not the incline
        assert np.all(parts.logs["incline_reading"] != parts.logs["incline"])
        assert math.isfinite(parts.distance_m)
    if genes.get("incline_source") == 1:  # it reads the ground: -+5 deg is +-0.087 rad
        np.testing.assert_allclose(parts.logs["incline_reading"],
                                   -np.radians(terrain["slope_deg"]), atol=np.radians(0.5))
    if genes.get("receptor_site_34") == 1:  # up the slope NM3 and NM4 move the knees' weights
        weights, c = parts.logs["weights"].T, parts.logs["concentrations"].T  # (time, value)
        g = genome
        for neuron, w_d, nm in ((2, g.wd_hip_ext, 0), (4, g.wd_hip_ext, 0),
                                (3, g.wd_hip_flex, 1), (5, g.wd_hip_flex, 1),
                                (6, g.wd_knee_ext, 2), (8, g.wd_knee_ext, 2),
                                (7, g.wd_knee_flex, 3), (9, g.wd_knee_flex, 3)):
            np.testing.assert_allclose(weights[:, neuron], w_d + c[:, nm], atol=1e-12)
        assert np.all(c[len(c) // 2:, 2:] == [genes["c_nm3"], genes["c_nm4"]])


def test_the_fused_update_computes_the_parts_in_the_descriptions_order():
    """One source for the wiring: the compiled update calls each part's kernel of
    controller.PARTS, in PARTS order (a part added to the description and not to the
    fused update, or computed out of order, fails here)."""
    import ast
    import inspect
    import textwrap
    from nmcpg_drake.systems import cpg_controller
    from nmcpg_drake.systems.controller import PARTS
    source = textwrap.dedent(inspect.getsource(cpg_controller._controller_update.py_func))
    computed = [part for part in PARTS if part.name in cpg_controller.COMPUTED]
    kernels = {part.kernel for part in computed if part.kernel}
    calls = sorted((node.lineno, node.func.id) for node in ast.walk(ast.parse(source))
                   if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                   and node.func.id in kernels)  # by line: ast.walk is breadth-first
    assert [name for _, name in calls] == [part.kernel for part in computed if part.kernel]
    assert cpg_controller.COMPUTED <= {part.name for part in PARTS}


class HipEcho(ParamsMixin, LeafSystem):
    """A trivial part of a test's own: the hip feedback of eqs 4-5 again, from the hip
    joints' angles in the plant state (so that with it the CPG feels its hips twice: the
    same as the genome's feedback gain doubled, in the hip angle's frame 0).

    Input ports: plant_state (nq + nv). Output ports: feedback (14, 1). Parameters: the
    genome's ``HipFeedbackParams`` (written by ``set_genome``, as the entry names them)."""

    def __init__(self, *, params, num_plant_states: int, hip_position_indices):
        super().__init__()
        self._declare_params(params)
        self._hip_q = np.asarray(hip_position_indices)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self.DeclareVectorOutputPort("feedback", NUM_NEURONS, self._calc_feedback)

    def _calc_feedback(self, context, output):
        angles = self._state_input.Eval(context)[self._hip_q]
        output.SetFromVector(hip_feedback(angles, self.get_params(context)))


def _make_hip_echo(c):
    return HipEcho(params=c.params.hip_feedback, num_plant_states=c.num_plant_states,
                   hip_position_indices=c.hip_position_indices)


@pytest.mark.parametrize("controller", ["neuromodulated", "monolithic"])
def test_a_part_added_by_one_entry_runs_in_both_controllers(controller, example_genome,
                                                            monkeypatch):
    """Adding a part is its module (here HipEcho) and one entry in controller.PARTS: the
    diagram of parts sums its feedback with the others', the fused controller runs it
    beside itself; the two stay bit-identical, and the part acts as its equations say (an
    echo of the hip feedback is the gain doubled, to rounding)."""
    from nmcpg_drake.systems import controller as description
    trial = TrialConfig(duration=1.0, push=PushConfig(force=15.0, start=0.3, end=0.6))
    genome = example_genome.replace(feedback_gain=1.2, hip_feedback_frame=0)

    def run(fused, genome=genome):
        built = CpgBipedDiagram(controller=controller, controller_config=ControllerConfig(
            log_period=0.01, fused=fused))
        return built, TrialRunner(built).run(genome, trial)

    without = run(True)[1]
    doubled = run(False, genome.replace(feedback_gain=2.4))[1]
    echo = description.Part("hip_echo", _make_hip_echo, params="hip_feedback",
                            inputs=(("plant_state", "plant.state"),), feedback=True)
    monkeypatch.setattr(description, "PARTS", description.PARTS + (echo,))
    (parts_diagram, parts), (fused_diagram, fused) = run(False), run(True)
    assert "hip_echo" in parts_diagram.systems and "hip_echo" in fused_diagram.systems
    assert parts_diagram.systems["feedback_sum"].num_input_ports() == 4
    for name in parts.logs:
        np.testing.assert_array_equal(fused.logs[name], parts.logs[name], err_msg=name)
    assert not np.allclose(fused.logs["cpg_state"], without.logs["cpg_state"])  # it acts
    np.testing.assert_allclose(parts.logs["cpg_state"], doubled.logs["cpg_state"],
                               rtol=1e-6, atol=1e-9)


def test_a_feedback_part_beside_the_fused_controller_comes_after_its_own(monkeypatch):
    """The fused controller sums its own terms first: a part beside it listed before them
    would be summed in another order (not bit-identical), so it is refused by name."""
    from nmcpg_drake.systems import controller as description
    echo = description.Part("hip_echo", _make_hip_echo,
                            inputs=(("plant_state", "plant.state"),), feedback=True)
    monkeypatch.setattr(description, "PARTS", (echo,) + description.PARTS)
    with pytest.raises(ValueError, match="sum's order"):
        CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0, fused=True))


@pytest.mark.parametrize("controller", ["neuromodulated", "monolithic"])
def test_the_parts_and_the_fused_controller_log_the_descriptions_signals(controller):
    """Both diagrams log the same signals by the same names (PARTS' logs), of the same
    sizes, and the diagram of parts holds exactly the description's systems."""
    from nmcpg_drake.systems.controller import parts_of
    parts = CpgBipedDiagram(controller=controller,
                            controller_config=ControllerConfig(log_period=0.0))
    fused = CpgBipedDiagram(controller=controller,
                            controller_config=ControllerConfig(log_period=0.0, fused=True))
    mine, theirs = parts.controller_handles.log_sources, fused.controller_handles.log_sources
    assert set(mine) == set(theirs) == {name for part in parts_of(
        controller, planar=True, cocontraction=False) for name, _, _ in part.logs}
    for name in mine:
        assert mine[name].size() == theirs[name].size(), name
    assert set(parts.controller_handles.systems) == {
        part.name for part in parts_of(controller, planar=True, cocontraction=False)}
