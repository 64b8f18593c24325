"""The speed sensor: the waist's forward speed, as a LeafSystem (ours: what the lean the
reflexes answer adds for a robot that festinates, ``InclineFeedback``)."""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import LeafSystem


class SpeedSensor(LeafSystem):
    """The forward speed (m/s) of one body: its origin's velocity along the world's +x (the
    course's direction), read straight from the plant state.

    The body is the one the base's joint carries (the waist): its origin's velocity is
    then one generalized velocity, whatever the configuration (the planar joint's forward
    velocity, the floating joint's translational x), found once by
    :func:`forward_speed_index`. A robot that has turned reads its speed along the course.

    .. pydrake_system::

        name: SpeedSensor
        input_ports:
        - plant_state
        output_ports:
        - forward_speed

    Input ports:
      plant_state (nq + nv): the plant's state.

    Output ports:
      forward_speed (1): [0] the body's origin's velocity along world +x (m/s).
    """

    def __init__(self, *, num_plant_states: int, speed_index: int):
        super().__init__()
        if not 0 <= speed_index < num_plant_states:
            raise ValueError(f"speed_index must be in [0, {num_plant_states}), got "
                             f"{speed_index!r}")
        self._speed_index = int(speed_index)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._speed_output = self.DeclareVectorOutputPort("forward_speed", 1,
                                                          self._calc_forward_speed)

    def get_plant_state_input_port(self):
        return self._state_input

    def get_forward_speed_output_port(self):
        return self._speed_output

    def _calc_forward_speed(self, context, output):
        output.SetAtIndex(0, self._state_input.Eval(context)[self._speed_index])


def forward_speed_index(plant, body, *, trials: int = 8, seed: int = 0) -> int:
    """The index i in the plant state [q; v] with v_WBo . x_W = state[i] (``body``'s origin's
    forward velocity), checked at random configurations; raises ValueError if no one
    generalized velocity is that speed (a body the base's joint does not carry)."""
    from pydrake.multibody.tree import JacobianWrtVariable

    context = plant.CreateDefaultContext()
    nq = plant.num_positions()
    q0 = plant.GetPositions(context)
    rng = np.random.default_rng(seed)
    index = None
    for trial in range(trials + 1):
        q = q0 if trial == 0 else q0 + rng.uniform(-0.5, 0.5, nq)
        plant.SetPositions(context, q)
        row = plant.CalcJacobianTranslationalVelocity(
            context, JacobianWrtVariable.kV, body.body_frame(), np.zeros(3),
            plant.world_frame(), plant.world_frame())[0]
        ones = np.flatnonzero(np.abs(row - 1.0) < 1e-12)
        if ones.size != 1 or np.abs(np.delete(row, ones)).max(initial=0.0) > 1e-12 or (
                index is not None and ones[0] != index):
            raise ValueError(f"no one generalized velocity is body {body.name()!r}'s "
                             f"forward speed")
        index = int(ones[0])
    return nq + index
