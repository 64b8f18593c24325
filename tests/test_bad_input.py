"""Every bad input to every sub-command: one line on stderr, exit status 2, no traceback.

Each case runs the real command in a subprocess (``python -m nmcpg_drake.cli``), so what is
checked is what a user sees. The inputs are made in a scratch folder: a binary file, a
non-UTF-8 genome, a file where a folder is expected, a folder that does not exist.
"""

import json

import pytest

from nmcpg_drake.resources import genome_path
from tests.test_cli import nmcpg

MISSING = "no_such_folder/x"  # under the scratch folder: its parent does not exist


def _scratch(tmp_path):
    """The files the cases refer to, by name."""
    files = {}
    files["binary"] = tmp_path / "binary.json"
    files["binary"].write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + bytes(range(256)))
    files["latin1"] = tmp_path / "latin1.json"  # a genome-like document, not UTF-8
    files["latin1"].write_bytes('{"format": "nmcpg-genome", "note": "Fu\u00df"}'
                                .encode("latin-1"))
    files["malformed"] = tmp_path / "malformed.json"
    files["malformed"].write_text('{"format": "nmcpg-genome", ')
    files["not_genome"] = tmp_path / "not_genome.json"
    files["not_genome"].write_text(json.dumps({"hello": 1}))
    files["binary_yaml"] = tmp_path / "binary.yaml"
    files["binary_yaml"].write_bytes(bytes(range(256)))
    files["bad_yaml"] = tmp_path / "bad.yaml"
    files["bad_yaml"].write_text("population: [1, 2\n")
    files["unknown_field_yaml"] = tmp_path / "unknown.yaml"
    files["unknown_field_yaml"].write_text("stage: '1'\nno_such_field: 3\n")
    files["bad_fitness_yaml"] = tmp_path / "bad_fitness.yaml"  # a typed file, a bad value
    files["bad_fitness_yaml"].write_text("numerics: start\nfitness: {aggregate: median}\n")
    files["drawn_fitness_yaml"] = tmp_path / "drawn.yaml"  # a draw with no validation
    files["drawn_fitness_yaml"].write_text("numerics: start\nfitness: {draw: {count: 3}}\n")
    files["empty_numerics_yaml"] = tmp_path / "empty_numerics.yaml"
    files["empty_numerics_yaml"].write_text("stage: '1'\nnumerics: {}\n")
    files["unsaid_numerics_yaml"] = tmp_path / "unsaid_numerics.yaml"
    files["unsaid_numerics_yaml"].write_text("stage: '1'\npopulation: 8\n")
    files["text"] = tmp_path / "notes.txt"
    files["text"].write_text("not a history\n")
    files["a_file"] = tmp_path / "a_file"
    files["a_file"].write_text("x")
    document = json.loads(genome_path("example").read_text())
    document["parameters"]["tau_r"] = 9.0
    files["out_of_range"] = tmp_path / "range.json"
    files["out_of_range"].write_text(json.dumps(document))
    document = json.loads(genome_path("example").read_text())
    document["metadata"]["numerics"] = {"plant_time_step_s": "fast"}
    files["bad_numerics"] = tmp_path / "numerics.json"
    files["bad_numerics"].write_text(json.dumps(document))
    files["folder"] = tmp_path / "folder"
    files["folder"].mkdir()
    return files


