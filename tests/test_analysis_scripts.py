"""The analysis scripts end to end (short runs), and their bad-input handling."""

import json
import subprocess
import sys

import numpy as np
import pytest
from tests import REPO

ANALYSIS = REPO / "analysis"
SHIPPED = (ANALYSIS.parent / "models" / "genomes" / "stage1.json").exists()


def script(name, *args):
    return subprocess.run([sys.executable, str(ANALYSIS / f"{name}.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=600)


def _load_script(name):
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, ANALYSIS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_robustness_maps_short(tmp_path):
    out = script("robustness_maps", "--genomes", "stage1", "--slope-min", "0", "--slope-max",
                 "1", "--duration", "3", "--phases", "2", "--bisections", "1",
                 "--push-duration", "6", "--settle-time", "2", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "robustness_maps.json").read_text())
    assert [r["slope_deg"] for r in data["slopes"]["stage1"]] == [0.0, 1.0]
    rows = data["push_phase"]["rows"]
    assert [r["phase"] for r in rows] == [0.0, 0.5]
    assert all(r["largest_push_N"] in (0.0, 100.0, 200.0) for r in rows)  # one bisection
    assert (tmp_path / "robustness_slopes.png").exists()


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_incline_reading_short(tmp_path):
    # On the 0.10-m foot (stage 2's): the shipped stage 1 rocks its 0.36-m foot, which then
    # pitches up to 5 deg while the sensor counts it standing (research log, 2026-12-24).
    out = script("incline_reading", "--genome", "stage2", "--slopes", "0,5", "--duration", "2",
                 "--skip", "0.5", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "incline_reading.json").read_text())
    flat, up = data["slopes"]
    assert (flat["slope_deg"], up["slope_deg"]) == (0.0, 5.0)
    assert not flat["fell"] and -1.5 < flat["p5_rad"] <= flat["mean_rad"] <= flat["p95_rad"] < 1.5
    assert flat["samples"] == 151  # 0.5 to 2.0 s, both ends, at the 10-ms log
    # A standing foot's pitch: the slope (uphill reads negative), within half a degree.
    assert abs(flat["ground_min_rad"]) < 0.01 and abs(flat["ground_max_rad"]) < 0.01
    assert up["ground_min_rad"] == pytest.approx(-np.radians(5.0), abs=0.01)
    assert up["ground_max_rad"] == pytest.approx(-np.radians(5.0), abs=0.01)
    assert len(data["nm_thresholds_rad"]) == 4
    assert (tmp_path / "incline_reading.png").exists()
    out = script("incline_reading", "--slopes", "up", "--out", tmp_path)
    assert out.returncode == 2 and "comma-separated" in out.stderr


@pytest.mark.parametrize("name", ["flat_gait", "slope_gait", "compound_course", "knockout",
                                  "push_recovery", "robustness_maps", "incline_reading",
                                  "floquet_sensitivity", "modulation_reach", "gene_sweep",
                                  "start_posture", "knee_receptors", "swing_clearance"])
def test_bad_genome_exits_2(tmp_path, name):
    flag = "--genomes" if name in ("push_recovery", "robustness_maps") else "--genome"
    out = script(name, flag, tmp_path / "missing.json", "--out", tmp_path)
    assert out.returncode == 2
    assert "not found" in out.stderr and "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_knee_receptors_walks_each_pair_as_the_genome_with_those_concentrations(tmp_path):
    # Each grid pair is the genome with R3, R4 on the knees and those two concentrations:
    # its trials are that genome's (the same runner, deterministic), and c_NM3 = c_NM4 = 0
    # is the genome with no up-slope NM at all, wherever R3 and R4 sit.
    from nmcpg_drake.evolve.evaluation import trial_runner
    from nmcpg_drake.experiments import load, slope_terrain
    from nmcpg_drake.trial import TrialConfig
    out = script("knee_receptors", "--genome", "stage2", "--c3", "0,0.1", "--c4", "-0.1",
                 "--speeds", "0.3", "--duration", "3", "--course-duration", "3",
                 "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "knee_receptors.json").read_text())
    rows = {(r["c_nm3"], r["c_nm4"]): r for r in data["slopes"][0]["rows"]}
    assert set(rows) == {(0.0, -0.1), (0.1, -0.1)} and data["course_length_m"] == 24.0
    genome_file = load("stage2")
    runner = trial_runner("neuromodulated", slope_terrain(5.0), genome_file.robot, genome_file.numerics)
    for (c3, c4), row in rows.items():
        genome = genome_file.genome.replace(receptor_site_34=1, c_nm3=c3, c_nm4=c4)
        result = runner.run(genome, TrialConfig(duration=3.0))
        assert row["starts"][0]["distance_m"] == result.distance_m
        assert not row["course"]["crossed"]  # 3 s is not 24 m
    on_hips_off = runner.run(genome_file.genome.replace(receptor_site_34=0, c_nm3=0.0,
                                                        c_nm4=0.0), TrialConfig(duration=3.0))
    on_knees_off = runner.run(genome_file.genome.replace(receptor_site_34=1, c_nm3=0.0,
                                                         c_nm4=0.0), TrialConfig(duration=3.0))
    assert on_hips_off.distance_m == on_knees_off.distance_m
    assert (tmp_path / "knee_receptors.png").exists()
    out = script("knee_receptors", "--c3", "5", "--out", tmp_path)
    assert out.returncode == 2 and "c_nm3 = 5.0 is out of range" in out.stderr


def test_floquet_sensitivity_bad_gene_exits_2(tmp_path):
    out = script("floquet_sensitivity", "--genes", "tau_r,c_nm1", "--out", tmp_path)
    assert out.returncode == 2 and "not stage-1 genes: c_nm1" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_floquet_neighbours_move_one_grid_step():
    fs = _load_script("floquet_sensitivity")
    from nmcpg_drake.model.chromosome import decode, encode
    from nmcpg_drake.model.genome import Genome
    genome = Genome()
    rows = list(fs.neighbours(genome, ["tau_r", "feedback_gain"], 2))
    assert [(name, steps) for name, steps, _ in rows] == [
        ("tau_r", 2), ("tau_r", -2), ("feedback_gain", 2), ("feedback_gain", -2)]
    for name, steps, neighbour in rows:
        # The neighbour is on the GA's grid: encoding and decoding it gives it back.
        back = decode(encode(neighbour, [name]), [name], base=neighbour)
        assert getattr(back, name) == pytest.approx(getattr(neighbour, name), abs=1e-12)
        changed = [f for f in Genome.__dataclass_fields__
                   if getattr(neighbour, f) != getattr(genome, f)]
        assert changed == [name]


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_modulation_reach_short(tmp_path):
    out = script("modulation_reach", "--genome", "stage1", "--slopes", "5", "--levels", "2",
                 "--duration", "1", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "modulation_reach.json").read_text())
    w_d = data["default_weights"]
    # The receptors' reach: w_d + c, c in [-1.5, 4].
    assert data["ext_levels"] == pytest.approx([w_d["ext"] - 1.5, w_d["ext"] + 4.0])
    assert data["flex_levels"] == pytest.approx([w_d["flex"] - 1.5, w_d["flex"] + 4.0])
    (slope,) = data["slopes"]
    assert slope["slope_deg"] == 5.0 and slope["pairs"] == 4 and len(slope["rows"]) == 4
    # 1-s trials cannot go 3 m: none walks.
    assert slope["pairs_that_walk"] == 0
    assert {(r["w_ext"], r["w_flex"]) for r in slope["rows"]} == {
        (e, f) for e in data["ext_levels"] for f in data["flex_levels"]}
    assert (tmp_path / "modulation_reach.png").exists()
    for args, message in ((("--levels", "1"), "--levels must be >= 2"),
                          (("--span", "-0.1"), "--span must be >= 0"),
                          (("--centre", "0.2,0.9"), "needs --span > 0"),
                          (("--span", "0.2", "--centre", "0.2"), "two weights EXT,FLEX"),
                          (("--span", "0.2", "--centre", "9,0.5"), "outside the reach"),
                          # a slope list may start with a negative slope (no argparse error)
                          (("--slopes", "-4,-5", "--levels", "1"), "--levels must be >= 2"),
                          (("--slopes", "up"), "comma-separated"),
                          (("--speeds", "0.3,3"), "--speeds takes start speeds in [0, 2]")):
        out = script("modulation_reach", *args, "--out", tmp_path)
        assert out.returncode == 2 and message in out.stderr


def test_modulation_reach_grid_by_hand():
    reach = _load_script("modulation_reach")
    # The whole reach, [w_d - 1.5, w_d + 4], or a window about w_d clipped to it.
    np.testing.assert_allclose(reach.weight_levels(1.0, 3), [-0.5, 2.25, 5.0])
    np.testing.assert_allclose(reach.weight_levels(1.0, 3, 0.2), [0.8, 1.0, 1.2])
    np.testing.assert_allclose(reach.weight_levels(1.0, 2, 2.0), [-0.5, 3.0])
    np.testing.assert_allclose(reach.weight_levels(1.0, 3, 0.5, 4.8), [4.3, 4.65, 5.0])
    with pytest.raises(ValueError, match="outside the reach"):
        reach.weight_levels(1.0, 3, 0.5, 6.0)


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_modulation_reach_holds_the_weights_of_a_stage2_genome(tmp_path):
    """The NMs are knocked out, so a pair at the genome's own w_d walks as the genome with
    every NM knocked out, whatever the incline (stage2_graded's NMs do act on +2 deg)."""
    from nmcpg_drake.evolve.evaluation import trial_runner
    from nmcpg_drake.experiments import shipped, slope_terrain
    from nmcpg_drake.trial import TrialConfig
    out = script("modulation_reach", "--genome", "stage2_graded", "--slopes", "2",
                 "--levels", "3", "--span", "0.1", "--duration", "4", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "modulation_reach.json").read_text())
    assert data["span"] == 0.1
    w_d = data["default_weights"]
    assert data["ext_levels"] == pytest.approx([w_d["ext"] - 0.1, w_d["ext"], w_d["ext"] + 0.1])
    own = next(r for r in data["slopes"][0]["rows"]
               if r["w_ext"] == pytest.approx(w_d["ext"])
               and r["w_flex"] == pytest.approx(w_d["flex"]))
    genome_file = shipped("stage2_graded")
    terrain = slope_terrain(2.0)
    runner = trial_runner(genome_file.controller, terrain, genome_file.robot, genome_file.numerics)
    knocked = runner.run(genome_file.genome, TrialConfig(duration=4.0, knockout=[1, 2, 3, 4]))
    intact = runner.run(genome_file.genome, TrialConfig(duration=4.0))
    assert own["distance_m"] == pytest.approx(knocked.distance_m, abs=1e-9)
    assert own["time_s"] == pytest.approx(knocked.sim_time_s)
    assert knocked.distance_m != pytest.approx(intact.distance_m, abs=1e-3)


