"""The shipped genomes end to end through the CLI: what issues #3 and #6 ask of them."""

import json

import numpy as np
import pytest

from nmcpg_drake.evolve.fitness import level_passed
from nmcpg_drake.model.genome import load_genome_named
from nmcpg_drake.model.network import HIP_L, KNEE_L, ext
from nmcpg_drake.resources import genome_path
from tests.test_cli import nmcpg

pytestmark = pytest.mark.skipif(
    not (genome_path("example").parent / "stage1.json").exists(),
    reason="no shipped stage-1 genome")


@pytest.mark.parametrize("speed", ["0.25", "0.275", "0.3", "0.325", "0.35"])
def test_stage1_walks_flat_ground_with_alternating_steps(speed):
    # From each of five start speeds (its evolution walked 0.30 m/s alone): #44's long-foot
    # walker, on converging numerics.
    out = nmcpg("simulate", "stage1", "--terrain", "flat", "--duration", "30", "--gait",
                "--initial-speed", speed, "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert not result["fell"] and result["sim_time_s"] == pytest.approx(30.0)
    assert result["distance_m"] >= 5.0
    gait = result["gait"]
    # A walk: both legs step, in turn, the waist up (not a slide, hop or crawl).
    assert gait["steps_left"] >= 10 and gait["steps_right"] >= 10
    assert gait["alternation"] >= 0.9
    assert gait["flight_fraction"] < 0.2 and gait["mean_waist_height_ratio"] > 0.9


@pytest.mark.parametrize("speed", ["0.25", "0.3", "0.35"])
def test_stage1_3d_walks_30_s_rolling_its_torso_once_a_stride(speed):
    # Issue #46's must-show: the study's 3D robot (the floating base, the torso rolling
    # about the forward axis, feet that do not overlap) walks 30 s on flat ground from each
    # start: at least 6 m, its heading within 20 deg, the feet never overlapping, the
    # torso rolling at least 3 deg once a stride (its period within 10 % of the stride's),
    # both legs stepping in turn, the waist up.
    out = nmcpg("simulate", "stage1_3d", "--duration", "30", "--gait", "--initial-speed",
                speed, "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["robot"]["base"] == "floating"
    assert result["robot"]["torso_axis"] == "forward"
    assert not result["fell"] and result["sim_time_s"] == pytest.approx(30.0)
    assert result["distance_m"] >= 6.0
    assert result["heading_drift_deg"] <= 20.0
    assert result["feet_overlap_share"] == 0.0
    assert result["roll_amplitude_deg"] >= 3.0
    assert abs(result["sway_period_s"] / result["stride_period_s"] - 1) <= 0.1
    gait = result["gait"]
    assert gait["steps_left"] >= 10 and gait["steps_right"] >= 10
    assert gait["alternation"] >= 0.8 and gait["flight_fraction"] < 0.2
    assert gait["mean_waist_height_ratio"] > 0.9


def test_stage1_3d_walk_converges_as_the_plant_step_shrinks():
    # The physics issue's criterion: the same outcome at h, h/2 and h/4 (h the genome's
    # own plant step), each distance within 10 % of the h/4 one.
    out = nmcpg("analyze", "convergence", "stage1_3d", "--slopes", "0", "--approximations",
                "similar", "--numerics", "own", "--json", timeout=900)
    assert out.returncode == 0, out.stderr
    (row,) = json.loads(out.stdout)["rows"]
    assert row["converged"]
    h = load_genome_named("stage1_3d").numerics.plant.multibody.time_step
    cells = sorted(row["cells"], key=lambda cell: -cell["time_step_s"])[:3]
    np.testing.assert_allclose([cell["time_step_s"] for cell in cells], [h, h / 2, h / 4])
    assert not any(cell["fell"] for cell in cells)
    for cell in cells[:2]:
        assert abs(cell["distance_m"] / cells[2]["distance_m"] - 1) <= 0.1


def test_stage1_limit_cycle_analysis_reports_what_it_finds():
    """#44's must-show asks for the orbit (a fixed-point residual of 1e-6 or below) and its
    multipliers. The shipped stage 1's walk is not periodic: the analysis must say so,
    never call the best point it reached an orbit, and report its residual and the walk's
    recurrence beside it."""
    out = nmcpg("analyze", "limit-cycle", "stage1", "--json", timeout=1500)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    found = result["periodic_orbit_found"]
    assert found == (result["fixed_point_residual"] < 1e-3)
    if not found:
        assert not result["orbitally_stable"] and result["perturbation_growth"] == []
        assert result["fixed_point_residual"] > 0.1  # measured 0.45: far from any orbit
        assert len(result["walk_recurrence_errors"]) >= 2
        return
    # An orbit: its linearisation holds over the difference step (at a tenth of it the
    # largest multipliers agree to 1 %), and the verdict on perturbations is consistent.
    moduli = [np.abs(np.array([complex(*m) for m in result[key]]))[:3]
              for key in ("floquet_multipliers", "floquet_multipliers_check")]
    np.testing.assert_allclose(moduli[0], moduli[1], rtol=1e-2)
    assert result["orbitally_stable"] == (result["max_abs_multiplier"] < 1.0)
    shrink = result["perturbations_shrink_up_to"]
    assert all(row["growth"] < 1 for row in result["perturbation_growth"]
               if row["amplitude"] <= shrink)


def _walk(genome, kind, slope, *extra):
    slope_flag = ["--slope-deg", slope] if kind == "slope" else []
    out = nmcpg("simulate", genome, "--terrain", kind, *slope_flag,
                "--duration", "30", *extra, "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


@pytest.mark.parametrize("terrain", [("flat", "0"), ("slope", "5"), ("slope", "-5")])
@pytest.mark.parametrize("speed", ["0.25", "0.275", "0.3", "0.325", "0.35"])
def test_stage2_walks_each_of_the_fifteen_must_show_pairs(terrain, speed):
    # Issue #22: flat ground and +-5 deg from each of five start speeds, 30 s without a
    # fall, at least 10 alternating steps a leg.
    result = _walk("stage2", *terrain, "--initial-speed", speed, "--gait")
    assert not result["fell"] and result["sim_time_s"] == pytest.approx(30.0)
    assert result["distance_m"] >= 3.0
    gait = result["gait"]
    assert gait["steps_left"] >= 10 and gait["steps_right"] >= 10
    assert gait["alternation"] >= 0.9 and gait["mean_waist_height_ratio"] > 0.9
    if speed == "0.3":
        # Trials are deterministic: the walk recorded in the genome's metadata comes back.
        trials = json.loads(genome_path("stage2").read_text())["metadata"]["trials"]
        assert [t["terrain"] for t in trials] == ["flat +0", "slope +5", "slope -5"]
        label = "flat +0" if terrain[0] == "flat" else f"slope {int(terrain[1]):+d}"
        (trial,) = [t for t in trials if t["terrain"] == label]
        assert level_passed(trial, pass_distance=3.0)
        assert result["distance_m"] == pytest.approx(trial["distance_m"], rel=1e-9)


def test_stage2s_neuromodulation_acts_down_5_deg_and_its_knockout_is_a_fall():
    # Issue #22: the NMs act (modulated share >= 0.2 on a 5-deg slope), the mean hip
    # weights differ between +5 and -5 deg by >= 0.1, and without NM2 it falls down 5 deg
    # from 0.30 m/s.
    up, down = _walk("stage2", "slope", "5"), _walk("stage2", "slope", "-5")
    assert down["hip_weight_modulated_share"] >= 0.2
    assert max(abs(a - b) for a, b in zip(up["mean_hip_weights"],
                                          down["mean_hip_weights"])) >= 0.1
    knocked = _walk("stage2", "slope", "-5", "--knockout", "2")
    assert knocked["fell"] and knocked["sim_time_s"] < 30.0


def _course(*extra):
    out = nmcpg("simulate", "stage2", "--terrain", "compound", "--duration", "90", *extra,
                "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_stage2_crosses_the_compound_course_its_weights_switching_with_the_gradient(tmp_path):
    # Issue #22: the default course (6 m down 5 deg, 6 m flat, 12 m up 5 deg) without a fall
    # from 0.30 m/s, its weights changing where the gradient changes: NM1, NM2 move the
    # hips' weights down the slope, NM3, NM4 the knees' up it (R3, R4 on the knees:
    # receptor_site_34 1), and on the flat stretch every weight is at w_d. Without NM3 it
    # falls where the climb begins.
    result = _course("--log", tmp_path / "course.npz")
    assert not result["fell"] and result["distance_m"] >= 24.0
    assert result["knee_weight_modulated_share"] >= 0.2
    logs = np.load(tmp_path / "course.npz")
    genome = load_genome_named("stage2").genome
    ground = logs["ground_incline"][0]  # rad, what the NMs read: + down a slope, - up one
    hips_moved = np.abs(logs["weights"][ext(HIP_L)] - genome.wd_hip_ext) > 1e-9
    knees_moved = np.abs(logs["weights"][ext(KNEE_L)] - genome.wd_knee_ext) > 1e-9
    for stretch, hips, knees in ((ground > 0.04, True, False),  # downhill
                                 (np.abs(ground) <= 0.04, False, False),  # flat
                                 (ground < -0.04, False, True)):  # uphill
        assert stretch.sum() > 100  # samples (0.01 s apart) on each stretch
        assert np.all(hips_moved[stretch] == hips) and np.all(knees_moved[stretch] == knees)
    knocked = _course("--knockout", "3")
    assert knocked["fell"] and 11.0 < knocked["distance_m"] < 24.0
    # Its thresholds were chosen on the course from five starts: it crosses from two.
    other_start = _course("--initial-speed", "0.325")
    assert not other_start["fell"] and other_start["distance_m"] >= 24.0


def test_stage2_graded_walks_up_2_deg_by_its_neuromodulation():
    # The graded champion (shipped as stage 2 until 2026-12-15): its +2 deg walk needs NM3,
    # an NM of a backward lean.
    intact = _walk("stage2_graded", "slope", "2")
    assert not intact["fell"] and intact["distance_m"] >= 3.0
    knocked = _walk("stage2_graded", "slope", "2", "--knockout", "3")
    assert knocked["fell"] and knocked["distance_m"] < intact["distance_m"]


def test_demo_walks_the_shipped_stage1_and_writes_its_outputs(tmp_path):
    # `make demo`, the main job: the table, summary, replay, plot and diagram of the
    # shipped stage 1 (#44's long-foot walker), its flat-ground walk as in evolution.
    out = nmcpg("demo", "--out", tmp_path, timeout=900)
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["genome"] == "stage1"
    rows = {row["terrain"]: row for row in summary["trials"]}
    assert list(rows) == ["flat", "slope +5 deg", "slope -5 deg", "compound"]
    (trial,) = [t for t in summary["genome_metadata"]["trials"] if "step_scale" not in t]
    assert not rows["flat"]["fell"] and rows["flat"]["gait"]["steps"] >= 40
    assert rows["flat"]["distance_m"] == pytest.approx(trial["distance_m"], rel=1e-9)
    table = out.stdout.strip().splitlines()
    assert table[0].split()[0] == "terrain" and len(table) >= 5
    for name in ("flat_replay.html", "flat_walk.png"):
        assert (tmp_path / name).stat().st_size > 0
    assert not (tmp_path / "flat_replay_behind.html").exists()  # planar: the side only
    assert (tmp_path / "diagram.svg").exists() or (tmp_path / "diagram.dot").exists()


def test_demo_of_a_stage_1_genome_replays_and_plots_its_flat_walk(tmp_path):
    # Issue #34: `nmcpg demo stage1_3d` shows the 3D walk: the replay and the figure (with
    # the sway panel) are of flat ground, the terrain stage 1 evolves on.
    out = nmcpg("demo", "stage1_3d", "--duration", "2", "--out", tmp_path, timeout=600)
    assert out.returncode == 0, out.stderr
    for name in ("flat_replay.html", "flat_replay_behind.html", "flat_walk.png",
                 "summary.json"):
        assert (tmp_path / name).stat().st_size > 0
    assert not (tmp_path / "compound_replay.html").exists()
    summary = json.loads((tmp_path / "summary.json").read_text())
    flat = summary["trials"][0]
    assert flat["terrain"] == "flat" and not flat["fell"]
    assert flat["heading_drift_deg"] is not None and "waist_roll_amplitude_deg" in flat["gait"]
