"""The roll sensor: a body's lateral tilt relative to gravity, as a LeafSystem (ours: what a
robot in 3D senses of its sway)."""

from __future__ import annotations

import math

from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem


class RollSensor(LeafSystem):
    """Roll (rad) of one body about its own forward axis, positive leaning right.

    roll = atan2(y_B . z_W, z_B . z_W) (y_B, z_B the body's left and up axes): the roll of
    the body's roll-pitch-yaw angles, so a robot's lateral tilt whatever its heading and
    pitch (a robot that has turned still reads its own sway). +y is the robot's left, so a
    body leaning to its right (its weight over the right foot) reads > 0. On the planar
    base it is exactly 0.

    .. pydrake_system::

        name: RollSensor
        input_ports:
        - body_poses
        output_ports:
        - roll

    Input ports:
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses`` output.

    Output ports:
      roll (1): [0] roll of body ``body_index`` (rad), in (-pi, pi].
    """

    def __init__(self, *, body_index: int):
        super().__init__()
        self._body_index = int(body_index)
        self._poses_input = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._roll_output = self.DeclareVectorOutputPort("roll", 1, self._calc_roll)

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_roll_output_port(self):
        return self._roll_output

    def _calc_roll(self, context, output):
        output.SetAtIndex(0, roll(self._poses_input.Eval(context)[self._body_index]))


def roll(X_WB: RigidTransform) -> float:
    """A body's roll (rad) from its pose in the world, positive leaning right."""
    rotation = X_WB.rotation().matrix()
    return math.atan2(rotation[2, 1], rotation[2, 2])
