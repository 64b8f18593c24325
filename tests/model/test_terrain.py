import math

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.model.biped import add_biped
from nmcpg_drake.model.terrain import Terrain, TerrainConfig


def test_slope_profile():
    dut = Terrain.from_config(TerrainConfig(kind="slope", slope_deg=5.0))
    x = np.array([-1.0, 0.0, 2.0])
    np.testing.assert_allclose(dut.height(x), x * math.tan(math.radians(5)))
    np.testing.assert_allclose(dut.distance_along(x), x / math.cos(math.radians(5)))
    np.testing.assert_allclose(dut.slope_at(x), math.radians(5))


def test_compound_profile():
    dut = Terrain(segments=[(2.0, -5.0), (3.0, 0.0), (4.0, 10.0)])
    a, c = math.radians(-5), math.radians(10)
    x1 = 2 * math.cos(a)
    x2 = x1 + 3
    assert dut.height(x1) == pytest.approx(2 * math.sin(a))
    assert dut.height(x2) == pytest.approx(2 * math.sin(a))
    assert dut.distance_along(x1) == pytest.approx(2.0)
    assert dut.distance_along(x2) == pytest.approx(5.0)
    assert dut.distance_along(x2 + 4 * math.cos(c)) == pytest.approx(9.0)
    assert dut.height(x2 + 1.0) == pytest.approx(2 * math.sin(a) + math.tan(c))
    np.testing.assert_allclose(dut.slope_at(np.array([0.5, x1 + 1, x2 + 1])), [a, 0.0, c])
    # Past the last stretch the ground continues it.
    assert dut.distance_along(x2 + 10) == pytest.approx(5.0 + 10 / math.cos(c))


@pytest.mark.parametrize("config", [TerrainConfig(kind="flat"),
                                    TerrainConfig(kind="slope", slope_deg=-5.0),
                                    TerrainConfig(kind="compound")])
def test_geometry_matches_profile(config):
    """A sole sphere placed on the profile touches the collision geometry, just there."""
    terrain = Terrain.from_config(config)
    builder = DiagramBuilder()
    biped = add_biped(builder, terrain=terrain)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant = biped.plant
    plant.get_actuation_input_port().FixValue(plant.GetMyMutableContextFromRoot(context),
                                              np.zeros(7))
    biped.set_pose(context, joint_angles=np.zeros(7))
    query = plant.get_geometry_query_input_port().Eval(plant.GetMyContextFromRoot(context))
    distances = [p.distance for p in query.ComputeSignedDistancePairwiseClosestPoints(0.05)]
    assert min(distances) == pytest.approx(0.0005, abs=2e-4)  # set_pose's clearance


def test_bad_terrain_raises():
    with pytest.raises(ValueError, match="unknown terrain 'ice'"):
        Terrain.from_config(TerrainConfig(kind="ice"))
    with pytest.raises(ValueError, match="within"):
        Terrain(segments=[(1.0, 60.0)])
    with pytest.raises(ValueError, match="length must be > 0"):
        Terrain(segments=[(0.0, 0.0)])
    with pytest.raises(ValueError, match="friction"):
        Terrain(segments=[(1.0, 0.0)], friction=0.0)
