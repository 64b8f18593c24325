"""The shipped genomes end to end through the CLI: what issues #3 and #6 ask of them."""

import json

import numpy as np
import pytest

from nmcpg_drake.evaluation import level_passed
from nmcpg_drake.resources import genome_path
from tests.test_cli import nmcpg

pytestmark = pytest.mark.skipif(
    not (genome_path("example").parent / "stage1.json").exists(),
    reason="no shipped stage-1 genome")


def test_stage1_walks_flat_ground_with_alternating_steps():
    out = nmcpg("simulate", "stage1", "--terrain", "flat", "--duration", "30", "--gait",
                "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert not result["fell"] and result["sim_time_s"] == pytest.approx(30.0)
    assert result["distance_m"] >= 5.0
    gait = result["gait"]
    # A walk: both legs step, in turn, the waist up (not a slide, hop or crawl).
    assert gait["steps_left"] >= 10 and gait["steps_right"] >= 10
    assert gait["alternation"] >= 0.9
    assert gait["flight_fraction"] < 0.2 and gait["mean_waist_height_ratio"] > 0.9


def test_stage1_gait_is_a_periodic_orbit():
    out = nmcpg("analyze", "limit-cycle", "stage1", "--json", timeout=1500)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["fixed_point_residual"] < 1e-3
    assert result["periodic_orbit_found"] and result["orbit_is_the_walk"]
    # The linearisation holds over the difference step: at a tenth of it, the largest
    # multipliers agree to 1 %.
    moduli = [np.abs(np.array([complex(*m) for m in result[key]]))[:3]
              for key in ("floquet_multipliers", "floquet_multipliers_check")]
    np.testing.assert_allclose(moduli[0], moduli[1], rtol=1e-2)
    assert result["orbitally_stable"] == (result["max_abs_multiplier"] < 1.0)
    # Perturbations of the orbit were followed, and the verdict on them is consistent.
    growth = result["perturbation_growth"]
    assert [row["amplitude"] for row in growth] == [1e-6, 1e-5, 1e-4, 1e-3]
    shrink = result["perturbations_shrink_up_to"]
    assert all(row["growth"] < 1 for row in growth if row["amplitude"] <= shrink)


def test_stage2_walks_flat_ground_and_the_levels_it_passed_in_evolution():
    # The shipped stage 2 is a graded-fitness champion: its metadata lists the levels it
    # walked, in order, the last one its first failure. Each passed level is re-walked
    # through the CLI: 30 s without a fall, at least 3 m (the must-show's bar), and the
    # same distance as in evolution (trials are deterministic).
    document = json.loads(genome_path("stage2").read_text())
    trials = document["metadata"]["trials"]
    assert trials[0]["terrain"] == "flat +0"
    passed = [t for t in trials if level_passed(t, pass_distance=3.0)]
    assert passed, "the shipped stage 2 walks no level"
    for trial in passed:
        kind, slope = trial["terrain"].split()
        out = nmcpg("simulate", "stage2", "--terrain", kind, "--slope-deg", slope,
                    "--duration", "30", "--json")
        assert out.returncode == 0, out.stderr
        result = json.loads(out.stdout)
        assert not result["fell"] and result["sim_time_s"] == pytest.approx(30.0)
        assert result["distance_m"] >= 3.0
        assert result["distance_m"] == pytest.approx(trial["distance_m"], rel=1e-9)
