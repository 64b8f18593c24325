"""A trial's numerics as one record: the plant's and the controller's.

A genome walks the way it was evolved only on the numerics it was evolved on, so they
travel with it: a genome file stores its :class:`Numerics` whole (``record``, the
metadata's ``numerics``) and reads it back whole (``GenomeFile.numerics``); a diagram, a
trial, an evaluation task and a run take one ``Numerics``, never a plant config and a
controller config assembled by hand.
"""

import dataclasses

from .biped import PlantConfig
from .intervals import check_intervals

MAX_CONTROL_PERIOD_S = 0.02  # s, the longest control period

# The record's keys of the controller's numerics (the plant's are PlantConfig.numerics()).
_CONTROL_KEYS = {"control_period_s": ("control_period", float),
                 "cpg_substeps": ("cpg_substeps", int)}


@dataclasses.dataclass(kw_only=True)
class Numerics:
    """The numerics of a trial (typed config). The defaults are the chosen numerics."""

    plant: PlantConfig = dataclasses.field(default_factory=PlantConfig)  # the plant's step,
    #                 contact, soles and torso axis (biped.PlantConfig)
    control_period: float = 0.008  # s, the CPG's and sensors' sampling period, (0, 0.02]
    cpg_substeps: int = 4  # RK4 steps of the CPG per control period, >= 1

    def validate(self) -> None:
        self.plant.validate()
        check_intervals(self, (("control_period", 0.0, MAX_CONTROL_PERIOD_S, True),))
        if not (isinstance(self.cpg_substeps, int) and self.cpg_substeps >= 1):
            raise ValueError(f"cpg_substeps must be an integer >= 1, got {self.cpg_substeps}")

    def record(self) -> dict:
        """The record a genome file stores (flat keys with their units)."""
        return {**self.plant.numerics(), "control_period_s": self.control_period,
                "cpg_substeps": self.cpg_substeps}

    @classmethod
    def from_record(cls, record: dict | None) -> "Numerics":
        """The numerics a genome file's record names, validated. What the record leaves
        out of the plant is read as ``PlantConfig.from_numerics`` says (the reference's,
        and the legacy contact before the contact was named); of the controller, today's
        defaults (which every run before they were recorded used)."""
        record = dict(record or {})
        control = {field: kind(record.pop(key)) for key, (field, kind) in
                   _CONTROL_KEYS.items() if key in record}
        numerics = cls(plant=PlantConfig.from_numerics(record), **control)
        numerics.validate()
        return numerics

    def key(self) -> tuple:
        """A hashable key of these numerics (a cache's)."""
        return (dataclasses.astuple(self.plant), self.control_period, self.cpg_substeps)

    def with_plant(self, **changes) -> "Numerics":
        """These numerics with the plant's fields ``changes`` replaced."""
        return dataclasses.replace(self, plant=dataclasses.replace(self.plant, **changes))
