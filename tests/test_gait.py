"""Gait metrics on hand-made contact patterns."""

import numpy as np
import pytest

from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.gait import (WALK_MAX_FLIGHT_SHARE, WALK_MAX_STEP_M, WALK_MIN_STEP_M,
                              _close_gaps, dominant_period, gait_metrics, peak_phase,
                              step_census, stride_period, walk_credit)


@pytest.fixture(scope="module")
def built():
    return CpgBipedDiagram(controller_config=ControllerConfig(log_period=0.0))


def logs_for(pattern: str, built, dt=0.01, speed=0.5):
    """pattern: one character per sample: L, R, B (both) or . (none)."""
    n = len(pattern)
    t = np.arange(n) * dt
    forces = np.zeros((2, n))
    for k, c in enumerate(pattern):
        forces[0, k] = 50.0 if c in "LB" else 0.0
        forces[1, k] = 50.0 if c in "RB" else 0.0
    plant = built.biped.plant
    state = np.zeros((plant.num_multibody_states(), n))
    state[0] = speed * t  # waist moving forward at `speed`
    state[1] = -1.0  # waist 1 m up (the planar joint's y points down)
    return {"time": t, "foot_forces": forces, "plant_state": state}


def test_alternating_walk(built):
    stride = "L" * 30 + "B" * 5 + "R" * 30 + "B" * 5
    m = gait_metrics(logs_for(stride * 6, built), built, settle_time=0.0)
    assert m["steps"] == 11  # every touchdown after the first stance
    assert m["alternation"] == 1.0 and m["scuffs"] == 0
    assert m["flight_fraction"] == 0.0
    assert m["double_support_fraction"] == pytest.approx(10 / 70, abs=0.01)
    assert m["speed_mps"] == pytest.approx(0.5)


def test_chatter_is_closed_and_scuffs_are_not_steps(built):
    # Left stance with a 20-ms gap (chatter); the right foot scuffs for 30 ms mid-swing.
    stride = "L" * 10 + "." * 2 + "L" * 10 + "B" * 3 + "L" * 10 + "R" * 30 + "B" * 5
    m = gait_metrics(logs_for(stride * 5, built), built, settle_time=0.0)
    assert m["scuffs"] == 5
    assert (m["steps_left"], m["steps_right"]) == (4, 5)
    assert m["alternation"] == 1.0


def test_hopping_has_flight(built):
    hop = "B" * 20 + "." * 20
    m = gait_metrics(logs_for(hop * 5, built), built, settle_time=0.0)
    assert m["flight_fraction"] == pytest.approx(0.5, abs=0.03)


def test_close_gaps():
    t = np.arange(8) * 0.01
    on = np.array([1, 0, 0, 1, 1, 0, 0, 0], bool)
    np.testing.assert_array_equal(_close_gaps(on, t, 0.025), [1, 1, 1, 1, 1, 0, 0, 0])


def test_loaded_feet_that_move_with_the_waist_slide(built):
    # These logs have the legs rigid: every foot moves with the waist. Both feet loaded
    # with more than half the weight (50 N each of 88 N) all along: each slid the whole way.
    logs = logs_for("B" * 100, built)
    m = gait_metrics(logs, built, settle_time=0.0)
    assert m["loaded_slide_fraction"] == pytest.approx(2.0, rel=0.02)
    assert m["stance_foot_slip_mps"] == pytest.approx(0.5)
    # Lightly loaded feet (30 N each) are not counted as sliding under load.
    logs["foot_forces"][:] = 30.0
    m = gait_metrics(logs, built, settle_time=0.0)
    assert m["loaded_slide_fraction"] == 0.0


def test_recurrence_of_periodic_and_aperiodic_signals():
    from nmcpg_drake.gait import recurrence
    t = np.arange(0.0, 30.0, 0.02)
    period = 1.234
    q = np.vstack([np.sin(2 * np.pi * t / period), np.cos(4 * np.pi * t / period) + 0.3])
    p, lag = recurrence(t, q)
    assert p < 1e-4 and lag == pytest.approx(period, abs=1e-3)
    # Incommensurate frequencies never repeat within 3 s.
    q2 = np.vstack([np.sin(2 * np.pi * t / period), np.sin(2 * np.pi * t * np.sqrt(2) / 0.77)])
    assert recurrence(t, q2)[0] > 0.1
    # Too short a record: no verdict.
    p, lag = recurrence(t[:500], q[:, :500])
    assert p == 1.0 and np.isnan(lag)


