"""A 3D robot's diagram of parts with its waist posed by hand, for the sensors' tests."""

from pydrake.math import RollPitchYaw

from nmcpg_drake.builder import ControllerConfig, CpgBipedDiagram
from nmcpg_drake.model.biped import RobotConfig


def posed_waist(roll: float, pitch: float, yaw: float):
    """(built, context, the waist's rotation matrix in the world): the floating-base robot
    in its diagram of parts, the waist's orientation set to these roll-pitch-yaw angles
    (rad)."""
    built = CpgBipedDiagram(robot=RobotConfig(base="floating"),
                            controller_config=ControllerConfig(log_period=0.0))
    plant = built.biped.plant
    context = built.diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    q = plant.GetPositions(plant_context)
    q[:4] = RollPitchYaw(roll, pitch, yaw).ToQuaternion().wxyz()
    plant.SetPositions(plant_context, q)
    rotation = plant.EvalBodyPoseInWorld(plant_context, built.biped.waist).rotation().matrix()
    return built, context, rotation