def test_gene_sweep_grid_and_margin_by_hand():
    gs = _load_script("gene_sweep")
    # Clipped to the range, the genome's value added, a grid value equal to it kept once.
    np.testing.assert_allclose(gs.sweep_values(0.5, 0.0, 2.0, 0.1, 3), [0.3, 0.5, 0.7])
    np.testing.assert_allclose(gs.sweep_values(0.05, 0.0, 2.0, 0.1, 3), [0.0, 0.05, 0.125,
                                                                         0.25])
    values = np.array([0.0, 0.1, 0.2, 0.3, 0.4])
    assert gs.margin(values, [False, True, True, True, True], 2) == pytest.approx(0.2)
    assert gs.margin(values, [True, True, True, False, True], 2) == pytest.approx(0.1)
    assert gs.margin(values, [True] * 5, 1) == pytest.approx(0.1)  # the grid's nearer end
    assert gs.margin(values, [True, True, False, True, True], 2) == 0.0


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_gene_sweep_short(tmp_path):
    out = script("gene_sweep", "--genome", "stage2", "--gene", "p_hip", "--points", "3",
                 "--span", "0.05", "--slopes", "0,2", "--duration", "1",
                 "--pass-distance", "0.2", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "gene_sweep.json").read_text())
    from nmcpg_drake.experiments import shipped, slope_terrain, walk
    from nmcpg_drake.model.genome import gene_range
    genome_file = shipped("stage2")
    value = genome_file.genome.p_hip
    assert data["value"] == value and value in data["values"]
    lo, hi = gene_range("p_hip")  # [0, 30] N m: a span of 0.05 is 1.5 N m, clipped to it
    np.testing.assert_allclose([data["values"][0], data["values"][-1]],
                               [max(lo, value - 1.5), min(hi, value + 1.5)])
    for slope in data["slopes"]:
        assert len(slope["rows"]) == len(data["values"])
        assert [r["value"] for r in slope["rows"]] == data["values"]
        assert slope["values_that_pass"] == sum(r["passed"] for r in slope["rows"])
        # The oracle: the genome's own row is the genome's own trial.
        _, result = walk(genome_file, terrain=slope_terrain(slope["slope_deg"]), duration=1.0)
        assert slope["own"]["distance_m"] == result.distance_m
        assert slope["own"]["passed"] == (not result.fell and result.distance_m >= 0.2)
    assert (tmp_path / "gene_sweep.png").exists()
    for args, message in ((("--gene", "wings"), "unknown gene 'wings'"),
                          (("--span", "0"), "--span must be in (0, 1]"),
                          (("--points", "1"), "--points must be >= 2")):
        out = script("gene_sweep", *args, "--out", tmp_path)
        assert out.returncode == 2 and message in out.stderr
        assert len(out.stderr.strip().splitlines()) == 1


