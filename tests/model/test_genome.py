import dataclasses
import json

import numpy as np
import pytest

from nmcpg_drake.model.chromosome import chromosome_length, decode, encode, gene_bits, quantize
from nmcpg_drake.model.genome import (BITS_PER_GENE, CENTRED_GENES, GENE_NAMES, GENES,
                                      Genome, GenomeError, gene_range, genome_document,
                                      load_genome, save_genome, stage_genes)


def test_every_field_has_range_unit_stage():
    for field in GENES:
        lo, hi = field.metadata["range"]
        stages = field.metadata["stage"]
        assert lo < hi and field.metadata["unit"] and set(stages) <= {1, 2, "monolithic"}
        # The design choices, held by a genome and evolved by no stage.
        assert stages or field.name in ("receptor_site_34", "hip_feedback_frame",
                                        "stance_feedback", "roll_feedback",
                                        "pitch_feedback")
    assert gene_range("tau_r") == (0.01, 0.075) and gene_range("tau_a") == (0.04, 0.75)
    assert gene_range("b") == (1.25, 2.0) and gene_range("bias") == (0.0, 5.0)
    assert gene_range("theta_nm3") == (-1.0, 0.0) and gene_range("c_nm2") == (-1.5, 4.0)
    assert set(stage_genes(2)) == {f"theta_nm{k}" for k in range(1, 5)} | {
        f"c_nm{k}" for k in range(1, 5)} | {"tau_incline", "incline_offset", "incline_source"}
    # The baseline's fixed feedback reads the same incline neuron, so it evolves it too.
    assert stage_genes("monolithic") == ("tau_incline", "incline_offset", "incline_source",
                                         "signal", "w_e", "w_f")
    assert not set(stage_genes(1)) & (set(stage_genes(2)) | set(stage_genes("monolithic")))


def test_the_stance_gains_are_stage_1_genes_of_a_design_with_stance_feedback_only():
    stance = ("stance_hip", "stance_knee", "stance_ankle")
    assert not set(stance) & set(stage_genes(1))  # the study's circuit, and every old run
    with_stance = stage_genes(1, {"stance_feedback": 1})
    assert with_stance == stage_genes(1) + stance
    assert stage_genes(1, Genome(stance_feedback=1)) == with_stance  # a genome's own design
    assert stage_genes(2, {"stance_feedback": 1}) == stage_genes(2)
    with pytest.raises(GenomeError, match="stance_feedback must be one of 0, 1, got 2"):
        Genome(stance_feedback=2)  # 2, the swing hip's speed feed, is retired


def test_a_file_of_the_retired_blended_frame_reads_at_its_ends_and_is_refused_between(
        tmp_path):
    """hip_feedback_frame 2 fed (1 - s) hip + s thigh-to-vertical: at s 0 exactly frame 0,
    at s 1 exactly frame 1, which such a file now reads as; a share between is refused
    with the commit that reads it. A file of frame 0 or 1 drops the unread share."""
    for frame, share, reads in ((2, 0.0, 0), (2, 1.0, 1), (0, 0.7, 0), (1, 0.3, 1)):
        document = _older_document(Genome(hip_feedback_frame=1, theta_nm1=0.4))
        document["parameters"].update(hip_feedback_frame=frame, hip_vertical_share=share)
        path = tmp_path / "blend.json"
        path.write_text(json.dumps(document))
        assert load_genome(path).genome == Genome(hip_feedback_frame=reads, theta_nm1=0.4)
    document["parameters"].update(hip_feedback_frame=2, hip_vertical_share=0.4)
    path.write_text(json.dumps(document))
    with pytest.raises(GenomeError, match="hip_vertical_share = 0.4 uses the blended "
                                          "hip-feedback frame .* commit 85ac735"):
        load_genome(path)


def test_the_sway_gains_are_stage_1_genes_of_a_design_with_roll_feedback():
    assert stage_genes(1, {"roll_feedback": 1}) == stage_genes(1) + ("roll_hip", "roll_torso")
    assert stage_genes(1, {"roll_feedback": 1, "stance_feedback": 1}) == (
        stage_genes(1, {"stance_feedback": 1}) + ("roll_hip", "roll_torso"))
    assert gene_range("roll_hip") == (-8.0, 8.0)
    # 2: the feet's lateral load to the torso as well; the roll-only runs keep their genes
    assert stage_genes(1, {"roll_feedback": 2}) == stage_genes(1, {"roll_feedback": 1}) + (
        "stance_torso",)
    assert gene_range("stance_torso") == (-4.0, 4.0)
    # 3: the heading to the hips as well (ours)
    assert stage_genes(1, {"roll_feedback": 3}) == stage_genes(1, {"roll_feedback": 2}) + (
        "heading_hip",)
    assert gene_range("heading_hip") == (-1.0, 1.0)
    # the ankles' pitch reflex: its gain evolved where the design turns it on
    assert stage_genes(1, {"pitch_feedback": 1}) == stage_genes(1) + ("pitch_ankle",)
    assert stage_genes(1, {"pitch_feedback": 2}) == stage_genes(1) + (
        "pitch_ankle", "speed_lean", "speed_set", "speed_tau")
    assert [gene_range(name) for name in ("speed_lean", "speed_set", "speed_tau")] == [
        (-0.5, 0.5), (0.0, 1.0), (0.0, 2.0)]
    assert gene_range("pitch_ankle") == (-2.0, 2.0)