def test_hip_weight_modulation_counts_the_time_a_hip_weight_is_off_its_default():
    from nmcpg_drake.experiments import shipped, slope_terrain, walk
    from nmcpg_drake.gait import hip_weight_modulation
    genome_file = shipped("stage2_graded")  # its NMs act early on +2 deg
    genome = genome_file.genome
    _, intact = walk(genome_file, terrain=slope_terrain(2.0), duration=6.0)
    _, knocked = walk(genome_file, terrain=slope_terrain(2.0), duration=6.0,
                      knockout=[1, 2, 3, 4])
    moved = hip_weight_modulation(intact.logs, genome, settle_time=0.0)
    still = hip_weight_modulation(knocked.logs, genome, settle_time=0.0)
    assert 0 < moved["hip_weight_modulated_share"] < 1
    assert moved["mean_hip_weights"][0] > genome.wd_hip_ext  # NM1-4 raise the extensor's
    assert still["hip_weight_modulated_share"] == 0.0
    np.testing.assert_allclose(still["mean_hip_weights"], [genome.wd_hip_ext, genome.wd_hip_flex])
    # By hand: the share is of the samples after settle_time at which a weight moved.
    weights = intact.logs["weights"]
    from nmcpg_drake.model.network import HIP_L, HIP_R, ext, flex
    rows = [ext(HIP_L), ext(HIP_R), flex(HIP_L), flex(HIP_R)]
    default = np.array([genome.wd_hip_ext] * 2 + [genome.wd_hip_flex] * 2)[:, None]
    keep = intact.logs["time"] >= 3.0
    expected = np.any(np.abs(weights[rows][:, keep] - default) > 1e-9, axis=0).mean()
    assert hip_weight_modulation(intact.logs, genome, settle_time=3.0)[
        "hip_weight_modulated_share"] == pytest.approx(expected)


def test_the_step_census_counts_a_patterns_steps_and_flight():
    """The unlogged census (clearances at the fall checks, < 0 in stance) on hand-made
    patterns: the same steps and flight as the logged metrics count."""
    dt = 0.02
    stride = "L" * 15 + "B" * 3 + "R" * 15 + "B" * 3
    hop = "B" * 10 + "." * 10
    one_foot = "L" * 10 + "." * 10  # a hop on the left foot, the right never down
    for pattern, steps, fewer, flight in ((stride * 5, 9, 4, 0.0), (hop * 6, 10, 5, 0.5),
                                          (one_foot * 6, 5, 0, 0.5)):
        t = np.arange(len(pattern)) * dt
        clear = np.array([[-1e-4 if c in foot + "B" else 0.01 for c in pattern]
                          for foot in "LR"])
        census = step_census(t, clear, 0.5 * t, settle_time=0.0)
        assert census["steps"] == steps
        assert census["fewer_foot_steps"] == fewer
        assert census["flight_share"] == pytest.approx(flight, abs=1e-12)
        assert census["step_length_m"] == pytest.approx(0.5 * t[-1] / steps)
    short = step_census(np.array([0.0, 0.5, 1.0]), np.zeros((2, 3)), np.zeros(3))
    assert short == {"flight_share": 1.0, "steps": 0, "fewer_foot_steps": 0,
                     "step_length_m": 0.0}