def test_start_posture_short(tmp_path):
    out = script("start_posture", "--genome", "stage1", "--slopes", "0,-5", "--duration", "1",
                 "--run-up", "0.5", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "start_posture.json").read_text())
    flat, down = data["slopes"]
    # By hand: the rear shank leans 0.3 rad from the vertical, the front one 0.1 (thighs
    # +-0.2, knees bent 0.1), so on flat ground the rear sole is 0.47 m x (cos 0.1 - cos
    # 0.3) higher than the front one, which is placed 0.5 mm above the ground.
    expected = 0.5 + 1000 * 0.47 * (np.cos(0.1) - np.cos(0.3))
    np.testing.assert_allclose(flat["clearance_mm"], [0.5, expected], atol=1e-6)
    assert flat["stands_on"] == "left (front)"
    # Down 5 deg the ground under the front foot drops more than that: it stands on the rear.
    assert down["stands_on"] == "right (rear)" and down["clearance_mm"][1] == pytest.approx(0.5)
    assert set(flat) >= {"start", "run_up"}
    out = script("start_posture", "--run-up", "0", "--out", tmp_path)
    assert out.returncode == 2 and "--run-up must be > 0" in out.stderr


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_modulation_reach_from_several_starts_is_the_genomes_nm_walk(tmp_path):
    """Stage 2 reads the ground, so down 5 deg its NM1 and NM2 act from the first instant:
    the grid's pair at w_d + (c_NM1, c_NM2) walks as the genome itself, from each start; a
    pair walks only if it walks from every start."""
    from nmcpg_drake.evolve.evaluation import trial_runner
    from nmcpg_drake.experiments import shipped, slope_terrain
    from nmcpg_drake.trial import TrialConfig
    genome_file = shipped("stage2")
    g = genome_file.genome
    assert g.incline_source == 1 and g.tau_incline == 0.0
    centre = (g.wd_hip_ext + g.c_nm1, g.wd_hip_flex + g.c_nm2)
    out = script("modulation_reach", "--genome", "stage2", "--slopes", "-5", "--levels", "3",
                 "--span", "0.05", "--centre", f"{centre[0]!r},{centre[1]!r}",
                 "--speeds", "0.25,0.35", "--duration", "4", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "modulation_reach.json").read_text())
    assert data["speeds"] == [0.25, 0.35]
    rows = data["slopes"][0]["rows"]
    own = next(r for r in rows if r["w_ext"] == pytest.approx(centre[0])
               and r["w_flex"] == pytest.approx(centre[1]))
    runner = trial_runner(genome_file.controller, slope_terrain(-5.0),
                          genome_file.robot, genome_file.numerics)
    for start in own["starts"]:
        walked = runner.run(g, TrialConfig(duration=4.0, forward_velocity=start["speed"]))
        assert start["distance_m"] == walked.distance_m  # bit for bit
    for r in rows:
        assert r["time_s"] == min(s["time_s"] for s in r["starts"])
        assert r["starts_walked"] == sum(not s["fell"] and s["distance_m"] >= 3.0
                                         for s in r["starts"])
    assert data["slopes"][0]["pairs_that_walk"] == sum(r["starts_walked"] == 2 for r in rows)


