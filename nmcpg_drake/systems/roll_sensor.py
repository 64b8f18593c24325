"""The roll sensor: a body's lateral tilt relative to gravity, and its heading, as a
LeafSystem (ours, since 2026-12-18, the heading since 2026-12-21; what a robot in 3D senses
of its sway and of its turning)."""

from __future__ import annotations

import math

from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem


class RollSensor(LeafSystem):
    """Roll (rad) of one body about its own forward axis, positive leaning right, and its
    heading (yaw, rad) from the world's forward axis, positive turned left.

    roll = atan2(y_B . z_W, z_B . z_W) (y_B, z_B the body's left and up axes): the roll of
    the body's roll-pitch-yaw angles, so a robot's lateral tilt whatever its heading and
    pitch (a robot that has turned still reads its own sway). +y is the robot's left, so a
    body leaning to its right (its weight over the right foot) reads > 0. On the planar
    base it is exactly 0.

    yaw = atan2(x_B . y_W, x_B . x_W) (x_B the body's forward axis): the yaw of the same
    roll-pitch-yaw angles, the heading from the world's +x, the course's direction (a trial
    starts facing it), positive turned to the left; exactly 0 on the planar base.

    .. pydrake_system::

        name: RollSensor
        input_ports:
        - body_poses
        output_ports:
        - roll
        - yaw

    Input ports:
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses`` output.

    Output ports:
      roll (1): [0] roll of body ``body_index`` (rad), in (-pi, pi].
      yaw (1): [0] yaw of body ``body_index`` (rad), in (-pi, pi].
    """

    def __init__(self, *, body_index: int):
        super().__init__()
        self._body_index = int(body_index)
        self._poses_input = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._roll_output = self.DeclareVectorOutputPort("roll", 1, self._calc_roll)
        self._yaw_output = self.DeclareVectorOutputPort("yaw", 1, self._calc_yaw)

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_roll_output_port(self):
        return self._roll_output

    def get_yaw_output_port(self):
        return self._yaw_output

    def _calc_roll(self, context, output):
        output.SetAtIndex(0, roll(self._poses_input.Eval(context)[self._body_index]))

    def _calc_yaw(self, context, output):
        output.SetAtIndex(0, yaw(self._poses_input.Eval(context)[self._body_index]))


def roll(X_WB: RigidTransform) -> float:
    """A body's roll (rad) from its pose in the world, positive leaning right."""
    rotation = X_WB.rotation().matrix()
    return math.atan2(rotation[2, 1], rotation[2, 2])


def yaw(X_WB: RigidTransform) -> float:
    """A body's heading (rad) from its pose in the world: from +x, positive turned left."""
    rotation = X_WB.rotation().matrix()
    return math.atan2(rotation[1, 0], rotation[0, 0])
