"""The incline sensor: a body's sagittal pitch relative to gravity, as a LeafSystem."""

from __future__ import annotations

import math

import numba
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem


class InclineSensor(LeafSystem):
    """Pitch (rad) of one body's up axis from the vertical, positive leaning forward.

    pitch = atan2(-x_B . z_W, +-|(y_B . z_W, z_B . z_W)|), the sign that of z_B . z_W: the
    pitch of the body's roll-pitch-yaw angles (the tilt of its forward axis x_B below the
    horizontal), taken over (-pi, pi] with the roll within +-90 deg. It reads the world's
    up axis in the body's frame only, so it is the same whatever the body's heading (a robot
    in 3D that has turned still reads its own lean) and its roll (the study's torso, rolling
    on the forward axis, still reads the waist's pitch); on the planar base it is
    atan2(z_B . x_W, z_B . z_W), the angle in the world's x-z plane. It is independent of
    the ground under the robot: on a slope an upright body reads 0.

    Two ways to read it, the same angle: from the body's pose (any base), or, given a
    ``pitch_map`` (:func:`planar_pitch_map`: a robot whose every joint turns about the
    pitch axis, the planar base), as the sum of the joint angles from the world to the
    body, straight from the plant state. The second needs no pose kinematics and no
    abstract port, which matters in the GA's inner loop.

    .. pydrake_system::

        name: InclineSensor
        input_ports:
        - body_poses (or plant_state, with a pitch_map)
        output_ports:
        - incline

    Input ports:
      body_poses (abstract, list of RigidTransform): the plant's ``body_poses`` output;
        declared when ``pitch_map`` is None.
      plant_state (nq + nv): the plant's state; declared when ``pitch_map`` is given.

    Output ports:
      incline (1): [0] pitch of the body (rad), in (-pi, pi] from the pose, [-pi, pi) from
        the state.
    """

    def __init__(self, *, body_index: int, pitch_map=None):
        super().__init__()
        self._body_index = int(body_index)
        self._pitch_map = None if pitch_map is None else np.asarray(pitch_map, dtype=float)
        self._poses_input = self._state_input = None
        if self._pitch_map is None:
            self._poses_input = self.DeclareAbstractInputPort(
                "body_poses", AbstractValue.Make([RigidTransform()]))
        else:
            self._state_input = self.DeclareVectorInputPort("plant_state",
                                                            self._pitch_map.size)
        self._incline_output = self.DeclareVectorOutputPort("incline", 1, self._calc_incline)

    def get_body_poses_input_port(self):
        return self._poses_input

    def get_plant_state_input_port(self):
        return self._state_input

    def get_incline_output_port(self):
        return self._incline_output

    def _calc_incline(self, context, output):
        if self._pitch_map is None:
            value = pitch(self._poses_input.Eval(context)[self._body_index])
        else:
            value = state_pitch(self._state_input.Eval(context), self._pitch_map)
        output.SetAtIndex(0, value)


def pitch(X_WB: RigidTransform) -> float:
    """A body's pitch (rad) from its pose in the world, positive leaning forward, whatever
    its heading and roll."""
    up = X_WB.rotation().matrix()[2]  # the world's up axis in the body's frame
    return math.atan2(-up[0], math.copysign(math.hypot(up[1], up[2]), up[2]))


@numba.njit(cache=True)
def state_pitch(state, pitch_map):
    """A body's pitch (rad, in [-pi, pi)) from the plant state of a robot whose joints all
    turn about the pitch axis: the signed sum of the angles on its chain (compiled)."""
    angle = 0.0
    for i in range(pitch_map.shape[0]):
        if pitch_map[i] != 0.0:
            angle += pitch_map[i] * state[i]
    return angle - 2.0 * math.pi * math.floor(angle / (2.0 * math.pi) + 0.5)


def planar_pitch_map(plant, body, *, trials: int = 8, seed: int = 0) -> np.ndarray | None:
    """The row ``a`` over the plant state with pitch(body) = a . x, or None if the plant is
    not such a robot (e.g. a floating base).

    Each coefficient is the pitch's derivative along one position, -1, 0 or +1, found at
    the zero configuration and then checked against the pose at random configurations.
    """
    context = plant.CreateDefaultContext()
    nq, nv = plant.num_positions(), plant.num_velocities()
    q0 = plant.GetPositions(context)

    def body_pitch(q):
        plant.SetPositions(context, q)
        return pitch(plant.EvalBodyPoseInWorld(context, body))

    step = 1e-4
    row = np.zeros(nq + nv)
    for i in range(nq):
        dq = np.zeros(nq)
        dq[i] = step
        derivative = (body_pitch(q0 + dq) - body_pitch(q0 - dq)) / (2 * step)
        row[i] = round(derivative)
        if abs(derivative - row[i]) > 1e-6:
            return None
    rng = np.random.default_rng(seed)
    for _ in range(trials):
        q = q0 + rng.uniform(-0.5, 0.5, nq)
        if abs(state_pitch(np.concatenate([q, np.zeros(nv)]), row) - body_pitch(q)) > 1e-9:
            return None
    return row
