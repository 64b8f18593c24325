"""Foot contact forces from the plant's contact results, for logging."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults
from pydrake.systems.framework import LeafSystem


class FootContactSensor(LeafSystem):
    """Magnitude of the total contact force on each foot.

    .. pydrake_system::

        name: FootContactSensor
        input_ports:
        - contact_results
        output_ports:
        - forces

    Input ports:
      contact_results (abstract ContactResults): the plant's ``contact_results`` output.

    Output ports:
      forces (2): [0] left foot, [1] right foot: |sum of contact forces| (N); > 0 means the
        foot touches the ground.
    """

    def __init__(self, *, foot_body_indices):
        super().__init__()
        self._feet = [int(i) for i in foot_body_indices]
        self._results_input = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults()))
        self._forces_output = self.DeclareVectorOutputPort(
            "forces", len(self._feet), self._calc_forces)

    def get_contact_results_input_port(self):
        return self._results_input

    def get_forces_output_port(self):
        return self._forces_output

    def _calc_forces(self, context, output):
        results = self._results_input.Eval(context)
        totals = np.zeros((len(self._feet), 3))
        for i in range(results.num_point_pair_contacts()):
            info = results.point_pair_contact_info(i)
            force = info.contact_force()  # on body B, in world
            for k, foot in enumerate(self._feet):
                if int(info.bodyB_index()) == foot:
                    totals[k] += force
                elif int(info.bodyA_index()) == foot:
                    totals[k] -= force
        output.SetFromVector(np.linalg.norm(totals, axis=1))
