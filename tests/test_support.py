"""The rigid-posture probe (nmcpg_drake/support.py) against the statics of a rigid body.

Oracles: the static tipping bound (tan(theta) = r / h_c: a body on a slope it cannot stand
past, whatever its contact), a full scan of the grid (the bisection assumes standing is
monotone in the push), and the lever arm (a longer heel carries a larger backward push).
"""

import dataclasses
import math

import numpy as np
import pytest

from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.numerics import PlantConfig
from nmcpg_drake.model.terrain import Terrain, slope_terrain
from nmcpg_drake.support import (UNLOADED_N, RigidStance, SupportConfig, _grid_capacity,
                                 one_foot_reach, support_capacity, text, torso_rocking)


@pytest.fixture(scope="module")
def capacities():
    return {sole: support_capacity(RobotConfig(sole_contacts=sole), PlantConfig())
            for sole in ("heel_toe", "long_quarter")}


def test_slope_capacity_never_passes_the_static_tipping_bound(capacities):
    for sole, dut in capacities.items():
        step = dut["probe"]["slope_step"]
        for key in ("slope_up_deg", "slope_down_deg"):
            assert 0.0 < dut[key] <= dut["bound"][key] + step, (sole, key, dut)


def test_static_bound_is_the_lever_arm_over_the_height(capacities):
    for dut in capacities.values():
        bound = dut["bound"]
        weight = bound["mass_kg"] * 9.81
        assert bound["push_backward_n"] == pytest.approx(
            weight * bound["heel_reach_m"] / bound["push_height_m"])
        # The robot's 1-kg feet are part of its mass: 7 links of the URDF plus two feet.
        assert 5.0 < bound["mass_kg"] < 30.0


def test_the_long_quarter_foot_carries_three_times_the_backward_push(capacities):
    short, long_ = capacities["heel_toe"], capacities["long_quarter"]
    assert long_["bound"]["heel_reach_m"] > 2.5 * short["bound"]["heel_reach_m"]
    assert long_["push_backward_n"] >= 3.0 * short["push_backward_n"] > 0.0
    # Its toe is longer still (the ankle a quarter of the foot from the heel).
    assert long_["push_forward_n"] > long_["push_backward_n"]
    assert long_["slope_down_deg"] > long_["slope_up_deg"]
    assert "long_quarter" in text(long_) and "static bound" in text(long_)


def test_bisection_finds_what_a_full_scan_finds():
    config = SupportConfig(force_step=0.5, max_force=6.0)
    dut = RigidStance(RobotConfig(), PlantConfig(), Terrain.from_config(slope_terrain(0.0)), config)
    grid = [0.5 * k for k in range(1, 13)]
    scan = [dut.stands(force=-f) for f in grid]
    # Monotone on this grid: stands up to some push, then falls at every larger one.
    first_fall = scan.index(False)
    assert all(scan[:first_fall]) and not any(scan[first_fall:])
    scanned = grid[first_fall - 1] if first_fall else 0.0
    assert _grid_capacity(lambda f: dut.stands(force=-f), 0.5, 6.0) == scanned
    assert scanned > 0.0


def test_grid_capacity_edges():
    assert _grid_capacity(lambda v: True, 0.5, 3.0) == 3.0
    assert _grid_capacity(lambda v: False, 0.5, 3.0) == 0.0
    assert _grid_capacity(lambda v: v <= 1.26, 0.25, 3.0) == 1.25


@pytest.mark.parametrize("field, value", [("force_step", 0.0), ("max_slope", 40.0),
                                          ("kp", -1.0), ("fall_height_ratio", 1.5)])
def test_bad_probe_settings_raise_naming_the_field(field, value):
    config = dataclasses.replace(SupportConfig(), **{field: value})
    with pytest.raises(ValueError, match=field):
        support_capacity(RobotConfig(), PlantConfig(), config=config)


