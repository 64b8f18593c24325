"""The speed sensor: the waist's forward speed, as a LeafSystem (ours: what the lean the
reflexes answer adds for a robot that festinates, ``InclineFeedback``), read as it is or as
its leaky mean over a time constant."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ._params import ParamsMixin
from .incline_neuron import TAU_RANGE, _incline_reading, leak_alpha


@dataclasses.dataclass(frozen=True, kw_only=True)
class SpeedSensorParams:
    time_constant: float = 0.0  # s, the mean's leak tau_v, [0, 2]; 0: the speed as it is

    def __post_init__(self):
        lo, hi = TAU_RANGE
        if not (math.isfinite(self.time_constant) and lo <= self.time_constant <= hi):
            raise ValueError(f"speed time constant must be in [{lo}, {hi}] s, got "
                             f"{self.time_constant}")

    def alpha(self, period: float) -> float:
        """The fraction of the gap to the speed the mean closes per period (1: none)."""
        return leak_alpha(self.time_constant, period)


class SpeedSensor(ParamsMixin, LeafSystem):
    """The forward speed (m/s) of one body: its origin's velocity along the world's +x (the
    course's direction), read straight from the plant state, as it is or as its leaky mean.

    The body is the one the base's joint carries (the waist): its origin's velocity is
    then one generalized velocity, whatever the configuration (the planar joint's forward
    velocity, the floating joint's translational x), found once by
    :func:`forward_speed_index`. A robot that has turned reads its speed along the course.

    The mean (ours, for a walker whose speed swings within each step): sampled every
    ``period`` P, m_k = m_{k-1} + alpha (v_k - m_{k-1}), alpha = 1 - exp(-P / tau_v), the
    exact discretization of tau_v dm/dt = v - m for a speed held over the period (the
    incline neuron's leak, ``incline_neuron``), set to the speed by an initialization
    event. With tau_v = 0 the output is the speed itself.

    .. pydrake_system::

        name: SpeedSensor
        input_ports:
        - plant_state
        output_ports:
        - forward_speed

    Input ports:
      plant_state (nq + nv): the plant's state.

    Output ports:
      forward_speed (1): [0] m_k, the mean the current speed advances the state to (with
        tau_v = 0 the body's origin's velocity along world +x itself; m/s).

    State (discrete, 1): m_{k-1} (m/s), advanced every ``period`` s. Parameters: one
    ``SpeedSensorParams``.
    """

    def __init__(self, *, num_plant_states: int, speed_index: int, period: float,
                 params: SpeedSensorParams = SpeedSensorParams()):
        super().__init__()
        if not 0 <= speed_index < num_plant_states:
            raise ValueError(f"speed_index must be in [0, {num_plant_states}), got "
                             f"{speed_index!r}")
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period}")
        self._speed_index = int(speed_index)
        self._period = float(period)
        self._declare_params(params)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._state_index = self.DeclareDiscreteState(BasicVector(np.zeros(1)))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)
        self.DeclareInitializationDiscreteUpdateEvent(self._initialize)
        self._speed_output = self.DeclareVectorOutputPort("forward_speed", 1,
                                                          self._calc_forward_speed)

    def get_plant_state_input_port(self):
        return self._state_input

    def get_forward_speed_output_port(self):
        return self._speed_output

    def _speed(self, context) -> float:
        return self._state_input.Eval(context)[self._speed_index]

    def _step(self, context) -> float:
        alpha = self.get_params(context).alpha(self._period)
        return _incline_reading(context.get_discrete_state(self._state_index).GetAtIndex(0),
                                self._speed(context), alpha, 0.0)[1]

    def _calc_forward_speed(self, context, output):
        output.SetAtIndex(0, self._step(context))

    def _discrete_update(self, context, discrete_state):
        discrete_state.get_mutable_vector(self._state_index).SetAtIndex(0, self._step(context))

    def _initialize(self, context, discrete_state):
        speed = self._speed(context)
        discrete_state.get_mutable_vector(self._state_index).SetAtIndex(0, speed)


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
