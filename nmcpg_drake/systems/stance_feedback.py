"""Stance feedback to the leg oscillators (ours, since 2026-12-18) as a LeafSystem.

Load and stance afferents are what make the walking CPGs of the field robust to pushes and
uneven ground: a leg that bears the body keeps its extensors on and its swing from starting
(Ekeberg and Pearson's load reflexes, the stance-phase reflexes of Geyer and Herr's walker,
Taga's ground-contact input to the oscillators). The study's circuit reads only the hip
angles. A leg stands here when the ground pushes on it: the generalized contact forces on
its hip, knee and ankle (the plant's ``generalized_contact_forces`` output, what joint
torque sensors read less the actuation) are exactly zero while its foot is in the air, and
their sum of magnitudes exceeds ``threshold`` in stance (on the walk of
``runs/stage1_walk_varied_mean``'s champion, 10 s on flat ground sampled every control
period: 0 in every sample with the foot in the air, above 1 N m in 99.9 % of those with it
on the ground, 9 N m at the 5th percentile). A standing
leg feeds each of its hip, knee and ankle oscillators

    feed[ext(j)] = +k_j s_f,   feed[flex(j)] = -k_j s_f        (s_f = 1 if leg f stands)

with one signed gain per joint group (left/right symmetric), nothing to the torso.

A leg in the air is placed by the body's speed (ours, since 2026-12-18): foot placement is
how walkers of every kind recover from a push (Raibert's hoppers, SIMBICON's swing-hip
feedback, the speed term of Geyer and Herr's swing leg), and nothing in the study's circuit
senses speed. The swing leg's hip oscillator is fed

    feed[flex(hip_f)] = +k_v (v - v_ref),   feed[ext(hip_f)] = -k_v (v - v_ref)
                                                                  (while leg f is in the air)

with v the waist's forward speed (m/s, the world's x) and k_v signed: positive, a walk
faster than v_ref flexes the swing hip more, reaching the foot further forward. The
genome's ``stance_feedback`` design choice turns these on: 0 none (the study's circuit,
every gain 0), 1 the standing legs' gains, 2 those and the swing hip's speed feedback.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import LEGS, NUM_NEURONS, ext, flex

NUM_LEG_JOINTS = 3  # hip, knee, ankle


@dataclasses.dataclass(frozen=True, kw_only=True)
class StanceFeedbackParams:
    gains: tuple = (0.0, 0.0, 0.0)  # 1, (hip, knee, ankle) gains k_j, signed; evolved in [-2, 2]
    threshold: float = 1.0  # N m, a leg stands above this sum of |contact torques|, > 0
    speed_gain: float = 0.0  # s/m, the swing hip's speed gain k_v, signed; evolved in [-0.25, 0.25]
    speed_ref: float = 0.3  # m/s, the speed v_ref it holds, finite; evolved in [0, 0.6]

    def __post_init__(self):
        gains = tuple(float(g) for g in self.gains)
        if len(gains) != NUM_LEG_JOINTS or not all(math.isfinite(g) for g in gains):
            raise ValueError(f"stance feedback needs three finite gains (hip, knee, ankle), "
                             f"got {self.gains!r}")
        if not (math.isfinite(self.threshold) and self.threshold > 0):
            raise ValueError(f"stance threshold must be > 0 N m, got {self.threshold}")
        if not (math.isfinite(self.speed_gain) and math.isfinite(self.speed_ref)):
            raise ValueError(f"the speed gain and reference must be finite, got "
                             f"{self.speed_gain} and {self.speed_ref}")
        object.__setattr__(self, "gains", gains)

    @property
    def active(self) -> bool:
        """Whether it feeds anything (reads the contact forces) at all."""
        return any(self.gains) or self.speed_gain != 0.0

    @property
    def kernel_args(self) -> tuple:
        """The arguments of :func:`_stance_feedback` after the contact forces, the legs'
        indices and the forward speed."""
        return (float(self.threshold), np.array(self.gains), float(self.speed_gain),
                float(self.speed_ref))


_LEG_EXT = np.array([[ext(j) for j in leg] for leg in LEGS])  # (2 legs, hip/knee/ankle)
_LEG_FLEX = np.array([[flex(j) for j in leg] for leg in LEGS])


@numba.njit(cache=True)
def _stands(contact_forces, leg_indices, f, threshold):
    """Whether leg f stands (compiled): the magnitudes of the generalized contact forces at
    ``leg_indices[f]`` (its hip, knee, ankle) sum above ``threshold``."""
    load = 0.0
    for k in range(leg_indices.shape[1]):
        load += abs(contact_forces[leg_indices[f, k]])
    return load > threshold


@numba.njit(cache=True)
def _stance_feedback(contact_forces, leg_indices, forward_speed, threshold, gains,
                     speed_gain, speed_ref):
    """feed (14) (compiled) from the generalized contact forces and the waist's forward
    speed: leg f stands where the magnitudes at ``leg_indices[f]`` (its hip, knee, ankle)
    sum above ``threshold``, and is in the air otherwise."""
    feed = np.zeros(NUM_NEURONS)
    swing = speed_gain * (forward_speed - speed_ref)
    for f in range(_LEG_EXT.shape[0]):
        if _stands(contact_forces, leg_indices, f, threshold):
            for k in range(_LEG_EXT.shape[1]):
                feed[_LEG_EXT[f, k]] = gains[k]
                feed[_LEG_FLEX[f, k]] = -gains[k]
        else:
            feed[_LEG_EXT[f, 0]] = -swing
            feed[_LEG_FLEX[f, 0]] = swing
    return feed


def check_leg_indices(leg_velocity_indices, num_velocities: int) -> np.ndarray:
    """The legs' joints' velocity indices as a (2, 3) integer array, each in [0, nv)."""
    indices = np.asarray(leg_velocity_indices)
    if indices.shape != (len(LEGS), NUM_LEG_JOINTS) or not np.all(
            (indices >= 0) & (indices < num_velocities)):
        raise ValueError(f"leg_velocity_indices needs the left and right legs' hip, knee and "
                         f"ankle velocity indices, each in [0, {num_velocities})")
    return indices.astype(np.int64)


def check_speed_index(forward_speed_index, num_plant_states: int) -> int:
    """The waist's forward velocity's index in the plant state, in [0, nq + nv)."""
    if not (isinstance(forward_speed_index, (int, np.integer))
            and 0 <= forward_speed_index < num_plant_states):
        raise ValueError(f"forward_speed_index must be an index into the plant state, in "
                         f"[0, {num_plant_states}), got {forward_speed_index!r}")
    return int(forward_speed_index)


def stance_feedback(contact_forces, leg_velocity_indices, forward_speed: float,
                    params: StanceFeedbackParams) -> np.ndarray:
    """feed (14) from the generalized contact forces (nv), the legs' velocity indices and
    the waist's forward speed (m/s)."""
    forces = np.asarray(contact_forces, dtype=float)
    return _stance_feedback(forces, check_leg_indices(leg_velocity_indices, forces.size),
                            float(forward_speed), *params.kernel_args)