# (id, argv with {name} placeholders for the scratch files, a phrase the error must hold)
CASES = [
    # simulate: the four inputs of the issue first
    ("simulate-non-utf8-genome", ["simulate", "{latin1}"], "not UTF-8"),
    ("simulate-duration-1e9", ["simulate", "stage1", "--duration", "1e9"], "(0, 600]"),
    ("simulate-initial-speed-inf", ["simulate", "stage1", "--initial-speed", "inf"],
     "finite"),
    ("simulate-log-missing-folder", ["simulate", "stage1", "--log", "{tmp}/" + MISSING],
     "does not exist"),
    ("simulate-binary-genome", ["simulate", "{binary}"], "binary"),
    ("simulate-malformed-genome", ["simulate", "{malformed}"], "malformed genome file"),
    ("simulate-not-a-genome", ["simulate", "{not_genome}"], "not a genome file"),
    ("simulate-genome-is-a-folder", ["simulate", "{folder}"], "cannot read genome file"),
    ("simulate-unknown-genome", ["simulate", "stage9"], "not found"),
    ("simulate-duration-nan", ["simulate", "stage1", "--duration", "nan"], "finite"),
    ("simulate-duration-negative", ["simulate", "stage1", "--duration", "-3"], "(0, 600]"),
    ("simulate-duration-text", ["simulate", "stage1", "--duration", "long"], "not a number"),
    ("simulate-initial-speed-3", ["simulate", "stage1", "--initial-speed", "3"], "[0, 2]"),
    ("simulate-slope-90", ["simulate", "stage1", "--terrain", "slope", "--slope-deg", "90"],
     "(-45, 45)"),
    ("simulate-unknown-terrain", ["simulate", "stage1", "--terrain", "moon"],
     "unknown terrain"),
    ("simulate-knockout-7", ["simulate", "stage1", "--knockout", "7"], "[1, 4]"),
    ("simulate-push-force-inf", ["simulate", "stage1", "--push-force", "inf"], "finite"),
    ("simulate-push-window", ["simulate", "stage1", "--push-force", "10", "--push-start",
                              "5", "--push-end", "4"], "push window"),
    ("simulate-segments", ["simulate", "stage1", "--terrain", "compound", "--segments",
                           "4:0,x"], "--segments takes LEN:DEG"),
    ("simulate-segments-pair", ["simulate", "stage1", "--terrain", "compound", "--segments",
                                "4:0,40"], "--segments takes LEN:DEG"),
    ("simulate-segments-steep", ["simulate", "stage1", "--terrain", "compound", "--segments",
                                 "4:50"], "terrain angle must be within"),
    ("simulate-segments-not-compound", ["simulate", "stage1", "--segments", "4:0"],
     "--segments needs --terrain compound"),
    ("simulate-gene-out-of-range", ["simulate", "{out_of_range}"], "out of range"),
    ("simulate-bad-numerics", ["simulate", "{bad_numerics}"], "bad numerics"),
    ("simulate-meshcat-into-file", ["simulate", "stage1", "--meshcat-html",
                                    "{a_file}/replay.html"], "does not exist"),
    ("simulate-log-is-a-folder", ["simulate", "stage1", "--log", "{folder}"], "is a folder"),
    # evolve
    ("evolve-population-1", ["evolve", "--stage", "1", "--population", "1", "--out",
                             "{tmp}/e"], "[4, "),
    ("evolve-mutation-rate-2", ["evolve", "--stage", "1", "--mutation-rate", "2", "--out",
                                "{tmp}/e"], "[0, 1]"),
    ("evolve-duration-inf", ["evolve", "--stage", "1", "--duration", "inf", "--out",
                             "{tmp}/e"], "finite"),
    ("evolve-seed-negative", ["evolve", "--stage", "1", "--seed", "-1", "--out", "{tmp}/e"],
     "[0, "),
    ("evolve-workers-0", ["evolve", "--stage", "1", "--workers", "0", "--out", "{tmp}/e"],
     "[1, 1024]"),
    ("evolve-fitness-median", ["evolve", "--config", "{bad_fitness_yaml}", "--out", "{tmp}/e"],
     "unknown fitness aggregate 'median'"),
    ("evolve-binary-config", ["evolve", "--config", "{binary_yaml}", "--out", "{tmp}/e"],
     "binary"),
    ("evolve-config-missing", ["evolve", "--config", "{tmp}/nope.yaml", "--out", "{tmp}/e"],
     "config file not found"),
    ("evolve-config-wrong-kind", ["evolve", "--config", "{not_genome}", "--out", "{tmp}/e"],
     ".yaml or .yml"),
    ("evolve-config-malformed", ["evolve", "--config", "{bad_yaml}", "--out", "{tmp}/e"],
     "bad config file"),
    ("evolve-config-unknown-field", ["evolve", "--config", "{unknown_field_yaml}", "--out",
                                     "{tmp}/e"], "bad config file"),
    ("evolve-out-is-a-file", ["evolve", "--stage", "1", "--out", "{a_file}"],
     "is not a folder"),
    ("evolve-out-unwritable", ["evolve", "--stage", "1", "--out", "/proc/nmcpg/run"],
     "cannot write in /proc"),
    ("demo-out-unwritable", ["demo", "stage1", "--out", "/proc/nmcpg"], "cannot write in"),
    ("evolve-numerics-empty", ["evolve", "--config", "{empty_numerics_yaml}", "--out",
                               "{tmp}/e"], "numerics: {} is refused"),
    ("evolve-numerics-unsaid", ["evolve", "--config", "{unsaid_numerics_yaml}", "--out",
                                "{tmp}/e"], "say the run's numerics"),
    ("support-genome-missing", ["analyze", "support", "{tmp}/nope.json"], "not found"),
    ("support-sole-unknown", ["analyze", "support", "--sole-contacts", "spikes"],
     "invalid choice"),
    ("evolve-stage2-without-from", ["evolve", "--stage", "2", "--population", "4",
                                    "--generations", "1", "--out", "{tmp}/e"],
     "starts from a stage-1 run"),
    ("evolve-base-rate-without-base", ["evolve", "--stage", "2", "--base-mutation-rate",
                                       "0.01", "--out", "{tmp}/e"],
     "base_mutation_rate applies with evolve_base only"),
    ("evolve-base-rate-2", ["evolve", "--stage", "2", "--evolve-base", "--base-mutation-rate",
                            "2", "--out", "{tmp}/e"], "--base-mutation-rate: must be in [0, 1]"),
    ("evolve-from-missing", ["evolve", "--stage", "2", "--from", "{tmp}/nope", "--out",
                             "{tmp}/e"], "nope"),
    # refine
    ("refine-binary-genome", ["refine", "{binary}", "--out", "{tmp}/r"], "binary"),
    ("refine-sigma-0", ["refine", "stage2", "--sigma", "0", "--out", "{tmp}/r"], "(0, 0.5]"),
    ("refine-fitness-median", ["refine", "stage2", "--config", "{bad_fitness_yaml}", "--out",
                               "{tmp}/r"], "unknown fitness aggregate 'median'"),
    ("refine-draw-no-validation", ["refine", "stage2", "--config", "{drawn_fitness_yaml}",
                                   "--out", "{tmp}/r"], "needs validation scenarios"),
    ("refine-missing-genome", ["refine", "{tmp}/missing.json", "--out", "{tmp}/r"],
     "genome file not found"),
    ("refine-popsize-1", ["refine", "stage2", "--popsize", "1", "--out", "{tmp}/r"],
     "[2, 10000]"),
    ("refine-out-under-a-file", ["refine", "stage2", "--out", "{a_file}/r"], "is a file"),
    # analyze
    ("analyze-eps-inf", ["analyze", "limit-cycle", "stage1", "--eps", "inf"], "finite"),
    ("analyze-returns-negative", ["analyze", "limit-cycle", "stage1", "--returns", "-1"],
     "[0, 100]"),
    ("analyze-figures-is-a-file", ["analyze", "limit-cycle", "stage1", "--figures",
                                   "{a_file}"], "is not a folder"),
    ("analyze-non-utf8-genome", ["analyze", "limit-cycle", "{latin1}"], "not UTF-8"),
    ("analyze-terrain-retired", ["analyze", "limit-cycle", "stage1", "--terrain", "slope"],
     "--terrain is retired"),
    ("convergence-figure-retired", ["analyze", "convergence", "stage1", "--figure", "f.png"],
     "--figures DIR"),
    # report
    ("report-out-is-a-file", ["report", "--out", "{a_file}"], "is not a folder"),
    ("report-out-under-a-file", ["report", "--out", "{a_file}/sub"], "is a file"),
    ("report-positional-out-retired", ["report", "{tmp}/r"], "nmcpg report --out"),
    # bench
    ("bench-duration-1e9", ["bench", "--duration", "1e9"], "(0, 600]"),
    ("bench-workers-0", ["bench", "--workers", "0"], "[1, 1024]"),
    ("bench-out-under-a-file", ["bench", "--out", "{a_file}/sub"], "is a file"),
    ("bench-binary-genome", ["bench", "{binary}"], "binary"),
    ("bench-genome-flag-retired", ["bench", "--genome", "stage2"], "nmcpg bench stage2"),
    ("bench-out-file-retired", ["bench", "--out", "{tmp}/results.json"],
     "--out is a folder"),
    ("bench-repeats-0", ["bench", "--repeats", "0"], "[1, 100]"),
    # plot-history
    ("plot-history-missing", ["plot-history", "{tmp}/nope"], "history not found"),
    ("plot-history-binary", ["plot-history", "{binary}"], "malformed history"),
    ("plot-history-wrong-kind", ["plot-history", "{text}"], "malformed history"),
    ("plot-history-out-a-file", ["plot-history", "{tmp}/nope", "--out", "{tmp}/h.png"],
     "--out is a folder"),
    ("plot-history-out-under-a-file", ["plot-history", "{tmp}/nope", "--out",
                                       "{a_file}/sub"], "is a file"),
    # demo and diagram
    ("demo-out-is-a-file", ["demo", "--out", "{a_file}"], "is not a folder"),
    ("demo-duration-0", ["demo", "--duration", "0"], "(0, 600]"),
    ("demo-genome-flag-retired", ["demo", "--genome", "stage1"], "nmcpg demo stage1"),
    ("diagram-out-is-a-file", ["diagram", "--out", "{a_file}"], "is not a folder"),
    ("diagram-out-svg-retired", ["diagram", "--out", "{tmp}/d.svg"], "--out is a folder"),
    ("simulate-slope-without-slope", ["simulate", "stage1", "--slope-deg", "3"],
     "--slope-deg needs --terrain slope"),
    ("simulate-push-window-without-push", ["simulate", "stage1", "--push-start", "3"],
     "need --push-force"),
]


def test_at_least_thirty_cases_across_the_sub_commands():
    commands = {argv[0] for _, argv, _ in CASES}
    assert len(CASES) >= 30
    assert {"simulate", "evolve", "refine", "analyze", "report", "bench",
            "plot-history"} <= commands


@pytest.mark.parametrize("argv, phrase", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_gives_one_line_and_exit_2(tmp_path, argv, phrase):
    files = {name: str(path) for name, path in _scratch(tmp_path).items()}
    args = [a.format(tmp=tmp_path, **files) for a in argv]
    out = nmcpg(*args)
    lines = out.stderr.strip().splitlines()
    assert out.returncode == 2, (out.returncode, out.stderr[-2000:])
    assert len(lines) == 1, out.stderr
    assert "Traceback" not in out.stderr
    assert lines[0].startswith("nmcpg "), lines[0]
    assert phrase in lines[0], lines[0]
    # Refused before any work: nothing written where the run would have written.
    for name in ("e", "r"):
        assert not (tmp_path / name).exists()