def test_json_round_trip(tmp_path):
    genome = Genome(tau_r=0.03, c_nm2=1.25, signal=-1)
    path = tmp_path / "g.json"
    save_genome(path, genome, controller="monolithic", metadata={"seed": 3})
    loaded = load_genome(path)
    assert loaded.genome == genome and loaded.controller == "monolithic"
    assert loaded.metadata == {"seed": 3}


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d["parameters"].update(tau_r=0.5), r"tau_r = 0.5 is out of range \[0.01, 0.075\]"),
    (lambda d: d["parameters"].pop("b"), "lacks parameter"),
    (lambda d: d["parameters"].update(speed=1.0), "unknown parameter"),
    (lambda d: d["parameters"].update(bias="high"), "bias must be a number"),
    (lambda d: d["parameters"].update(signal=0.5), "signal must be one of -1, 0, 1"),
    (lambda d: d["parameters"].update(incline_source=2), "incline_source must be one of 0, 1"),
    (lambda d: d["parameters"].update(incline_source=True), "incline_source must be one of"),
    (lambda d: d["parameters"].update(incline_source=1.0), "incline_source must be one of"),
    (lambda d: d.update(version=99), "unsupported genome version"),
    (lambda d: d.update(format="other"), "not a genome file"),
    (lambda d: d.update(controller="pid"), "unknown controller"),
])
def test_bad_files_raise_one_line(tmp_path, mutate, message):
    document = genome_document(Genome())
    mutate(document)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    with pytest.raises(GenomeError, match=message) as info:
        load_genome(path)
    assert "\n" not in str(info.value)


def test_malformed_and_missing_files(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text("{not json")
    with pytest.raises(GenomeError, match="malformed genome file"):
        load_genome(path)
    with pytest.raises(GenomeError, match="not found"):
        load_genome(tmp_path / "nope.json")


def test_chromosome_round_trip():
    names = GENE_NAMES
    rng = np.random.default_rng(0)
    for _ in range(20):
        bits = rng.integers(0, 2, chromosome_length(names), dtype=np.uint8)
        genome = decode(bits, names, base=Genome())
        again = encode(genome, names)
        # Exact except the redundant codes: a 3-valued gene's 4th (the signal's levels 2
        # and 3 both mean +1) and a centred gene's last (it reads as the top level).
        mask = np.ones(len(bits), bool)
        for name in ("signal", "hip_feedback_frame", "roll_feedback", "pitch_feedback",
                     *CENTRED_GENES):
            at = chromosome_length(names[:names.index(name)])
            mask[at:at + gene_bits(name)] = False
        np.testing.assert_array_equal(again[mask], bits[mask])
        assert decode(again, names, base=Genome()) == genome


def test_quantization_error_is_half_a_level():
    genome = Genome(tau_r=0.0333, bias=3.14159, c_nm4=-0.777)
    q = quantize(genome, GENE_NAMES)
    for name in ("tau_r", "bias", "c_nm4"):
        lo, hi = gene_range(name)
        assert abs(getattr(q, name) - getattr(genome, name)) <= (hi - lo) / (
            2 ** BITS_PER_GENE - 1) / 2 + 1e-12
    assert quantize(q, GENE_NAMES) == q


def test_range_ends_are_levels():
    names = ("tau_r",)
    assert decode(encode(Genome(tau_r=0.01), names), names, base=Genome()).tau_r == 0.01
    assert decode(encode(Genome(tau_r=0.075), names), names, base=Genome()).tau_r == 0.075


def test_bad_chromosome_length():
    with pytest.raises(GenomeError, match="chromosome must have"):
        decode(np.zeros(3), ("tau_r",), base=Genome())


def test_a_file_written_before_a_gene_was_added_reads_its_neutral_value(tmp_path):
    from nmcpg_drake.model.genome import ADDED_GENES
    document = _older_document(Genome(theta_nm1=0.4))
    for name in ADDED_GENES:
        document["parameters"].pop(name)
    path = tmp_path / "old.json"
    path.write_text(json.dumps(document))
    genome = load_genome(path).genome
    assert genome.theta_nm1 == 0.4
    assert {name: getattr(genome, name) for name in ADDED_GENES} == ADDED_GENES
    # the study's reading (the torso's pitch, instantaneous), receptors (all on the hips),
    # hip feedback (the hip angle) and no stance feedback
    assert ADDED_GENES == {"tau_incline": 0.0, "incline_offset": 0.0, "incline_source": 0,
                           "receptor_site_34": 0, "hip_feedback_frame": 0,
                           "stance_feedback": 0, "stance_hip": 0.0, "stance_knee": 0.0,
                           "stance_ankle": 0.0, "roll_feedback": 0, "roll_hip": 0.0,
                           "roll_torso": 0.0, "stance_torso": 0.0, "pitch_feedback": 0,
                           "pitch_ankle": 0.0, "speed_lean": 0.0, "speed_set": 0.3,
                           "speed_tau": 0.0, "heading_hip": 0.0}


def _older_document(genome):
    """A genome file as written before the design was its own: the design choices among
    the parameters."""
    document = genome_document(genome)
    document["parameters"].update(document.pop("design"))
    return document


def _document_with(**retired):
    document = _older_document(Genome(stance_feedback=1, stance_knee=-0.2, theta_nm1=0.4))
    document["parameters"].update(retired)
    return document


def test_a_file_records_the_design_beside_the_genes_and_reads_an_older_files(tmp_path):
    """Today's file: the genes under ``parameters``, the design switches under ``design``;
    a file written before holds the switches among its parameters and reads the same."""
    from nmcpg_drake.model.genome import DesignConfig, design_choices
    assert [f.name for f in dataclasses.fields(DesignConfig)] == list(design_choices())
    genome = Genome(receptor_site_34=1, roll_feedback=1, roll_hip=2.0, theta_nm1=0.4)
    document = genome_document(genome)
    assert document["design"] == {"receptor_site_34": 1, "hip_feedback_frame": 0,
                                  "stance_feedback": 0, "roll_feedback": 1,
                                  "pitch_feedback": 0}
    assert not set(document["parameters"]) & set(design_choices())
    for name, doc in (("today", document), ("older", _older_document(genome))):
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(doc))
        loaded = load_genome(path)
        assert loaded.genome == genome
        assert loaded.design == DesignConfig(receptor_site_34=1, roll_feedback=1)
    for change, message in (
            (lambda d: d["design"].update(wings=1), "unknown design choice"),
            (lambda d: d["parameters"].update(roll_feedback=1), "design and parameters both give roll_feedback"),
            (lambda d: d.update(design=[1]), "'design' must be an object"),
            (lambda d: d["design"].update(roll_feedback=4), "roll_feedback must be one of")):
        bad = genome_document(genome)
        change(bad)
        path = tmp_path / "bad.json"
        path.write_text(json.dumps(bad))
        with pytest.raises(GenomeError, match=message):
            load_genome(path)


