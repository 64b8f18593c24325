"""Receptor-carrying external-input synapses (SPEC eq 6) as a LeafSystem."""

from __future__ import annotations

import dataclasses

import numba
import numpy as np
from pydrake.systems.framework import LeafSystem

from ._params import ParamsMixin
from .diffuser import NUM_NMS
from ..model.network import NUM_NEURONS, RECEPTOR_MATRIX


@dataclasses.dataclass(frozen=True, kw_only=True)
class ReceptorParams:
    default_weights: np.ndarray  # 1, (14,) w_d per neuron, the stage-1 weights
    # 1, (14, 4) the receptor layout: [i, k] = 1 where neuron i's synapse carries receptor
    # k+1 (``network.receptor_matrix``; the default is the study's, all four on the hips)
    receptors: np.ndarray = dataclasses.field(default_factory=lambda: RECEPTOR_MATRIX)

    def __post_init__(self):
        w = np.asarray(self.default_weights, dtype=float)
        if w.shape != (NUM_NEURONS,):
            raise ValueError(f"default_weights needs {NUM_NEURONS} values, got {w.shape}")
        receptors = np.asarray(self.receptors, dtype=float)
        if receptors.shape != (NUM_NEURONS, NUM_NMS):
            raise ValueError(f"receptors must be ({NUM_NEURONS}, {NUM_NMS}), got "
                             f"{receptors.shape}")
        object.__setattr__(self, "default_weights", w)
        object.__setattr__(self, "receptors", receptors)


class ReceptorSynapses(ParamsMixin, LeafSystem):
    """External-input synapse weights w = w_d + sum over receptors k of c_NMk(t) (eq 6).

    Receptors (``ReceptorParams.receptors``): R1 on each hip extensor's synapse, R2 on each
    hip flexor's, and R3 and R4 on the extensor's and flexor's of the hips (the study's
    layout) or of the knees (``network.receptor_matrix``); a synapse without a receptor
    keeps w_d. The weights are recomputed whenever the controller samples them, i.e. at
    every control step.

    .. pydrake_system::

        name: ReceptorSynapses
        input_ports:
        - concentrations
        output_ports:
        - weights

    Input ports:
      concentrations (4): c_NM1..4(t) (1).

    Output ports:
      weights (14): w_ext_i per neuron (1), neuron order ``network.NEURON_NAMES``.
    """

    def __init__(self, *, params: ReceptorParams):
        super().__init__()
        self._declare_params(params)
        self._concentrations_input = self.DeclareVectorInputPort("concentrations", NUM_NMS)
        self._weights_output = self.DeclareVectorOutputPort(
            "weights", NUM_NEURONS, self._calc_weights)

    def get_concentrations_input_port(self):
        return self._concentrations_input

    def get_weights_output_port(self):
        return self._weights_output

    def _calc_weights(self, context, output):
        output.SetFromVector(synapse_weights(self._concentrations_input.Eval(context),
                                             self.get_params(context)))


def synapse_weights(concentrations, params: ReceptorParams) -> np.ndarray:
    """w (14) = w_d + receptors @ c (eq 6), from the NM concentrations c (4)."""
    return _synapse_weights(np.asarray(concentrations, dtype=float), params.default_weights,
                            params.receptors)


@numba.njit(cache=True)
def _synapse_weights(concentrations, default_weights, receptors):
    """Eq 6 (compiled): w_i = w_d,i + sum_k receptors[i, k] c_k."""
    w = np.empty(default_weights.shape[0])
    for i in range(w.shape[0]):
        modulation = 0.0
        for k in range(receptors.shape[1]):
            modulation += receptors[i, k] * concentrations[k]
        w[i] = default_weights[i] + modulation
    return w


