"""nmcpg report end to end, checked in a real headless browser (Debian's chromium)."""

import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from nmcpg_drake.resources import models_dir
from tests import REPO

COMPARISON = REPO / "tests" / "data" / "comparison_ground"  # copies of runs/' histories

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SHIPPED = all((models_dir() / "genomes" / f"{n}.json").exists()
              for n in ("stage1", "stage2", "monolithic"))


@pytest.mark.skipif(not SHIPPED, reason="the evolved genomes are not shipped yet")
def test_report_loads_in_a_browser(tmp_path):
    if CHROMIUM is None:
        if os.environ.get("CI"):
            pytest.fail("CI must install chromium (.ci/run does)")
        pytest.skip("chromium is not installed")
    out = subprocess.run([sys.executable, "-m", "nmcpg_drake.cli", "report", "--out", str(tmp_path),
                          "--comparison", str(COMPARISON), "--quick"],
                         capture_output=True, text=True, timeout=1200)
    assert out.returncode == 0, out.stderr
    index = tmp_path / "index.html"
    page = index.read_text()
    # Numbered one way: the contents list and the headings say the same "k. title", k = 1,
    # 2, ... in order.
    headings = re.findall(r'<h2 id="s(\d+)">(\d+)\. ([^<]+)</h2>', page)
    assert [int(a) for a, _, _ in headings] == list(range(1, len(headings) + 1))
    assert all(a == b for a, b, _ in headings)
    titles = [t for _, _, t in headings]
    for title in ("Shipped genomes", "Robustness suite", "Stage-1 gait on flat ground",
                  "Stage-2 gait on slopes", "Compound course", "Push", "Knock-out",
                  "Neuromodulated vs monolithic", "The biped in 3D"):
        assert title in titles
    for k, title in enumerate(titles, 1):
        assert f'<a href="#s{k}">{k}. {title}</a>' in page
    # The robustness suite is one grid: a family a row, a genome a column, two digits.
    grid = page[page.index("Robustness suite</h2>"):]
    grid = grid[:grid.index("</table>")]
    assert "<th>stage1</th><th>stage2</th>" in grid
    assert re.findall(r"<td>(\d\.\d+)</td>", grid) and all(
        len(v) == 4 for v in re.findall(r"<td>(\d\.\d+)</td>", grid))
    # Every shipped genome's provenance row is filled: how it was made, and from what.
    genomes = page[page.index("Shipped genomes</h2>"):]
    genomes = genomes[:genomes.index("</table>")]
    assert "(not recorded)" not in genomes and genomes.count("<tr>") == 4
    # ... and what it walks on: the numerics that do not converge said so.
    assert "long_quarter feet, planar base; similar at 4 ms" in genomes
    assert genomes.count("lagged at") == genomes.count("(does not converge)") == 2
    assert (tmp_path / "compound_replay.html").exists()
    assert (tmp_path / "push_replay.html").exists()
    dom = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}",
         "--window-size=1280,900", "--hide-scrollbars",
         "--virtual-time-budget=10000", "--dump-dom", index.as_uri()],
        capture_output=True, text=True, timeout=120).stdout
    match = re.search(r'<div id="nmcpg-status"[^>]*>([^<]*)</div>', dom)
    assert match and match.group(1), "the page's self-check did not run"
    status = json.loads(match.group(1))
    assert status["errors"] == []
    assert status["images"] >= 7 and status["loaded"] == status["images"]
    # Readable at 1280 px: no horizontal scroll.
    assert status["inner_width"] == 1280
    assert status["scroll_width"] <= status["inner_width"], status
    assert 'href="#s' in page and "<nav>" in page  # the contents list links the sections
    assert page.count("<figcaption>") == status["images"]
    report = json.loads((tmp_path / "report.json").read_text())
    assert {"flat_gait", "slope_gait", "compound_course", "knockout",
            "push_recovery"} <= set(report["results"])
    assert len(report["distances"]) == 12  # 3 genomes x 4 terrains
    assert len(report["starts"]) == 7 * 5  # stage1 flat, the others on 3 terrains; 5 speeds
    assert {r["initial_speed_mps"] for r in report["starts"]} == {0.25, 0.275, 0.3, 0.325, 0.35}
    # Each start's steps, and for a neuromodulated genome its NMs' share (4-s quick trials:
    # under the 5-s settling time, so none) and the hip weights.
    for row in report["starts"]:
        assert row["steps_left"] >= 0 and row["steps_right"] >= 0
        if row["genome"] != "monolithic":
            assert "hip_weight_modulated_share" in row and "mean_hip_weights" in row
        else:
            assert "hip_weight_modulated_share" not in row
    stage1 = [r for r in report["starts"] if r["genome"] == "stage1"]
    # In 4 s stage 1 (#44's long-foot walker) makes 6-8 steps from every start, mostly in
    # turn (0.83-1.0 measured: a foot sets down twice in the first strides).
    assert all(not r["fell"] and r["steps_left"] + r["steps_right"] >= 5
               and r["alternation"] >= 0.8 for r in stage1)


def test_comparison_groups_and_test_by_hand(tmp_path):
    from nmcpg_drake.report import comparison_groups, comparison_test
    finals = {"neuromodulated": [3.0, 4.0, 5.0], "monolithic": [1.0, 2.0]}
    for label, values in finals.items():
        for seed, value in enumerate(values):
            run = tmp_path / f"{label}_s{seed}"
            run.mkdir()
            (run / "history.csv").write_text(
                "generation,best,mean,std,wall_time_s,evaluations\n"
                f"0,0.5,0.1,0.1,1.0,4\n1,{value},0.2,0.1,1.0,4\n")
    (tmp_path / "notes").mkdir()  # neither label: ignored
    groups = comparison_groups(tmp_path)
    assert sorted(groups) == ["monolithic", "neuromodulated"]
    assert [run[-1]["best"] for run in groups["neuromodulated"]] == [3.0, 4.0, 5.0]
    # Every neuromodulated final above every monolithic one: U = 3 x 2 = 6, and exactly
    # 1 of the C(5, 2) = 10 equally likely rankings is as extreme on each side: p = 0.2.
    assert comparison_test(groups) == {"u": 6.0, "p_value": pytest.approx(0.2), "n": [3, 2]}
    assert comparison_test({"monolithic": groups["monolithic"]}) is None