def test_a_file_with_retired_genes_that_did_nothing_reads_without_them(tmp_path):
    # The speed feed at gain 0 (its design value 2) and the placement reflex off, with
    # gains that it did not read: the same controller as the stance feedback alone.
    path = tmp_path / "retired.json"
    path.write_text(json.dumps(_document_with(
        stance_feedback=2, speed_gain=0.0, speed_ref=0.45, placement_reflex=0,
        placement_fast=3.0, placement_slow=-1.0, placement_ref=0.3)))
    assert load_genome(path).genome == Genome(stance_feedback=1, stance_knee=-0.2,
                                              theta_nm1=0.4)
    # A speed gain with the speed feed off was never read either.
    path.write_text(json.dumps(_document_with(stance_feedback=0, speed_gain=0.1)))
    assert load_genome(path).genome.stance_feedback == 0


@pytest.mark.parametrize("retired, message", [
    (dict(stance_feedback=2, speed_gain=0.025),
     r"speed_gain = 0.025 uses the swing hip's speed feed .* at commit 342bf8c"),
    (dict(placement_reflex=1, placement_fast=-2.0),
     r"placement_reflex = 1 uses the placement reflex, retired; read the file at commit")])
def test_a_file_that_uses_a_retired_gene_is_refused_with_the_commit_that_reads_it(
        tmp_path, retired, message):
    path = tmp_path / "uses.json"
    path.write_text(json.dumps(_document_with(**retired)))
    with pytest.raises(GenomeError, match=message):
        load_genome(path)


def test_a_centred_gene_codes_0_exactly_and_both_ends():
    names = ("roll_hip",)
    assert decode(encode(Genome(roll_hip=0.0), names), names, base=Genome()).roll_hip == 0.0
    names = ("stance_hip",)
    assert decode(encode(Genome(stance_hip=0.0), names), names, base=Genome()).stance_hip == 0.0
    assert gene_range("stance_hip") == (-2.0, 2.0)
    top = np.array([int(b) for b in np.binary_repr(1022 ^ (1022 >> 1), 10)])  # Gray of 1022
    assert decode(top, names, base=Genome()).stance_hip == 2.0
    last = np.array([int(b) for b in np.binary_repr(1023 ^ (1023 >> 1), 10)])  # reads as top
    assert decode(last, names, base=Genome()).stance_hip == 2.0
    assert decode(np.zeros(10, dtype=int), names, base=Genome()).stance_hip == -2.0


def test_integer_genes_take_one_level_a_value():
    assert gene_bits("incline_source") == 1 and gene_bits("signal") == 2
    names = ("incline_source",)
    for value in (0, 1):
        bits = encode(Genome(incline_source=value), names)
        assert bits.tolist() == [value]
        decoded = decode(bits, names, base=Genome()).incline_source
        assert decoded == value and isinstance(decoded, int)
