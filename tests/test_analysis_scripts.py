"""The analysis scripts end to end (short runs), and their bad-input handling."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ANALYSIS = Path(__file__).resolve().parent.parent / "analysis"
SHIPPED = (ANALYSIS.parent / "models" / "genomes" / "stage1.json").exists()


def script(name, *args):
    return subprocess.run([sys.executable, str(ANALYSIS / f"{name}.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=600)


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
    out = script("incline_reading", "--genome", "stage1", "--slopes", "0,5", "--duration", "2",
                 "--skip", "0.5", "--out", tmp_path)
    assert out.returncode == 0, out.stderr
    data = json.loads((tmp_path / "incline_reading.json").read_text())
    flat, up = data["slopes"]
    assert (flat["slope_deg"], up["slope_deg"]) == (0.0, 5.0)
    assert not flat["fell"] and -1.5 < flat["p5_rad"] <= flat["mean_rad"] <= flat["p95_rad"] < 1.5
    assert flat["samples"] == 151  # 0.5 to 2.0 s, both ends, at the 10-ms log
    assert len(data["nm_thresholds_rad"]) == 4
    assert (tmp_path / "incline_reading.png").exists()
    out = script("incline_reading", "--slopes", "up", "--out", tmp_path)
    assert out.returncode == 2 and "comma-separated" in out.stderr


@pytest.mark.parametrize("name", ["flat_gait", "slope_gait", "compound_course", "knockout",
                                  "push_recovery", "robustness_maps", "incline_reading",
                                  "floquet_sensitivity", "modulation_reach"])
def test_bad_genome_exits_2(tmp_path, name):
    flag = "--genomes" if name in ("push_recovery", "robustness_maps") else "--genome"
    out = script(name, flag, tmp_path / "missing.json", "--out", tmp_path)
    assert out.returncode == 2
    assert "not found" in out.stderr and "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_floquet_sensitivity_bad_gene_exits_2(tmp_path):
    out = script("floquet_sensitivity", "--genes", "tau_r,c_nm1", "--out", tmp_path)
    assert out.returncode == 2 and "not stage-1 genes: c_nm1" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_floquet_neighbours_move_one_grid_step():
    import importlib.util
    spec = importlib.util.spec_from_file_location("fs", ANALYSIS / "floquet_sensitivity.py")
    fs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fs)
    from nmcpg_drake.genome import Genome, decode, encode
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
                          (("--slopes", "up"), "comma-separated")):
        out = script("modulation_reach", *args, "--out", tmp_path)
        assert out.returncode == 2 and message in out.stderr