def test_the_stride_is_a_foots_touchdown_to_its_next_and_the_sway_its_period():
    """The stride of the census's pattern (36 checks of 0.02 s: 0.72 s a stride), and the
    period of a sampled sine (its frequency off the FFT's bins) with noise and a second,
    weaker harmonic: within 0.3 %."""
    dt = 0.02
    stride = "L" * 15 + "B" * 3 + "R" * 15 + "B" * 3
    t = np.arange(len(stride) * 8) * dt
    clear = np.array([[-1e-4 if c in foot + "B" else 0.01 for c in stride * 8]
                      for foot in "LR"])
    np.testing.assert_allclose(stride_period(t, clear), 36 * dt, rtol=1e-12)
    assert stride_period(t, np.full((2, len(t)), 0.01)) is None  # no touchdowns
    t = np.arange(0.0, 29.0, dt)
    rng = np.random.default_rng(3)
    sway = (0.1 * np.sin(2 * np.pi * t / 0.83 + 0.4) + 0.03 * np.sin(4 * np.pi * t / 0.83)
            + 0.01 * rng.standard_normal(len(t)))
    np.testing.assert_allclose(dominant_period(t, sway), 0.83, rtol=3e-3)
    assert dominant_period(t, np.ones_like(t)) is None


def test_walk_credit_by_hand():
    walk = {"flight_share": 0.05, "step_length_m": 0.4}
    assert walk_credit(walk) == 1.0
    assert walk_credit(dict(walk, flight_share=WALK_MAX_FLIGHT_SHARE)) == 1.0
    # Flight 0.325: half way from 0.15 to 0.5; steps 0.125 m: half way from 0.10 to 0.15 m.
    assert walk_credit(dict(walk, flight_share=0.325)) == pytest.approx(0.5)
    assert walk_credit(dict(walk, step_length_m=0.125)) == pytest.approx(0.5)
    assert walk_credit({"flight_share": 0.325, "step_length_m": 0.125}) == pytest.approx(0.25)
    # A shuffle (0.07-m steps, the 3D rolling torso's 30-s walks) earns nothing.
    assert walk_credit(dict(walk, step_length_m=0.07)) == 0.0
    assert walk_credit(dict(walk, step_length_m=WALK_MIN_STEP_M)) == 1.0
    assert walk_credit(dict(walk, flight_share=0.6)) == 0.0
    assert walk_credit({"failed": True}) == 0.0
    # A skate: 2.3 m in 30 s on two touchdowns (1.07-m "steps", the feet chattering under
    # 60-ms lifts and sliding while loaded): no walk, however little it flies.
    assert walk_credit(dict(walk, step_length_m=WALK_MAX_STEP_M)) == 1.0
    assert walk_credit(dict(walk, step_length_m=1.07)) == 0.0


def test_an_unlogged_trials_census_matches_its_logged_gait():
    """The oracle: the logged walk's contact forces (gait_metrics, 100 Hz) against the
    census the same trial makes from its fall checks alone (50 Hz)."""
    from nmcpg_drake.experiments import load, walk
    from nmcpg_drake.model.terrain import slope_terrain
    built, result = walk(load("stage2"), terrain=slope_terrain(0.0), duration=12.0)
    logged = gait_metrics(result.logs, built)
    assert result.steps == pytest.approx(logged["steps"], abs=1)
    assert result.fewer_foot_steps == pytest.approx(
        min(logged["steps_left"], logged["steps_right"]), abs=1)
    assert result.fewer_foot_steps >= 6  # 11 s of alternating steps (7 here)
    assert result.flight_share == pytest.approx(logged["flight_fraction"], abs=0.01)
    assert result.step_length_m > WALK_MIN_STEP_M


def test_the_peak_phase_of_a_signal_in_a_stride_by_hand():
    """A sine of the stride's period peaking a quarter of the way through each 1.2-s
    stride: 90 deg; the circular mean wraps (strides peaking at 350 and 10 deg: 0)."""
    t = np.arange(0.0, 12.0, 0.001)
    touchdowns = np.arange(0.5, 11.0, 1.2)
    signal = np.cos(2 * np.pi * (t - 0.5 - 0.3) / 1.2)
    assert peak_phase(t, signal, touchdowns) == pytest.approx(90.0, abs=0.5)
    wrapped = np.where((t // 1.0) % 2 == 0, np.cos(2 * np.pi * (t - 0.9722)),
                       np.cos(2 * np.pi * (t - 0.0278)))
    assert min(peak_phase(t, wrapped, np.arange(0.0, 11.0)) % 360.0,
               360.0 - peak_phase(t, wrapped, np.arange(0.0, 11.0)) % 360.0) < 0.5
    assert peak_phase(t, signal, np.array([0.5])) is None
