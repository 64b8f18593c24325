"""The incline sensor: a body's sagittal pitch relative to gravity, as a LeafSystem."""

from __future__ import annotations

import math

from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem


class InclineSensor(LeafSystem):
    """Pitch (rad) of one body's up axis from the vertical, positive leaning forward.

    pitch = atan2(z_B . x_W, z_B . z_W): the angle, in the world's x-z plane, from the world's
    up axis to the body's up axis z_B; +x is forward, so a body leaning forward reads > 0.
    It is independent of the ground under the robot: on a slope an upright body reads 0.

    .. pydrake_system::

        name: InclineSensor
        input_ports:
        - body_poses
        output_ports:
        - incline

    Input ports:
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses`` output.

    Output ports:
      incline (1): [0] pitch of the body (rad), in (-pi, pi].
    """

    def __init__(self, *, body_index: int):
        super().__init__()
        self._body_index = int(body_index)
        self._poses_input = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._incline_output = self.DeclareVectorOutputPort("incline", 1, self._calc_incline)

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_incline_output_port(self):
        return self._incline_output

    def _calc_incline(self, context, output):
        output.SetAtIndex(0, pitch(self._poses_input.Eval(context)[self._body_index]))


def pitch(X_WB: RigidTransform) -> float:
    """A body's pitch (rad) from its pose in the world, positive leaning forward."""
    rotation = X_WB.rotation().matrix()
    return math.atan2(rotation[0, 2], rotation[2, 2])
