"""A Python LeafSystem whose periodic event does nothing: the benchmark's measure of what
Drake's dispatch of one Python event costs (``nmcpg bench``: ``python_event_us``)."""

from __future__ import annotations

from pydrake.systems.framework import LeafSystem


class NoOpEvent(LeafSystem):
    """A periodic discrete update that does nothing (one state element, kept): the cost of
    Drake's dispatch of one Python event, measured beside the bare plant.

    No ports. Discrete state: [0] unused, 0.
    """

    def __init__(self, *, period: float):  # s, > 0
        super().__init__()
        if not period > 0:
            raise ValueError(f"period must be > 0 s, got {period}")
        self.DeclareDiscreteState(1)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._discrete_update)

    def _discrete_update(self, context, discrete_state):
        pass
