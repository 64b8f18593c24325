"""The CPG circuit's layout as data: oscillators, neurons, connectivity, receptors.

Seven oscillators, one per joint in ``biped.JOINTS`` order; oscillator j owns neuron 2j
(extensor) and 2j+1 (flexor). The connectivity is a table of ``(target, source, gene)``:
neuron ``source`` inhibits neuron ``target`` with the weight of the genome field ``gene``.
Left/right symmetric genes: one gene serves both legs.
"""

from __future__ import annotations

import numpy as np

from .biped import JOINT_GROUPS, JOINTS

NUM_OSCILLATORS = len(JOINTS)
NUM_NEURONS = 2 * NUM_OSCILLATORS
TORSO, HIP_L, HIP_R, KNEE_L, KNEE_R, ANKLE_L, ANKLE_R = range(NUM_OSCILLATORS)
HIPS = (HIP_L, HIP_R)
KNEES = (KNEE_L, KNEE_R)
ANKLES = (ANKLE_L, ANKLE_R)
LEGS = ((HIP_L, KNEE_L, ANKLE_L), (HIP_R, KNEE_R, ANKLE_R))
NEURON_NAMES = tuple(f"{joint}_{kind}" for joint in JOINTS for kind in ("ext", "flex"))


def ext(j: int) -> int:
    return 2 * j


def flex(j: int) -> int:
    return 2 * j + 1


def _connectivity(torso_rolls: bool = False):
    """The (target, source, gene) inhibitory connections. ``torso_rolls``: the torso joint
    turns about the forward axis, so it must move once a stride, not once a step: the right
    hip drives it through the other pair (its "same" gene on the crossed connections and
    its "cross" on the like ones), the two hips' drives opposite, not summed."""
    table = []
    # Within each oscillator: extensor and flexor inhibit each other.
    for j, group in enumerate(JOINT_GROUPS):
        table += [(ext(j), flex(j), f"w_{group}_mutual"), (flex(j), ext(j), f"w_{group}_mutual")]
    # Left and right hips inhibit each other like for like: anti-phase legs.
    for a, b in ((HIP_L, HIP_R), (HIP_R, HIP_L)):
        table += [(ext(a), ext(b), "w_hip_hip"), (flex(a), flex(b), "w_hip_hip")]
    # Each hip drives its own knee and ankle, and both hips the torso, through a
    # "same" pair (ext->ext, flex->flex) and a "cross" pair (ext->flex, flex->ext): for a
    # pitching torso both hips alike (it moves once a step).
    targets = [(leg[0], leg[1], "knee") for leg in LEGS]
    targets += [(leg[0], leg[2], "ankle") for leg in LEGS]
    targets += [(hip, TORSO, "torso") for hip in HIPS]
    for hip, joint, name in targets:
        same, cross = f"w_hip_{name}_same", f"w_hip_{name}_cross"
        if torso_rolls and joint == TORSO and hip == HIP_R:
            same, cross = cross, same
        table += [(ext(joint), ext(hip), same), (flex(joint), flex(hip), same),
                  (flex(joint), ext(hip), cross), (ext(joint), flex(hip), cross)]
    return tuple(table)


CONNECTIVITY = _connectivity()
ROLLING_TORSO_CONNECTIVITY = _connectivity(torso_rolls=True)  # the torso about the forward axis

# Where receptors R3 and R4 sit (the genome's ``receptor_site_34``): 0 the hips, as R1 and
# R2 always do (the study's, SPEC section 4), or 1 the knees (ours).
RECEPTOR_SITES_34 = (HIPS, KNEES)


def receptor_matrix(site_34: int = 0) -> np.ndarray:
    """The (N, 4) receptor layout: entry [i, k] is 1 where neuron i's external-input synapse
    carries receptor k+1. R1 on each hip extensor's synapse, R2 on each hip flexor's; R3 on
    the extensor's and R4 on the flexor's of the oscillators ``RECEPTOR_SITES_34[site_34]``."""
    if site_34 not in range(len(RECEPTOR_SITES_34)):
        raise ValueError(f"receptor_site_34 must be one of "
                         f"{', '.join(map(str, range(len(RECEPTOR_SITES_34))))}, got {site_34!r}")
    receptors = np.zeros((NUM_NEURONS, 4))
    for hip in HIPS:
        receptors[ext(hip), 0] = receptors[flex(hip), 1] = 1.0
    for joint in RECEPTOR_SITES_34[site_34]:
        receptors[ext(joint), 2] = receptors[flex(joint), 3] = 1.0
    return receptors


RECEPTOR_MATRIX = receptor_matrix(0)  # the study's layout: all four receptors on the hips


def weight_matrix(values: dict[str, float], connectivity=CONNECTIVITY) -> np.ndarray:
    """The (N, N) inhibitory weight matrix from gene values by name."""
    weights = np.zeros((NUM_NEURONS, NUM_NEURONS))
    for target, source, gene in connectivity:
        weights[target, source] = values[gene]
    return weights


def per_neuron(ext_values, flex_values) -> np.ndarray:
    """Interleaves per-oscillator extensor / flexor values into neuron order."""
    out = np.empty(NUM_NEURONS)
    out[0::2] = ext_values
    out[1::2] = flex_values
    return out
