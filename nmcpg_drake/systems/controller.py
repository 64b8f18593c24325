"""From a genome to the parameters of each controller LeafSystem."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .actuator import ActuatorParams
from ..model.biped import JOINT_GROUPS
from .diffuser import DiffuserParams
from ..model.genome import Genome
from .hip_feedback import HipFeedbackParams
from .incline_feedback import InclineFeedbackParams
from .incline_neuron import InclineNeuronParams
from .matsuoka import MatsuokaParams
from ..model.network import (CONNECTIVITY, HIP_L, HIP_R, ext, flex, per_neuron, receptor_matrix,
                             weight_matrix)
from .receptor_synapses import ReceptorParams

EFFORT_LIMITS = np.array([30.0, 40.0, 40.0, 40.0, 40.0, 20.0, 20.0])  # N m, as the URDF


def per_joint(genome: Genome, prefix: str, suffix: str = "") -> np.ndarray:
    """A per-joint-group gene (prefix "p" -> p_torso, p_hip, ...) in JOINTS order."""
    return np.array([getattr(genome, f"{prefix}_{group}{suffix}") for group in JOINT_GROUPS])


@dataclasses.dataclass(frozen=True)
class ControllerParams:
    cpg: MatsuokaParams
    hip_feedback: HipFeedbackParams
    diffuser: DiffuserParams
    synapses: ReceptorParams
    actuator: ActuatorParams
    incline_feedback: InclineFeedbackParams
    stiffness: np.ndarray  # N m/rad, (7,) passive joint stiffness, JOINTS order
    incline_neuron: InclineNeuronParams = InclineNeuronParams()


def controller_params(genome: Genome, *, knockout=(), connectivity=CONNECTIVITY,
                      cocontraction=None, hip_default_weights=None) -> ControllerParams:
    """Parameters of every controller system; ``knockout`` lists NM numbers (1-4) removed;
    ``hip_default_weights`` (ext, flex), if given, replaces both hips' w_d (any real value:
    the weights the receptors could reach, beyond the gene's range)."""
    for k in knockout:
        if k not in (1, 2, 3, 4):
            raise ValueError(f"knock-out takes NM numbers 1-4, got {k!r}")
    values = genome.to_dict()
    cpg = MatsuokaParams(tau_r=genome.tau_r, tau_a=genome.tau_a, b=genome.b, bias=genome.bias,
                         weights=weight_matrix(values, connectivity))
    default_weights = per_neuron(per_joint(genome, "wd", "_ext"), per_joint(genome, "wd", "_flex"))
    if hip_default_weights is not None:
        w_ext, w_flex = (float(w) for w in hip_default_weights)
        if not (math.isfinite(w_ext) and math.isfinite(w_flex)):
            raise ValueError(f"hip default weights must be finite, got {hip_default_weights}")
        default_weights[[ext(HIP_L), ext(HIP_R)]] = w_ext
        default_weights[[flex(HIP_L), flex(HIP_R)]] = w_flex
    return ControllerParams(
        cpg=cpg,
        hip_feedback=HipFeedbackParams(gain=genome.feedback_gain,
                                       frame=genome.hip_feedback_frame),
        diffuser=DiffuserParams(
            thresholds=(genome.theta_nm1, genome.theta_nm2, genome.theta_nm3, genome.theta_nm4),
            concentrations=(genome.c_nm1, genome.c_nm2, genome.c_nm3, genome.c_nm4),
            knockout=tuple(k in knockout for k in (1, 2, 3, 4))),
        synapses=ReceptorParams(default_weights=default_weights,
                                receptors=receptor_matrix(genome.receptor_site_34)),
        actuator=ActuatorParams(gains=per_joint(genome, "p"), effort_limits=EFFORT_LIMITS,
                                cocontraction=cocontraction),
        incline_feedback=InclineFeedbackParams(signal=genome.signal, w_e=genome.w_e,
                                               w_f=genome.w_f, posture_gain=genome.posture_gain),
        stiffness=per_joint(genome, "k"),
        incline_neuron=InclineNeuronParams(tau=genome.tau_incline, offset=genome.incline_offset,
                                           source=genome.incline_source))