def test_swing_clearance_reads_each_layouts_spheres_by_hand_and_end_to_end(tmp_path):
    """The swings of a force log by hand; the sole spheres' heights of a rigid, pitched
    robot against geometry (the heel-to-toe span times the sine of the pitch, whatever the
    layout); then the script on a walker: its swinging feet clear the ground on its own
    soles."""
    clearance = _load_script("swing_clearance")
    forces = np.array([[50, 0, 0, 0, 0, 0, 50, 0, 50, 0, 0],
                       [50, 50, 50, 50, 0.5, 0.5, 0.5, 50, 50, 50, 50]], dtype=float)
    assert clearance.swings(forces, 0.05) == [(0, 1, 6), (1, 4, 7)]  # one sample is no swing
    from nmcpg_drake.model.biped import RobotConfig, SOLE_LAYOUTS
    state = np.zeros((20, 2))
    state[1] = -1.2  # the planar base's y (down) and pitch: upright, then pitched 0.1 rad
    state[2, 1] = 0.1
    for layout in ("heel_toe", "long_quarter"):
        heights = clearance.sphere_heights(state, layout, RobotConfig())
        np.testing.assert_allclose(heights[0], heights[0, 0, 0], atol=1e-12)  # flat soles
        (heel, _), (toe, _) = SOLE_LAYOUTS[layout]
        np.testing.assert_allclose(np.abs(heights[1, :, -1] - heights[1, :, 0]),
                                   (toe - heel) * np.sin(0.1), rtol=1e-9)
    out = script("swing_clearance", "--genome", REPO / "tests/data/walker.json", "--layouts",
                 "corners,long_quarter", "--duration", "4", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "swing_clearance.json").read_text())
    assert data["own_layout"] == "corners" and not data["fell"] and data["swings"] >= 4
    own = data["layouts"]["corners"]
    assert own["median_least_height_m"] > 0.002 and len(own["least_heights_m"]) == data["swings"]
    assert sum(data["layouts"]["long_quarter"]["lowest_sphere_counts"]) == data["swings"]
    out = script("swing_clearance", "--layouts", "flat,long", "--out", tmp_path)
    assert out.returncode == 2 and "--layouts takes" in out.stderr


