"""The nmcpg command end to end, in a subprocess, as a user runs it."""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from nmcpg_drake.evolve.fitness import trial_score
from nmcpg_drake.resources import genome_path
from tests import REPO

KEYS = {"distance_m", "fell", "fall_time_s", "min_waist_height_ratio", "sim_time_s",
        "wall_time_s", "real_time_factor"}


def nmcpg(*args, cwd=None, env=None, timeout=600):
    return subprocess.run([sys.executable, "-m", "nmcpg_drake.cli", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout)


@pytest.mark.parametrize("terrain", [["--terrain", "flat"], ["--terrain", "slope", "--slope-deg", "-5"],
                                     ["--terrain", "compound"]])
def test_simulate_json(tmp_path, terrain):
    # From another working directory: resources are found relative to the package.
    out = nmcpg("simulate", genome_path("example"), *terrain, "--duration", "1.5", "--json",
                cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert KEYS <= set(summary)
    assert summary["sim_time_s"] == pytest.approx(1.5) or summary["fell"]
    assert summary["real_time_factor"] > 0


def test_simulate_by_name_with_log_push_knockout_and_replay(tmp_path):
    log = tmp_path / "run.npz"
    html = tmp_path / "replay.html"
    out = nmcpg("simulate", "example", "--duration", "1", "--push-force", "20",
                "--push-start", "0.2", "--push-end", "0.5", "--knockout", "1", "3",
                "--log", log, "--meshcat-html", html, "--gait", "--json", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert summary["knockout"] == [1, 3] and "gait" in summary
    import numpy as np
    data = np.load(log)
    assert data["plant_state"].shape[0] == 20 and len(data["time"]) == 101
    text = html.read_text()
    assert "<html" in text.lower() and len(text) > 10_000


@pytest.mark.skipif(shutil.which("dot") is None and not os.environ.get("CI"),
                    reason="Graphviz is not installed (make test installs it where it can)")
def test_diagram_svg_names_every_leaf_system(tmp_path):
    out = nmcpg("diagram", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    svg = (tmp_path / "diagram.svg").read_text()
    for name in ("MatsuokaCpg", "HipFeedback", "InclineSensor", "NeuromodulatorDiffuser",
                 "ReceptorSynapses", "AntagonisticActuator"):
        assert name in svg


def test_diagram_without_graphviz_writes_dot(tmp_path):
    env = dict(os.environ, PATH=str(tmp_path))  # no `dot` on this PATH
    out = nmcpg("diagram", "--out", tmp_path, env=env)
    assert out.returncode == 0, out.stderr
    assert "not found" in out.stdout
    assert "MatsuokaCpg" in (tmp_path / "diagram.dot").read_text()


def test_a_genome_recorded_on_the_floating_base_walks_on_it_unless_told(tmp_path):
    """The base is in a genome file's numerics record: simulate walks the file's own (3D
    here, with its roll, heading and sideways drift), and --base overrides it."""
    from nmcpg_drake.model.biped import RobotConfig
    from nmcpg_drake.model.genome import load_genome, save_genome
    from nmcpg_drake.model.numerics import Numerics
    example = load_genome(genome_path("example"))
    floating = RobotConfig(base="floating", sole_contacts="corners", torso_axis="forward")
    path = tmp_path / "g3d.json"
    save_genome(path, example.genome, metadata={"robot": floating.record(),
                                                "numerics": Numerics().record()})
    out = nmcpg("simulate", path, "--duration", "0.5", "--json")
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert summary["robot"]["base"] == "floating"
    assert summary["numerics"] == Numerics().record()
    assert summary["roll_amplitude_deg"] is not None
    assert summary["heading_drift_deg"] is not None and summary["lateral_drift_m"] is not None
    out = nmcpg("simulate", path, "--duration", "0.5", "--json", "--base", "planar")
    summary = json.loads(out.stdout)
    assert summary["robot"]["base"] == "planar" and summary["roll_amplitude_deg"] is None


def test_simulate_compound_segments(tmp_path):
    # 1 m of flat ground, then 5 deg uphill: the course given is the course walked.
    out = nmcpg("simulate", genome_path("example"), "--terrain", "compound", "--segments",
                "1:0,20:5", "--duration", "1", "--json")
    assert out.returncode == 0, out.stderr
    summary = json.loads(out.stdout)
    assert summary["segments"] == [[1.0, 0.0], [20.0, 5.0]]
    assert summary["terrain"] == "compound" and summary["sim_time_s"] > 0


def run_one_then_resume(common, count_flag, run):
    """Runs ``common`` for 1 generation / iteration, checks that the folder is then refused
    without --resume, resumes to 2 and returns the champion's document."""
    out = nmcpg(*common, count_flag, "1")
    assert out.returncode == 0, out.stderr
    assert "best fitness" in out.stdout
    assert {p.name for p in run.iterdir()} >= {"history.csv", "checkpoint.json", "champion.json"}
    out = nmcpg(*common, count_flag, "2")  # the folder holds a run: refuse
    assert out.returncode == 2 and "--resume" in out.stderr
    out = nmcpg(*common, count_flag, "2", "--resume")
    assert out.returncode == 0, out.stderr
    assert len((run / "history.csv").read_text().splitlines()) == 3
    return json.loads((run / "champion.json").read_text())


def test_evolve_resume_and_plot_history(tmp_path):
    run = tmp_path / "run"
    common = ["evolve", "--stage", "1", "--population", "4", "--seed", "3", "--duration", "1",
              "--workers", "1", "--no-progress", "--out", run]
    champion = run_one_then_resume(common, "--generations", run)
    assert champion["metadata"]["command"].startswith("nmcpg evolve --stage 1")
    out = nmcpg("plot-history", f"stage1={run}", f"stage1={run}", "--out", tmp_path / "h")
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "h" / "history.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = nmcpg("plot-history", tmp_path / "nothing", "--out", tmp_path / "h")
    assert out.returncode == 2 and "history not found" in out.stderr


def test_refine_end_to_end_and_resume(tmp_path):
    run = tmp_path / "run"
    config = tmp_path / "levels.yaml"
    config.write_text("numerics: start\nfitness:\n"
                      "  scenarios: [{slope_deg: -5.0}, {slope_deg: 0.0}]\n"
                      "  score: level\n"
                      "  aggregate: product\n"
                      "  time_share: 0.5\n")
    common = ["refine", "stage2", "--config", config, "--popsize", "4", "--seed", "3",
              "--duration", "1", "--workers", "1", "--no-progress", "--out", run]
    champion = run_one_then_resume(common, "--iterations", run)
    assert champion["metadata"]["command"].startswith("nmcpg refine stage2")
    trials = champion["metadata"]["trials"]
    assert [t["terrain"] for t in trials] == ["slope -5", "flat +0"]
    # The product: the fitness is the two levels' scores multiplied (time share 0.5).
    assert champion["metadata"]["fitness"] == pytest.approx(math.prod(
        trial_score(t["distance_m"], t["sim_time_s"], 1.0, 3.0, 0.5) for t in trials))
    out = nmcpg("simulate", run / "champion.json", "--duration", "1", "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["distance_m"] == pytest.approx(
        champion["metadata"]["trials"][1]["distance_m"], abs=0)
    # A gene set retired (the feedback gains alone, "feedback"): one line, exit 2, no run.
    out = nmcpg(*common[:-1], tmp_path / "none", "--genes", "feedback")
    assert out.returncode == 2 and "invalid choice: 'feedback'" in out.stderr, out.stderr
    assert not (tmp_path / "none" / "checkpoint.json").exists()


def test_analyze_limit_cycle_bad_input(tmp_path):
    out = nmcpg("analyze", "limit-cycle", genome_path("example"), "--terrain", "slope")
    assert out.returncode == 2 and "--terrain is retired" in out.stderr
    out = nmcpg("analyze", "limit-cycle", tmp_path / "none.json")
    assert out.returncode == 2 and "genome file not found" in out.stderr
    out = nmcpg("analyze", "limit-cycle", "stage1", "--secant-steps", "-1")
    assert out.returncode == 2 and "--secant-steps: must be in [0, 10000]" in out.stderr


@pytest.mark.skipif(not (genome_path("example").parent / "stage1.json").exists(),
                    reason="no shipped stage-1 genome")
def test_analyze_limit_cycle_json(tmp_path):
    out = nmcpg("analyze", "limit-cycle", "stage1", "--settle-time", "6", "--iterations", "2",
                "--secant-steps", "0", "--newton-steps", "0", "--json", "--figures", tmp_path)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    for key in ("period_s", "step_length_m", "speed_mps", "fixed_point_residual",
                "floquet_multipliers", "max_abs_multiplier", "orbitally_stable",
                "periodic_orbit_found", "orbit_is_the_walk"):
        assert key in result
    # Two iterations and no refinement find no fixed point: the verdict must not be
    # "stable".
    assert result["fixed_point_residual"] > 1e-3
    assert not result["periodic_orbit_found"] and not result["orbitally_stable"]
    assert 0.2 < result["period_s"] < 3.0
    assert all(len(m) == 2 for m in result["floquet_multipliers"])
    assert len(result["floquet_multipliers"]) == result["state_size"] - 1
    assert len(result["figures"]) == 3 and all(Path(p).exists() for p in result["figures"])


def test_evolve_from_yaml_config_with_override(tmp_path):
    config = tmp_path / "evo.yaml"
    config.write_text('stage: "1"\npopulation: 4\ngenerations: 1\nduration: 1.0\nseed: 5\n'
                      "numerics: chosen\n")
    out = nmcpg("evolve", "--config", config, "--seed", "6", "--workers", "1", "--no-progress",
                "--out", tmp_path / "run")
    assert out.returncode == 0, out.stderr
    saved = json.loads((tmp_path / "run" / "checkpoint.json").read_text())["config"]
    assert saved["population"] == 4 and saved["seed"] == 6 and saved["duration"] == 1.0
    config.write_text("population: [not a number]\n")
    out = nmcpg("evolve", "--config", config, "--out", tmp_path / "bad")
    assert out.returncode == 2 and "bad config file" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_shipped_study_config_loads():
    from nmcpg_drake.evolve.evolution import EvolutionConfig
    from nmcpg_drake.model.numerics import Numerics
    from nmcpg_drake.typed_config import load_typed_config
    path = REPO / "configs" / "stage1_study.yaml"
    config = load_typed_config(EvolutionConfig, path)
    config.validate()
    assert (config.population, config.generations) == (100, 200)
    assert config.numerics == Numerics()  # "numerics: chosen"


def test_evolve_a_drawn_fitness_end_to_end(tmp_path):
    """A stage 2 on scenarios drawn each generation, its champion chosen on validation."""
    common = ["--population", "4", "--generations", "2", "--duration", "0.5", "--seed", "2",
              "--workers", "1", "--no-progress"]
    out = nmcpg("evolve", "--stage", "1", *common, "--out", tmp_path / "s1")
    assert out.returncode == 0, out.stderr
    config = tmp_path / "drawn.yaml"
    config.write_text('stage: "2"\nnumerics: start\n'
                      "fitness:\n"
                      "  draw: {count: 2, slope_deg: [-5.0, 5.0], speed: [0.25, 0.35]}\n"
                      "  validation: [{slope_deg: 5.0}, {slope_deg: -5.0, speed: 0.25}]\n"
                      "  score: level\n"
                      "  aggregate: product\n"
                      "  pass_distance: 0.05\n"
                      "  time_share: 0.3\n")
    out = nmcpg("evolve", "--config", config, *common, "--from", tmp_path / "s1",
                "--out", tmp_path / "s2")
    assert out.returncode == 0, out.stderr
    saved = json.loads((tmp_path / "s2" / "checkpoint.json").read_text())
    assert saved["config"]["fitness"]["draw"]["count"] == 2
    champion = json.loads((tmp_path / "s2" / "champion.json").read_text())
    metadata = champion["metadata"]
    assert metadata["chosen_on"] == "validation"
    trials = metadata["trials"]
    assert [(t["slope_deg"], t["start_speed"]) for t in trials] == [(5.0, 0.3), (-5.0, 0.25)]
    # The fitness is recomputed from its trials by hand: the product of their scores.
    assert metadata["fitness"] == pytest.approx(math.prod([
        trial_score(t["distance_m"], t["sim_time_s"], 0.5, 0.05, 0.3) for t in trials]))
    history = (tmp_path / "s2" / "history.csv").read_text().splitlines()
    assert history[0].endswith(",validation") and len(history) == 3
    # A bad fitness: one line, exit 2, no run folder written.
    for text, message in (("fitness: {draw: {count: 2}}\n", "needs validation scenarios"),
                          ("fitness: {aggregate: median}\n", "unknown fitness aggregate"),
                          ("fitness: {scenarios: [{slope_deg: 45}]}\n",
                           "scenario slope_deg must be in [-30, 30] deg")):
        config.write_text('stage: "1"\nnumerics: start\n' + text)
        out = nmcpg("evolve", "--config", config, *common, "--out", tmp_path / "bad")
        assert out.returncode == 2 and message in out.stderr, out.stderr
        assert len(out.stderr.strip().splitlines()) == 1
        assert not (tmp_path / "bad" / "checkpoint.json").exists()


def test_the_clis_trial_defaults_and_bounds_are_the_trials():
    from nmcpg_drake import cli, trial
    assert cli.DEFAULT_INITIAL_SPEED == trial.TrialConfig().forward_velocity
    assert cli.MAX_DURATION_S == trial.MAX_DURATION_S
    assert cli.MAX_SPEED_MPS == trial.MAX_INITIAL_SPEED_MPS
    with pytest.raises(ValueError, match=r"duration must be in \(0, 600\] s"):
        trial.TrialConfig(duration=601.0).validate()
    with pytest.raises(ValueError, match=r"forward_velocity must be in \[0, 2\] m/s"):
        trial.TrialConfig(forward_velocity=float("inf")).validate()


def test_bench_json(tmp_path):
    out = nmcpg("bench", "example", "--duration", "0.5", "--generation-size", "4",
                "--workers", "1", "2", "--json", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert json.loads((tmp_path / "results.json").read_text()) == result
    # The bare plant replays the closed loop's torques: the same simulation, the same end.
    assert result["bare_plant_replay_x_m"] == pytest.approx(result["closed_loop_x_m"], abs=1e-6)
    # The fused controller and the diagram of parts walk the same trial, bit for bit.
    assert result["parts_trial_distance_m"] == result["trial"]["distance_m"]
    for key in ("bare_plant_us_per_step", "closed_loop_us_per_step",
                "closed_loop_parts_us_per_step"):
        assert result[key] > 0
    assert set(result["generation"]) == {"1", "2"} and 0 < result["parallel_efficiency"]
    rate = result["generation"]["2"]["evaluations_per_s"]
    assert result["study_stage1_projection_h"] == pytest.approx(20000 / rate / 3600)
    from nmcpg_drake.model.biped import REFERENCE_ROBOT, RobotConfig
    from nmcpg_drake.model.numerics import PREVIOUS_PLANT, REFERENCE_PLANT, PlantConfig
    chosen = PlantConfig()
    h = chosen.multibody.time_step
    assert result["chosen_numerics"] == chosen.record()
    assert result["reference_numerics"] == REFERENCE_PLANT.record()
    assert result["reference_robot"] == REFERENCE_ROBOT.record()
    assert result["chosen_robot"] == result["previous_robot"] == RobotConfig().record()
    assert result["bare_plant_real_time_factor"] == pytest.approx(
        h / (result["bare_plant_us_per_step"] * 1e-6))
    assert result["previous_numerics"] == PREVIOUS_PLANT.record()
    # The chosen numerics' cost per simulated second against the previous ones', side by
    # side in the same run.
    costs = result["us_per_simulated_s"]
    assert result["plant_speedup_vs_previous"] == pytest.approx(
        costs["bare_previous"] / costs["bare_chosen"])
    assert result["trial_speedup_vs_previous"] == pytest.approx(
        costs["fused_previous"] / costs["fused_chosen"])
    # The floor: the bare plant beside a no-op Python event at the control period (125/s).
    assert result["python_event_floor_over_bare"] == pytest.approx(
        costs["noop_event_chosen"] / costs["bare_chosen"])
    assert result["python_event_us"] == pytest.approx(
        (costs["noop_event_chosen"] - costs["bare_chosen"]) / 125)
    assert result["closed_loop_update_us"] == pytest.approx(
        (costs["fused_chosen"] - costs["noop_event_chosen"]) / 125)
    for label in ("reference", "previous", "chosen"):  # each replay ends where its loop did
        row = result[label]
        assert row["bare_plant_replay_x_m"] == pytest.approx(row["closed_loop_x_m"], abs=1e-6)
    assert result["plant_speedup_vs_reference"] == pytest.approx(
        result["reference"]["bare_plant_us_per_step"] / REFERENCE_PLANT.multibody.time_step
        / (result["chosen"]["bare_plant_us_per_step"] / h))
    assert result["half_step"]["time_step_s"] == h / 2
    # The 3D walker's trial beside the planar one, each cost its wall time per plant step.
    floating = result["floating_base"]
    assert floating["floating"]["robot"]["base"] == "floating"
    for row in (floating["planar"], floating["floating"]):
        assert row["us_per_plant_step"] == pytest.approx(
            row["wall_time_s"] / (row["sim_time_s"] / row["time_step_s"]) * 1e6)
    # The planar row is the chosen trial again, timed as the 3D one is (no logging).
    assert floating["planar"]["distance_m"] == result["chosen"]["trial"]["distance_m"]
    # The ratio is the median of the pairs run in turn.
    pairs = floating["floating_over_planar_pairs"]
    assert len(pairs) == result["repeats"]
    assert floating["floating_over_planar_us_per_step"] == pytest.approx(np.median(pairs))
    assert len(result["numerics_sweep"]) == 9
    assert all(r["contact_approximation"] != "tamsi" for r in result["numerics_sweep"])
    assert "racing" not in result and "racing_wall_share" not in result  # retired
    assert abs(sum(result["breakdown"]["fraction"].values()) - 1.0) < 0.05


def test_a_flag_that_reaches_no_config_field_is_an_error_not_a_no_op():
    """evolve's retired --fall-pitch-deg is gone (its field was retired), as is simulate's
    (TrialConfig.fall_pitch, retired for the fitness's step_agreement), and any flag of
    evolve or refine that no field of their config takes stops the command at start-up."""
    import argparse
    from nmcpg_drake import cli
    from nmcpg_drake.evolve.evolution import EvolutionConfig
    out = nmcpg("evolve", "--stage", "1", "--fall-pitch-deg", "30", "--out", "unused")
    assert out.returncode == 2 and "unrecognized arguments: --fall-pitch-deg" in out.stderr
    out = nmcpg("simulate", "stage1", "--fall-pitch-deg", "30")
    assert out.returncode == 2 and "unrecognized arguments: --fall-pitch-deg" in out.stderr
    args = argparse.Namespace(config=None, stage="1", population=None, fall_pitch_deg=30.0,
                              out="unused", resume=False)
    with pytest.raises(cli.UsageError, match="--fall-pitch-deg reaches no field of "
                                             "EvolutionConfig"):
        cli._load_typed(EvolutionConfig, args)
    parser = cli.build_parser()
    for argv in (["evolve", "--stage", "1", "--out", "x"], ["refine", "stage1", "--out", "x"]):
        args = parser.parse_args(argv)
        schema = EvolutionConfig if argv[0] == "evolve" else __import__(
            "nmcpg_drake.evolve.refine", fromlist=["RefineConfig"]).RefineConfig
        assert cli._load_typed(schema, args) == schema(**(
            {"stage": "1"} if argv[0] == "evolve" else {}))


def _camera_target(html: str):
    """The three values of the last Meshcat ``set_target`` command a static replay holds (a
    msgpack map {type, value: [three float64]} in a base64 data URL): three.js's frame, y
    up, so Drake's (x, z, -y)."""
    import base64
    import re
    import struct
    targets = []
    for data in re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html):
        raw = base64.b64decode(data)
        if b"set_target" in raw:
            values = raw[raw.index(b"value") + len(b"value") + 1:]  # past the key and 0x93
            targets.append([struct.unpack(">d", values[1 + 9 * i:9 + 9 * i])[0]
                            for i in range(3)])
    return targets[-1]


def test_the_replay_frames_the_whole_walk(tmp_path):
    """#32 item 6: the camera of a replay looks at the middle of the walk, from the side,
    not at the terrain's origin while the robot walks out of view."""
    html = tmp_path / "walk.html"
    out = nmcpg("simulate", "stage2_graded", "--duration", "4", "--meshcat-html", html,
                "--json")
    assert out.returncode == 0, out.stderr
    distance = json.loads(out.stdout)["distance_m"]  # on flat ground, the waist's x
    x, up, minus_y = _camera_target(html.read_text())
    assert distance > 1.0 and x == pytest.approx(distance / 2, rel=1e-9)
    assert up == pytest.approx(0.6) and minus_y == 0.0  # waist-high over the walk's middle


def test_analyze_support_of_a_rolling_torso_genome_maps_its_rocking():
    """End to end on runs/stage1_3d_sway's champion (the broad foot, the rolling torso):
    the robot its file records, the one-foot reach and the rocking grid, text and JSON."""
    genome = REPO / "runs" / "stage1_3d_sway" / "champion.json"
    out = nmcpg("analyze", "support", genome, "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result["sole_contacts"] == "long_quarter_broad_corners"
    rows = {(r["amplitude_deg"], r["period_s"]): r for r in result["rocking"]["rows"]}
    assert len(rows) == 20 and min(rows[10.0, 0.6]["unloaded_share"]) > 0.3
    assert rows[5.0, 1.0]["unloaded_share"] == [0.0, 0.0]
