"""The sole-ground contact: named parameters that reach the geometries, the legacy record
reproduced bit for bit, and bad values refused."""

import pickle

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.model.biped import SOLE_LAYOUTS, add_biped
from nmcpg_drake.model.numerics import (LEGACY_CONTACT, REFERENCE_PLANT, Numerics, PlantConfig,
                                        multibody_config)
from nmcpg_drake.model.genome import Genome, GenomeFile
from nmcpg_drake.model.terrain import Terrain, TerrainConfig


def _properties(config, friction=1.0):
    """(name, stiffness, dissipation, static and dynamic friction) of every proximity
    geometry of the plant ``config`` builds on flat ground of ``friction``."""
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=Terrain.from_config(TerrainConfig(friction=friction)),
                      plant_config=config)
    inspector = biped.scene_graph.model_inspector()
    out = []
    for geometry in inspector.GetAllGeometryIds():
        props = inspector.GetProximityProperties(geometry)
        if props is None:
            continue
        mu = props.GetProperty("material", "coulomb_friction")
        out.append((inspector.GetName(geometry),
                    props.GetProperty("material", "point_contact_stiffness"),
                    props.GetProperty("material", "hunt_crossley_dissipation"),
                    mu.static_friction(), mu.dynamic_friction()))
    return out


def test_the_named_contact_reaches_every_sole_sphere_and_the_ground():
    dut = PlantConfig(contact_stiffness=3e4, contact_dissipation=4.0)
    rows = _properties(dut, friction=0.8)
    names = [row[0] for row in rows]
    assert names.count("ground") == 1 and len(rows) == 1 + 2 * len(SOLE_LAYOUTS["heel_toe"])
    for _, stiffness, dissipation, mu_static, mu_dynamic in rows:
        # Each side twice the pair's stiffness (combined in series: k k / (k + k) = k / 2).
        assert stiffness == 6e4 and dissipation == 4.0
        # sole_friction 0: the soles take the terrain's, so the pair's friction is it.
        assert mu_static == mu_dynamic == 0.8
    soled = _properties(dut.replace(sole_friction=1.0), friction=0.5)
    assert {row[3] for row in soled if row[0] != "ground"} == {1.0}
    assert [row[3] for row in soled if row[0] == "ground"] == [0.5]


def test_a_legacy_record_walks_exactly_on_drakes_default_contact(monkeypatch):
    """A record made before the contact was named (penetration allowance, no stiffness) is
    walked on what those genomes walked on: Drake's default proximity properties. The
    oracle builds the plant as the old code did (the URDF's spheres without properties,
    the ground with its friction only) and steps both the same way."""
    legacy = PlantConfig.from_record({"plant_time_step_s": 0.004,
                                      "contact_approximation": "lagged",
                                      "penetration_allowance_m": 0.002})
    assert legacy.contact_stiffness == LEGACY_CONTACT["contact_stiffness_n_per_m"] == 5e5
    assert legacy.contact_dissipation == 50.0 and legacy.sole_friction == 1.0

    def states(build_plant):
        builder = DiagramBuilder()
        plant = build_plant(builder)
        diagram = builder.Build()
        simulator = Simulator(diagram)
        context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
        q = plant.GetPositions(context)
        q[1] = -1.2  # the planar base's height (minus): dropped from 0.19 m onto its soles
        plant.SetPositions(context, q)
        plant.get_actuation_input_port().FixValue(context, np.zeros(7))
        simulator.AdvanceTo(0.6)
        return plant.GetPositions(context)

    def ours(builder):
        return add_biped(builder, terrain=Terrain.from_config(TerrainConfig()),
                         plant_config=legacy).plant

    def drakes_defaults(builder):
        # What add_biped did before: no contact properties, Drake's defaults fill them.
        import nmcpg_drake.model.biped as biped
        calls = []
        real = biped._urdf_text
        monkeypatch.setattr(biped, "_urdf_text", lambda layout, axis, material="": (
            calls.append(material) or real(layout, axis, "")))
        terrain = Terrain.from_config(TerrainConfig())
        monkeypatch.setattr(terrain, "add_to_plant", lambda plant, properties=None: (
            Terrain.add_to_plant(terrain, plant, None)))
        plant = add_biped(builder, terrain=terrain, plant_config=legacy).plant
        assert calls and calls[0]  # it did mean to write properties: they were dropped
        return plant

    mine = states(ours)
    np.testing.assert_array_equal(mine, states(drakes_defaults))
    # And the oracle is not blind: the named contact of the chosen numerics differs.
    assert not np.array_equal(mine, states(lambda builder: add_biped(
        builder, terrain=Terrain.from_config(TerrainConfig()),
        plant_config=legacy.replace(contact_stiffness=5e4, contact_dissipation=5.0)).plant))


