"""Typed configs that compose (nmcpg_drake/typed_config.py): a base and the keys that
differ, and a run's numerics said, never implied."""

import dataclasses

import pytest

from nmcpg_drake.evolve.evolution import EvolutionConfig
from nmcpg_drake.model.biped import RobotConfig
from nmcpg_drake.model.numerics import Numerics
from nmcpg_drake.typed_config import load_typed_config


def _write(folder, name, text):
    path = folder / name
    path.write_text(text)
    return path


BASE = ('stage: "1"\npopulation: 12\nseed: 3\n'
        "numerics: {plant: {contact_stiffness: 40000.0}}\nrobot: {sole_contacts: long_quarter}\n"
        "fitness:\n  scenarios: [{speed: 0.30}, {speed: 0.25}]\n  score: walk\n"
        "  pass_distance: 6.0\n")


def test_a_config_overrides_its_base_key_by_key(tmp_path):
    _write(tmp_path, "base.yaml", BASE)
    dut = load_typed_config(EvolutionConfig, _write(
        tmp_path, "child.yaml", "base: base.yaml\nseed: 4\n"
        "fitness:\n  scenarios: [{slope_deg: 2.0}]\n  time_share: 0.05\n"))
    assert (dut.population, dut.seed) == (12, 4)  # kept, replaced
    # Nested records merge key by key; lists are replaced whole.
    assert [s.slope_deg for s in dut.fitness.scenarios] == [2.0]
    assert (dut.fitness.score, dut.fitness.pass_distance, dut.fitness.time_share) == (
        "walk", 6.0, 0.05)
    assert dut.numerics.plant.contact_stiffness == 40000.0  # the base's record
    assert dut.numerics.plant == Numerics().plant.replace(contact_stiffness=40000.0)
    assert dut.robot == RobotConfig(sole_contacts="long_quarter")  # the rest: defaults


def test_bases_chain_and_a_cycle_is_refused(tmp_path):
    _write(tmp_path, "a.yaml", BASE)
    _write(tmp_path, "b.yaml", "base: a.yaml\npopulation: 8\n")
    dut = load_typed_config(EvolutionConfig, _write(tmp_path, "c.yaml",
                                                    "base: b.yaml\nseed: 9\n"))
    assert (dut.population, dut.seed, dut.stage) == (8, 9, "1")
    _write(tmp_path, "x.yaml", "base: y.yaml\nnumerics: start\n")
    _write(tmp_path, "y.yaml", "base: x.yaml\n")
    with pytest.raises(ValueError, match="cycle"):
        load_typed_config(EvolutionConfig, tmp_path / "x.yaml")
    with pytest.raises(ValueError, match="base config not found"):
        load_typed_config(EvolutionConfig, _write(tmp_path, "z.yaml",
                                                  "base: missing.yaml\nnumerics: start\n"))


def test_the_numerics_are_said_as_a_record_or_a_word(tmp_path):
    start = load_typed_config(EvolutionConfig, _write(tmp_path, "s.yaml", "numerics: start\n"))
    assert start.numerics is None  # the start's own (on resume, the run's own)
    chosen = load_typed_config(EvolutionConfig, _write(tmp_path, "c.yaml",
                                                       "numerics: chosen\n"))
    assert chosen.numerics == Numerics()
    # A word replaces the base's record whole (it is not merged into it).
    _write(tmp_path, "base.yaml", BASE)
    over = load_typed_config(EvolutionConfig, _write(tmp_path, "o.yaml",
                                                     "base: base.yaml\nnumerics: chosen\n"))
    assert over.numerics == Numerics() and over.population == 12
    over = load_typed_config(EvolutionConfig, _write(tmp_path, "p.yaml",
                                                     "base: base.yaml\nnumerics: start\n"))
    assert over.numerics is None
    # The robot goes with the numerics unless named: the start's, or the chosen robot.
    assert start.robot is None and chosen.robot == RobotConfig()
    named = load_typed_config(EvolutionConfig, _write(
        tmp_path, "n.yaml", "numerics: start\nrobot: {torso_axis: forward}\n"))
    assert named.numerics is None and named.robot == RobotConfig(torso_axis="forward")
    # A child that says nothing keeps the base's.
    kept = load_typed_config(EvolutionConfig, _write(tmp_path, "k.yaml", "base: base.yaml\n"))
    assert dataclasses.replace(kept) == load_typed_config(EvolutionConfig,
                                                          tmp_path / "base.yaml")


@pytest.mark.parametrize("text, message", [
    ("numerics: {}\n", r"numerics: \{\} is refused .* say numerics: chosen or numerics: start"),
    ("population: 8\n", "say the run's numerics: numerics: start"),
    ("numerics: today\n", "numerics: today is not one of start, chosen"),
    ("numerics: start\nrobot: {}\n", r"robot: \{\} is refused"),
])
def test_numerics_left_implicit_are_refused(tmp_path, text, message):
    with pytest.raises(ValueError, match=message):
        load_typed_config(EvolutionConfig, _write(tmp_path, "bad.yaml", text))