def test_the_rolling_torso_reach_is_the_torso_share_of_the_mass_times_its_lever():
    """The legs pitch only, so the torso's roll alone moves the weight sideways: the centre
    of mass goes (m_torso / M) l sin(roll) out (l: the torso's centre 0.28 m above its
    joint, the URDF's), which at the joint's 0.8-rad limit falls short of the long foot's
    inner contact (0.09 m hip, 0.05 m half width, spheres 0.01 m in: 0.05 m) and reaches
    the 0.10-m-wide corners' (0.07-m spheres: 0.02 m) at asin(0.02 / ((m_torso / M) l))."""
    long_ = one_foot_reach(RobotConfig(sole_contacts="long_quarter_corners",
                                       torso_axis="forward"))
    lever = (2.0 / (7.0 + 2 * 1.0)) * 0.28  # torso 2 kg of 9: six links, the waist, two feet
    np.testing.assert_allclose(long_["com_reach_m"], lever * math.sin(0.8), rtol=1e-9)
    np.testing.assert_allclose(long_["inner_contact_m"], 0.05, atol=1e-12)
    np.testing.assert_allclose(long_["torso_limit_deg"], math.degrees(0.8))
    assert long_["torso_roll_needed_deg"] is None
    # What is short must come from the whole body tipping about the sole's inner contact:
    # atan(0.05 m / h) with the torso upright, atan(the 5.4 mm left / h) at its limit.
    assert 0.55 < long_["com_height_m"] < 0.75
    np.testing.assert_allclose(long_["body_roll_needed_deg"],
                               math.degrees(math.atan(0.05 / long_["com_height_m"])), rtol=1e-9)
    assert 0.0 < long_["body_roll_needed_at_limit_deg"] < 0.15 * long_["body_roll_needed_deg"]
    corners = one_foot_reach(RobotConfig(sole_contacts="corners", torso_axis="forward"))
    assert corners["torso_roll_needed_deg"] == pytest.approx(
        math.degrees(math.asin(0.02 / lever)), abs=0.1)
    # Feet that overlap the midline carry the weight with no roll at all.
    wide = one_foot_reach(RobotConfig(sole_contacts="wide_corners", torso_axis="forward"))
    assert wide["inner_contact_m"] < 0 and wide["torso_roll_needed_deg"] == 0.0
    with pytest.raises(ValueError, match="rolling torso"):
        one_foot_reach(RobotConfig(sole_contacts="corners"))


def test_the_probe_of_the_rolling_torso_reports_its_one_foot_reach():
    config = SupportConfig(force_step=5.0, max_force=10.0, slope_step=5.0, max_slope=10.0,
                           after=1.0)
    dut = support_capacity(RobotConfig(sole_contacts="long_quarter_corners",
                                       torso_axis="forward"), PlantConfig(), config=config)
    assert dut["one_foot"]["torso_roll_needed_deg"] is None
    assert "cannot stand on one foot at rest" in text(dut)
    assert len(dut["rocking"]["rows"]) == 20 and "rocking: the torso rolled" in text(dut)
    pitching = support_capacity(RobotConfig(), PlantConfig(), config=config)
    assert "one_foot" not in pitching and "rocking" not in pitching


def test_a_slow_torso_roll_unloads_no_foot_and_a_quick_one_rocks_the_body():
    """The statics of compliant soles: the broad corners' four contact lines (0.02 and 0.16
    m each side of the midline, springs alike) carry a rigid body of weight W whose centre
    of mass is c out with W (1/2 - c (y_in + y_out) / sum y^2) on the far foot, so it is
    unloaded only from c = sum y^2 / (2 (y_in + y_out)) = 0.144 m, beyond the torso's
    0.0446-m reach: a slow roll (3 s) unloads nothing up to the joint's limit. Quicker,
    at the body's rocking, 10 deg every 0.6 s lifts each foot in turn."""
    robot = RobotConfig(sole_contacts="long_quarter_broad_corners", torso_axis="forward")
    lines = np.array([0.02, 0.16, -0.02, -0.16])
    onset = np.sum(lines ** 2) / (2 * (0.02 + 0.16))
    assert onset == pytest.approx(0.1444, abs=1e-4)
    assert onset > 3 * one_foot_reach(robot)["com_reach_m"]
    rows = torso_rocking(robot, PlantConfig(), amplitudes_deg=(10.0, 45.0),
                         periods_s=(3.0, 0.6))["rows"]
    slow = [row for row in rows if row["period_s"] == 3.0]
    assert all(row["fell_s"] is None and row["unloaded_share"] == [0.0, 0.0]
               and row["waist_roll_deg"] < 0.5 for row in slow)
    quick = next(row for row in rows if row["period_s"] == 0.6
                 and row["amplitude_deg"] == 10.0)
    assert quick["fell_s"] is None and quick["waist_roll_deg"] > 2.0
    assert min(quick["unloaded_share"]) > 0.3 and min(quick["longest_unloaded_s"]) > 0.2
    assert UNLOADED_N == 5.0
    with pytest.raises(ValueError, match="rolling torso"):
        torso_rocking(RobotConfig(), PlantConfig())
