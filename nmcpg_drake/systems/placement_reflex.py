"""Foot placement by the body's speed, as a torque reflex beside the CPG (ours, since
2026-12-21) as a LeafSystem.

Walkers of every kind recover from a push by where they put the swing foot (Raibert's
hoppers; SIMBICON's swing-hip feedback, a target angle moved by the body's velocity). Fed
into the hip oscillators (``StanceFeedback``'s speed term) the body's speed moved these
gaits' phase as well as their step, and they bore gains too small to matter (the research
log, 2026-12-18 later and 2026-12-21). Here it is a torque on the swing leg's hip, added to
the actuators' torques, the CPG's rhythm left alone:

    T[hip_f] += -k (v - v_ref),   k = k_fast where v > v_ref, k_slow otherwise
                                                                  (while leg f is in the air)

with v the waist's forward speed (m/s, the world's x) and the torques extension-positive:
with k > 0 a walk faster than v_ref flexes the swing hip, reaching the foot further
forward. Two gains, because the two directions of a push asked for different signs when set
by hand on an evolved gait (the research log, 2026-12-21). A leg is in the air when the
generalized contact forces on its hip, knee and ankle sum to no more than ``threshold``
(``StanceFeedback``'s test). The genome's ``placement_reflex`` design choice turns it on
(0: off, the study's controller, every gain 0).
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import LEGS, NUM_OSCILLATORS
from .stance_feedback import _stands, check_leg_indices, check_speed_index

_SWING_HIPS = np.array([leg[0] for leg in LEGS])  # each leg's hip, in the torques' order


@dataclasses.dataclass(frozen=True, kw_only=True)
class PlacementReflexParams:
    fast_gain: float = 0.0  # N m s/m, k_fast (v above v_ref), signed; evolved in [-8, 8]
    slow_gain: float = 0.0  # N m s/m, k_slow (v at or below v_ref), signed; evolved in [-8, 8]
    speed_ref: float = 0.3  # m/s, v_ref, finite; evolved in [0, 0.6]
    threshold: float = 1.0  # N m, a leg stands above this sum of |contact torques|, > 0

    def __post_init__(self):
        for name in ("fast_gain", "slow_gain", "speed_ref"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"placement reflex {name} must be finite, got "
                                 f"{getattr(self, name)}")
        if not (math.isfinite(self.threshold) and self.threshold > 0):
            raise ValueError(f"placement reflex threshold must be > 0 N m, got "
                             f"{self.threshold}")

    @property
    def active(self) -> bool:
        """Whether it adds anything (reads the contact forces) at all."""
        return self.fast_gain != 0.0 or self.slow_gain != 0.0

    @property
    def kernel_args(self) -> tuple:
        """The arguments of :func:`_placement_torques` after the contact forces, the legs'
        indices and the forward speed."""
        return (float(self.threshold), float(self.fast_gain), float(self.slow_gain),
                float(self.speed_ref))


@numba.njit(cache=True)
def _placement_torques(contact_forces, leg_indices, forward_speed, threshold, fast_gain,
                       slow_gain, speed_ref):
    """The reflex's torques (7, N m; compiled): the module's formula on each leg in the
    air, 0 elsewhere."""
    torques = np.zeros(NUM_OSCILLATORS)
    excess = forward_speed - speed_ref
    torque = -(fast_gain if excess > 0.0 else slow_gain) * excess
    for f in range(leg_indices.shape[0]):
        if not _stands(contact_forces, leg_indices, f, threshold):
            torques[_SWING_HIPS[f]] = torque
    return torques


def placement_torques(contact_forces, leg_velocity_indices, forward_speed: float,
                      params: PlacementReflexParams) -> np.ndarray:
    """The reflex's torques (7, N m) from the generalized contact forces (nv), the legs'
    velocity indices and the waist's forward speed (m/s)."""
    forces = np.asarray(contact_forces, dtype=float)
    return _placement_torques(forces, check_leg_indices(leg_velocity_indices, forces.size),
                              float(forward_speed), *params.kernel_args)


class PlacementReflex(ParamsMixin, LeafSystem):
    """T[hip_f] = -k (v - v_ref) on the hip of each leg f in the air (k = k_fast above
    v_ref, k_slow otherwise), 0 on every other joint; sampled every ``period`` and held.

    .. pydrake_system::

        name: PlacementReflex
        input_ports:
        - contact_forces
        - plant_state
        output_ports:
        - torques

    Input ports: contact_forces (nv) and plant_state (nq + nv), as ``StanceFeedback``'s
    (leg f's joints at ``leg_velocity_indices[f]``; the waist's forward velocity v, m/s, at
    [forward_speed_index]).

    Output ports:
      torques (7): T_j (N m, extension-positive, ``biped.JOINTS`` order), the reflex's
        share of the joint torques (``AntagonisticActuator``'s are the rest). A state
        output port: it depends on the state alone.

    State (discrete): the torques (7, N m), 0 at the start, set every ``period`` s (from
    t = 0) from the inputs sampled then, as the CPG's update samples its own (so that the
    fused ``CpgController`` computes the same). Parameters: one ``PlacementReflexParams``
    (``set_params``).
    """

    def __init__(self, *, params: PlacementReflexParams = PlacementReflexParams(),
                 num_velocities: int, leg_velocity_indices, num_plant_states: int,
                 forward_speed_index: int, period: float):
        super().__init__()
        if not (math.isfinite(period) and period > 0):
            raise ValueError(f"period must be > 0 s, got {period}")
        self._legs = check_leg_indices(leg_velocity_indices, num_velocities)
        self._speed_index = check_speed_index(forward_speed_index, num_plant_states)
        self._declare_params(params)
        self._forces_input = self.DeclareVectorInputPort("contact_forces", num_velocities)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._torques_index = self.DeclareDiscreteState(NUM_OSCILLATORS)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update_torques)
        self._torques_output = self.DeclareStateOutputPort("torques", self._torques_index)

    def get_contact_forces_input_port(self):
        return self._forces_input

    def get_plant_state_input_port(self):
        return self._state_input

    def get_torques_output_port(self):
        return self._torques_output

    def _update_torques(self, context, discrete_state):
        params = self.get_params(context)
        if not params.active:
            discrete_state.set_value(self._torques_index, np.zeros(NUM_OSCILLATORS))
            return
        discrete_state.set_value(self._torques_index, _placement_torques(
            self._forces_input.Eval(context), self._legs,
            self._state_input.Eval(context)[self._speed_index], *params.kernel_args))
