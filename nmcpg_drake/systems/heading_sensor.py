"""The heading sensor: a body's turn about the vertical from the course's direction, as a
LeafSystem (ours: what a robot in 3D senses of its heading, as a compass or an IMU's yaw
would)."""

from __future__ import annotations

import math

from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem


class HeadingSensor(LeafSystem):
    """Heading (rad) of one body: its turn about the world's vertical from the world's +x,
    the direction every trial starts facing and every course runs along.

    heading = atan2(x_B . y_W, x_B . x_W) (x_B the body's forward axis): the yaw of the
    body's roll-pitch-yaw angles, so a body that rolls or pitches without turning reads
    0. Positive is turned to the robot's left (counter-clockwise seen from above). On the
    planar base it is exactly 0.

    .. pydrake_system::

        name: HeadingSensor
        input_ports:
        - body_poses
        output_ports:
        - heading

    Input ports:
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses`` output.

    Output ports:
      heading (1): [0] heading of body ``body_index`` (rad), in (-pi, pi].
    """

    def __init__(self, *, body_index: int):
        super().__init__()
        self._body_index = int(body_index)
        self._poses_input = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._heading_output = self.DeclareVectorOutputPort("heading", 1,
                                                            self._calc_heading)

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_heading_output_port(self):
        return self._heading_output

    def _calc_heading(self, context, output):
        output.SetAtIndex(0, heading(self._poses_input.Eval(context)[self._body_index]))


def heading(X_WB: RigidTransform) -> float:
    """A body's heading (rad) from its pose in the world, positive turned left."""
    rotation = X_WB.rotation().matrix()
    return math.atan2(rotation[1, 0], rotation[0, 0])
