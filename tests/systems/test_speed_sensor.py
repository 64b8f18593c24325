import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from nmcpg_drake.model.biped import RobotConfig, add_biped
from nmcpg_drake.model.terrain import Terrain
from nmcpg_drake.systems.speed_sensor import SpeedSensor, forward_speed_index


def test_it_reads_the_state_at_its_index():
    dut = SpeedSensor(num_plant_states=6, speed_index=4)
    context = dut.CreateDefaultContext()
    dut.get_plant_state_input_port().FixValue(context, [0.1, 0.2, 0.3, 0.4, 0.37, -2.0])
    np.testing.assert_allclose(dut.get_forward_speed_output_port().Eval(context), [0.37])


def test_bad_index_raises():
    with pytest.raises(ValueError, match=r"speed_index must be in \[0, 6\), got 6"):
        SpeedSensor(num_plant_states=6, speed_index=6)


def _biped(base):
    return add_biped(DiagramBuilder(), terrain=Terrain(segments=[(1.0, 0.0)]),
                     robot=RobotConfig(base=base))


@pytest.mark.parametrize("base", ["planar", "floating"])
def test_the_index_holds_the_waists_forward_velocity(base):
    """Against the plant's own kinematics: the waist's origin's velocity in the world, at
    random states (the configuration does not change which velocity it is)."""
    biped = _biped(base)
    plant = biped.plant
    index = forward_speed_index(plant, biped.waist)
    context = plant.CreateDefaultContext()
    rng = np.random.default_rng(3)
    q0 = plant.GetPositions(context)
    for _ in range(4):
        q = q0 + rng.uniform(-0.4, 0.4, q0.size)
        if base == "floating":
            q[:4] /= np.linalg.norm(q[:4])
        plant.SetPositions(context, q)
        plant.SetVelocities(context, rng.uniform(-1.0, 1.0, plant.num_velocities()))
        velocity = plant.EvalBodySpatialVelocityInWorld(context, biped.waist)
        state = plant.GetPositionsAndVelocities(context)
        assert state[index] == pytest.approx(velocity.translational()[0], abs=1e-12)


def test_a_body_the_base_does_not_carry_raises():
    biped = _biped("floating")
    with pytest.raises(ValueError, match="is body 'left_shank'"):
        forward_speed_index(biped.plant, biped.plant.GetBodyByName("left_shank"))