def test_the_penetration_allowance_a_legacy_record_holds_is_read_and_dropped():
    with_pa = PlantConfig.from_record({"penetration_allowance_m": 0.01})
    assert with_pa == PlantConfig.from_record({}) == REFERENCE_PLANT
    file = GenomeFile(genome=Genome(), metadata={"numerics": PlantConfig().record()})
    assert file.numerics.plant == PlantConfig()


@pytest.mark.parametrize("field, value, message", [
    ("contact_stiffness", 0.0, "contact_stiffness must be in"),
    ("contact_stiffness", float("nan"), "contact_stiffness must be in"),
    ("contact_dissipation", -1.0, "contact_dissipation must be in"),
    ("stiction_tolerance", 0.0, "stiction_tolerance must be in"),
    ("sole_friction", 4.0, "sole_friction must be in"),
    ("time_step", 0.02, "time_step must be in"),
    ("discrete_contact_approximation", "convex",
     "unknown discrete_contact_approximation 'convex'"),
])
def test_bad_contact_values_are_refused(field, value, message):
    dut = PlantConfig().replace(**{field: value})
    with pytest.raises(ValueError, match=message):
        dut.validate()
    with pytest.raises(ValueError, match=message):
        add_biped(DiagramBuilder(), terrain=Terrain.from_config(TerrainConfig()),
                  plant_config=dut)


def test_unknown_numerics_in_a_record_are_refused():
    with pytest.raises(ValueError, match="unknown numerics warp_factor"):
        PlantConfig.from_record({"warp_factor": 9})
    # The robot is not numerics: a record of both is refused (a genome file holds them
    # apart, GenomeFile reads an older file's mix).
    with pytest.raises(ValueError, match="unknown numerics sole_contacts"):
        Numerics.from_record({**Numerics().record(), "sole_contacts": "heel_toe"})


def test_drakes_plant_config_is_embedded_whole():
    """The plant's step, contact approximation and stiction tolerance are Drake's own
    MultibodyPlantConfig fields, reaching the plant as set; another of its fields is
    recorded where it is not Drake's default, read back, and survives the pickling that
    takes a task to a worker."""
    dut = PlantConfig().replace(time_step=0.003, discrete_contact_approximation="sap",
                                penetration_allowance=0.002)
    assert dut.multibody.time_step == 0.003 and PlantConfig().multibody.time_step == 0.004
    plant = add_biped(DiagramBuilder(), terrain=Terrain.from_config(TerrainConfig()),
                      plant_config=dut).plant
    assert plant.time_step() == 0.003
    assert str(plant.get_discrete_contact_approximation()).endswith("kSap")
    record = dut.record()
    assert record["plant_time_step_s"] == 0.003 and record["contact_approximation"] == "sap"
    assert record["multibody_penetration_allowance"] == 0.002
    assert "multibody_penetration_allowance" not in PlantConfig().record()
    assert PlantConfig.from_record(record) == dut != PlantConfig()
    again = pickle.loads(pickle.dumps(Numerics(plant=dut)))
    assert again.plant == dut and again.plant.multibody.penetration_allowance == 0.002
    # The default is Drake's config with the chosen three set, the rest Drake's own.
    drake = multibody_config()
    assert [getattr(PlantConfig().multibody, name) for name in ("time_step",
            "discrete_contact_approximation", "stiction_tolerance")] == [0.004, "similar", 1e-4]
    assert PlantConfig().multibody.contact_model == drake.contact_model