def test_step_pace_rows_and_trends_by_hand():
    sp = _load_script("step_pace")
    time = np.round(np.arange(0.0, 3.005, 0.01), 2)
    x = 0.2 * time + 0.05 * time ** 2  # the waist speeding up 0.1 m/s every second
    pitch = 1.0 + 2.0 * time  # leaning 2 deg/s more
    rows = sp.step_rows(time, [(0.5, 0), (1.0, 1), (1.5, 0), (2.0, 1)], x, pitch)
    assert [(r["time_s"], r["foot"]) for r in rows] == [(0.5, 0), (1.0, 1), (1.5, 0)]
    for r in rows:  # each interval 0.5 s, its samples t0, t0 + 0.01, ..., t0 + 0.49
        t0, t1 = r["time_s"], r["time_s"] + 0.5
        np.testing.assert_allclose(r["interval_s"], 0.5)
        np.testing.assert_allclose(r["advance_m"], 0.2 * 0.5 + 0.05 * (t1 ** 2 - t0 ** 2))
        np.testing.assert_allclose(r["speed_m_s"], 0.2 + 0.05 * (t0 + t1))
        np.testing.assert_allclose(r["pitch_deg"], 1.0 + 2.0 * (t0 + 0.245))
    trend = sp.trends(rows)
    np.testing.assert_allclose(trend["pitch_trend_deg_s"], 2.0)
    np.testing.assert_allclose(trend["speed_trend_m_s2"], 0.1)
    assert sp.trends(rows[:2]) == {"pitch_trend_deg_s": None, "speed_trend_m_s2": None}


@pytest.mark.skipif(not SHIPPED, reason="no shipped genomes")
def test_step_pace_short(tmp_path):
    out = script("step_pace", "--genome", "stage1_3d", "--speeds", "0.3", "--duration", "4",
                 "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    (start,) = json.loads((tmp_path / "step_pace.json").read_text())["starts"]
    rows = start["rows"]
    assert start["speed"] == 0.3 and not start["fell"] and len(rows) >= 5
    times = [r["time_s"] for r in rows]
    assert times == sorted(times) and {r["foot"] for r in rows} == {0, 1}
    np.testing.assert_allclose([r["interval_s"] for r in rows[:-1]], np.diff(times))
    assert 0 < sum(r["advance_m"] for r in rows) < start["distance_m"] + 0.1
    assert all(-30 < r["pitch_deg"] < 30 for r in rows)
    assert start["pitch_trend_deg_s"] is not None and start["speed_trend_m_s2"] is not None
    assert (tmp_path / "step_pace.png").exists()
    out = script("step_pace", "--speeds", "5", "--out", tmp_path)
    assert out.returncode == 2 and "--speeds takes start speeds" in out.stderr


def test_outcome_reads_a_floating_base_fall_where_the_waist_is():
    # On the floating base the state's first entry is the waist's quaternion's w, not x.
    from nmcpg_drake.experiments import load, outcome, walk
    from nmcpg_drake.model.terrain import TerrainConfig
    # runs/refine_3d_rock_restart's champion falls forward at 12.2 s from 0.30 m/s.
    built, result = walk(load(str(REPO / "runs" / "refine_3d_rock_restart" / "champion.json")),
                         terrain=TerrainConfig(kind="flat"), duration=13.0)
    report = outcome(result, built)
    assert report["fell"] and report["fall_x_m"] > 1.0  # w is within [-1, 1]
    np.testing.assert_allclose(report["fall_x_m"], result.logs["plant_state"][4, -1])
    assert report["fall_slope_deg"] == 0.0
