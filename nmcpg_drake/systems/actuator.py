"""Antagonistic muscle-like actuators: torque from each oscillator's two neurons."""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import NUM_NEURONS, NUM_OSCILLATORS


@dataclasses.dataclass(frozen=True, kw_only=True)
class ActuatorParams:
    gains: np.ndarray  # N m, (7,) p_j per joint, >= 0; evolved per joint group
    effort_limits: np.ndarray  # N m, (7,) saturation |T_j| <= limit_j, > 0 (URDF efforts)
    cocontraction: np.ndarray = None  # N m/rad, (7,) k_j >= 0; None or zeros: off

    def __post_init__(self):
        gains = np.asarray(self.gains, dtype=float)
        limits = np.asarray(self.effort_limits, dtype=float)
        cocontraction = (np.zeros(NUM_OSCILLATORS) if self.cocontraction is None
                         else np.asarray(self.cocontraction, dtype=float))
        for name, value in (("gains", gains), ("effort_limits", limits),
                            ("cocontraction", cocontraction)):
            if value.shape != (NUM_OSCILLATORS,):
                raise ValueError(f"actuator {name} needs {NUM_OSCILLATORS} values")
        if np.any(gains < 0):
            raise ValueError("actuator gains p must be >= 0")
        if np.any(limits <= 0):
            raise ValueError("actuator effort limits must be > 0")
        if np.any(cocontraction < 0):
            raise ValueError("co-contraction stiffness must be >= 0")
        object.__setattr__(self, "gains", gains)
        object.__setattr__(self, "effort_limits", limits)
        object.__setattr__(self, "cocontraction", cocontraction)


class AntagonisticActuator(ParamsMixin, LeafSystem):
    """T_j = sat( p_j (y_ext,j - y_flex,j) - k_j (y_ext,j + y_flex,j) q_j ), |T_j| <= limit_j.

    The first term is the study's torque; the second, optional, is co-contraction
    stiffness: joint stiffness about 0 grows with the pair's co-activation. Torques are
    extension-positive, in ``biped.JOINTS`` order (the plant's actuation order).

    .. pydrake_system::

        name: AntagonisticActuator
        input_ports:
        - neuron_outputs
        - joint_angles (only with use_cocontraction=True)
        output_ports:
        - torques

    Input ports:
      neuron_outputs (14): y_i of the CPG (1), neuron order.
      joint_angles (7): q_j (rad), declared only when ``use_cocontraction``.

    Output ports:
      torques (7): T_j (N m). Without co-contraction it depends on neuron_outputs alone,
        so it is recomputed only when the (discrete) CPG updates, not at every plant step.
    """

    def __init__(self, *, params: ActuatorParams, use_cocontraction: bool = False):
        super().__init__()
        self._declare_params(params)
        self._y_input = self.DeclareVectorInputPort("neuron_outputs", NUM_NEURONS)
        prerequisites = {self.input_port_ticket(self._y_input.get_index())}
        self._angles_input = None
        if use_cocontraction:
            self._angles_input = self.DeclareVectorInputPort("joint_angles", NUM_OSCILLATORS)
            prerequisites.add(self.input_port_ticket(self._angles_input.get_index()))
        prerequisites.add(self.all_parameters_ticket())
        self._torques_output = self.DeclareVectorOutputPort(
            "torques", NUM_OSCILLATORS, self._calc_torques, prerequisites_of_calc=prerequisites)

    def get_neuron_outputs_input_port(self):
        return self._y_input

    def get_joint_angles_input_port(self):
        return self._angles_input

    def get_torques_output_port(self):
        return self._torques_output

    def _calc_torques(self, context, output):
        angles = None if self._angles_input is None else self._angles_input.Eval(context)
        output.SetFromVector(antagonistic_torques(self._y_input.Eval(context),
                                                  self.get_params(context), angles))


def antagonistic_torques(y, params: ActuatorParams, joint_angles=None) -> np.ndarray:
    """Joint torques T (7, N m) from the neuron outputs y (14); co-contraction when
    ``joint_angles`` (7, rad) are given."""
    use_angles = joint_angles is not None
    return _antagonistic_torques(
        np.asarray(y, dtype=float), params.gains, params.effort_limits, params.cocontraction,
        np.asarray(joint_angles, dtype=float) if use_angles else _NO_ANGLES, use_angles)


_NO_ANGLES = np.zeros(NUM_OSCILLATORS)


@numba.njit(cache=True)
def _antagonistic_torques(y, gains, effort_limits, cocontraction, joint_angles, use_angles):
    """T_j (compiled), the docstring's formula; co-contraction only with ``use_angles``."""
    torque = np.empty(gains.shape[0])
    for j in range(gains.shape[0]):
        extensor, flexor = y[2 * j], y[2 * j + 1]
        t = gains[j] * (extensor - flexor)
        if use_angles:
            t -= cocontraction[j] * (extensor + flexor) * joint_angles[j]
        torque[j] = min(max(t, -effort_limits[j]), effort_limits[j])
    return torque