class StanceFeedback(ParamsMixin, LeafSystem):
    """feed = +k_j to the extensor, -k_j to the flexor of each joint j (hip, knee, ankle) of
    leg f while the ground pushes on leg f; while it does not, -k_v (v - v_ref) to its hip
    extensor and +k_v (v - v_ref) to its hip flexor.

    .. pydrake_system::

        name: StanceFeedback
        input_ports:
        - contact_forces
        - plant_state
        output_ports:
        - feedback

    Input ports:
      contact_forces (nv): the plant's generalized contact forces on the robot (N m at the
        joints; its ``generalized_contact_forces`` output of the robot's model instance).
        Leg f's joints are at ``leg_velocity_indices[f]`` (hip, knee, ankle; left, right).
      plant_state (nq + nv): the plant's state; [forward_speed_index] is the waist's
        forward velocity v (m/s, the world's x).

    Output ports:
      feedback (14): feed_i per neuron (1); zero for the torso's two neurons.

    Parameters: one ``StanceFeedbackParams`` (``set_params``).
    """

    def __init__(self, *, params: StanceFeedbackParams = StanceFeedbackParams(),
                 num_velocities: int, leg_velocity_indices, num_plant_states: int,
                 forward_speed_index: int):
        super().__init__()
        self._legs = check_leg_indices(leg_velocity_indices, num_velocities)
        self._speed_index = check_speed_index(forward_speed_index, num_plant_states)
        self._declare_params(params)
        self._forces_input = self.DeclareVectorInputPort("contact_forces", num_velocities)
        self._state_input = self.DeclareVectorInputPort("plant_state", num_plant_states)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_contact_forces_input_port(self):
        return self._forces_input

    def get_plant_state_input_port(self):
        return self._state_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        output.SetFromVector(_stance_feedback(
            self._forces_input.Eval(context), self._legs,
            self._state_input.Eval(context)[self._speed_index],
            *self.get_params(context).kernel_args))
