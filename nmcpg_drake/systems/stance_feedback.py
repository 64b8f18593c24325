"""Stance feedback to the leg oscillators (ours) as a LeafSystem.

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

with one signed gain per joint group (left/right symmetric). The genome's
``stance_feedback`` design choice turns these on: 0 none (the study's circuit, every gain 0),
1 the standing legs' gains. (Its value 2, a swing hip fed the waist's forward speed, was
retired: measured no better than none, docs/research-log.md.)

The lateral load to a rolling torso (ours, for the robot in 3D, the genome's
``roll_feedback`` 2): the torso's oscillator fed which foot bears the weight,

    feed[ext(torso)] = +k_t (s_R - s_L),   feed[flex(torso)] = -k_t (s_R - s_L)

so with ``torso_axis`` forward (the torso's extension rolls it right) a positive k_t rolls
the torso over the foot that alone stands; while both feet stand, or neither, it feeds
nothing.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from ..model.network import LEGS, NUM_NEURONS, TORSO, ext, flex

NUM_LEG_JOINTS = 3  # hip, knee, ankle


@dataclasses.dataclass(frozen=True, kw_only=True)
class StanceFeedbackParams:
    gains: tuple = (0.0, 0.0, 0.0)  # 1, (hip, knee, ankle) gains k_j, signed; evolved in [-2, 2]
    threshold: float = 1.0  # N m, a leg stands above this sum of |contact torques|, > 0
    torso_gain: float = 0.0  # 1, the lateral load to the torso k_t, signed; evolved in [-4, 4]

    def __post_init__(self):
        gains = tuple(float(g) for g in self.gains)
        if len(gains) != NUM_LEG_JOINTS or not all(math.isfinite(g) for g in gains):
            raise ValueError(f"stance feedback needs three finite gains (hip, knee, ankle), "
                             f"got {self.gains!r}")
        if not math.isfinite(self.torso_gain):
            raise ValueError(f"stance torso gain must be finite, got {self.torso_gain}")
        if not (math.isfinite(self.threshold) and self.threshold > 0):
            raise ValueError(f"stance threshold must be > 0 N m, got {self.threshold}")
        object.__setattr__(self, "gains", gains)

    @property
    def active(self) -> bool:
        """Whether it feeds anything (reads the contact forces) at all."""
        return any(self.gains) or self.torso_gain != 0.0

    @property
    def kernel_args(self) -> tuple:
        """The arguments of :func:`_stance_feedback` after the contact forces and the legs'
        indices."""
        return (float(self.threshold), np.array(self.gains), float(self.torso_gain))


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


_TORSO_EXT, _TORSO_FLEX = ext(TORSO), flex(TORSO)
_LEG_SIDE = np.array([-1.0, 1.0])  # the lateral load's sign of each leg's stance (LEGS)


@numba.njit(cache=True)
def _stance_feedback(contact_forces, leg_indices, threshold, gains, torso_gain):
    """feed (14) (compiled) from the generalized contact forces: leg f stands where the
    magnitudes at ``leg_indices[f]`` (its hip, knee, ankle) sum above ``threshold``."""
    feed = np.zeros(NUM_NEURONS)
    load = 0.0
    for f in range(_LEG_EXT.shape[0]):
        if _stands(contact_forces, leg_indices, f, threshold):
            load += _LEG_SIDE[f]
            for k in range(_LEG_EXT.shape[1]):
                feed[_LEG_EXT[f, k]] = gains[k]
                feed[_LEG_FLEX[f, k]] = -gains[k]
    if torso_gain != 0.0:
        feed[_TORSO_EXT] = torso_gain * load
        feed[_TORSO_FLEX] = -torso_gain * load
    return feed


def check_leg_indices(leg_velocity_indices, num_velocities: int) -> np.ndarray:
    """The legs' joints' velocity indices as a (2, 3) integer array, each in [0, nv)."""
    indices = np.asarray(leg_velocity_indices)
    if indices.shape != (len(LEGS), NUM_LEG_JOINTS) or not np.all(
            (indices >= 0) & (indices < num_velocities)):
        raise ValueError(f"leg_velocity_indices needs the left and right legs' hip, knee and "
                         f"ankle velocity indices, each in [0, {num_velocities})")
    return indices.astype(np.int64)


def stance_feedback(contact_forces, leg_velocity_indices,
                    params: StanceFeedbackParams) -> np.ndarray:
    """feed (14) from the generalized contact forces (nv) and the legs' velocity indices."""
    forces = np.asarray(contact_forces, dtype=float)
    return _stance_feedback(forces, check_leg_indices(leg_velocity_indices, forces.size),
                            *params.kernel_args)


class StanceFeedback(ParamsMixin, LeafSystem):
    """feed = +k_j to the extensor, -k_j to the flexor of each joint j (hip, knee, ankle) of
    leg f while the ground pushes on leg f; nothing while it does not. And +k_t to the
    torso's extensor, -k_t to its flexor while the right leg alone stands, the reverse while
    the left alone does.

    .. pydrake_system::

        name: StanceFeedback
        input_ports:
        - contact_forces
        output_ports:
        - feedback

    Input ports:
      contact_forces (nv): the plant's generalized contact forces on the robot (N m at the
        joints; its ``generalized_contact_forces`` output of the robot's model instance).
        Leg f's joints are at ``leg_velocity_indices[f]`` (hip, knee, ankle; left, right).

    Output ports:
      feedback (14): feed_i per neuron (1); the torso's two zero where k_t is 0.

    Parameters: one ``StanceFeedbackParams`` (``set_params``).
    """

    def __init__(self, *, params: StanceFeedbackParams = StanceFeedbackParams(),
                 num_velocities: int, leg_velocity_indices):
        super().__init__()
        self._legs = check_leg_indices(leg_velocity_indices, num_velocities)
        self._declare_params(params)
        self._forces_input = self.DeclareVectorInputPort("contact_forces", num_velocities)
        self._feedback_output = self.DeclareVectorOutputPort(
            "feedback", NUM_NEURONS, self._calc_feedback)

    def get_contact_forces_input_port(self):
        return self._forces_input

    def get_feedback_output_port(self):
        return self._feedback_output

    def _calc_feedback(self, context, output):
        output.SetFromVector(_stance_feedback(
            self._forces_input.Eval(context), self._legs,
            *self.get_params(context).kernel_args))
