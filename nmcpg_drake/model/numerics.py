"""A trial's numerics as one record: the plant's and the controller's.

A genome walks the way it was evolved only on the numerics it was evolved on, so they
travel with it: a genome file stores its :class:`Numerics` whole (``record``, the
metadata's ``numerics``) and reads it back whole (``GenomeFile.numerics``); a diagram, a
trial, an evaluation task and a run take one ``Numerics`` (and the robot it walks,
``biped.RobotConfig``, apart), never a plant config and a controller config assembled by
hand.

The plant's numerics embed Drake's own ``MultibodyPlantConfig`` (its step, discrete
contact approximation and stiction tolerance, and any other of its fields), beside the
sole contact's parameters that Drake's config does not hold.
"""

import copyreg
import dataclasses

from pydrake.geometry import AddContactMaterial, ProximityProperties
from pydrake.multibody.plant import CoulombFriction, MultibodyPlantConfig

from .intervals import check_intervals

MAX_CONTROL_PERIOD_S = 0.02  # s, the longest control period

# The discrete contact approximations offered: the three convex ones, and TAMSI (deprecated
# in Drake 1.51, and non-convex: its solver can fail, which the tests of a failed
# simulation use; nothing kept walks on it).
CONTACT_APPROXIMATIONS = ("similar", "lagged", "sap", "tamsi")

MULTIBODY_FIELDS = tuple(field.name for field in MultibodyPlantConfig.__fields__)


def multibody_config(**fields) -> MultibodyPlantConfig:
    """Drake's ``MultibodyPlantConfig`` with ``fields`` set, the rest Drake's defaults."""
    return MultibodyPlantConfig(**fields)


def _multibody_fields(config: MultibodyPlantConfig) -> dict:
    return {name: getattr(config, name) for name in MULTIBODY_FIELDS}


# Drake's config does not pickle; the numerics travel to pool and Dask workers.
copyreg.pickle(MultibodyPlantConfig,
               lambda config: (multibody_config, (), _multibody_fields(config),
                               None, None, _set_fields))


def _set_fields(config, state):
    for name, value in state.items():
        setattr(config, name, value)


def _chosen_multibody() -> MultibodyPlantConfig:
    return multibody_config(time_step=0.004, discrete_contact_approximation="similar",
                            stiction_tolerance=1e-4)


# A genome file's numerics record of the plant: its key -> (MultibodyPlantConfig field,
# type) and (PlantConfig field, type). Another field of Drake's config is recorded (as
# "multibody_<field>") where it is not Drake's default.
_MULTIBODY_KEYS = {"plant_time_step_s": ("time_step", float),
                   "contact_approximation": ("discrete_contact_approximation", str),
                   "stiction_tolerance_m_per_s": ("stiction_tolerance", float)}
_CONTACT_KEYS = {"contact_stiffness_n_per_m": ("contact_stiffness", float),
                 "contact_dissipation_s_per_m": ("contact_dissipation", float),
                 "sole_friction": ("sole_friction", float)}
_OTHER_PREFIX = "multibody_"
_DRAKE_DEFAULTS = _multibody_fields(MultibodyPlantConfig())


@dataclasses.dataclass(kw_only=True, eq=False)
class PlantConfig:
    """The plant's numerics (typed config). The defaults are the chosen numerics (chosen
    by ``nmcpg analyze convergence``: docs/design.md, "Plant numerics");
    :data:`REFERENCE_PLANT` and :data:`LEGACY_CONTACT` are what older genomes were walked
    on. A genome file records the numerics it was evolved on (:meth:`record`, in its
    :class:`Numerics` record) and is walked on them (``GenomeFile.numerics``).

    The contact of a sole sphere with the ground is a compliant point contact with
    Hunt-Crossley dissipation and regularized Coulomb friction, its parameters named here
    and written into both geometries' proximity properties (so nothing is left to Drake's
    defaults): the pair's normal force is k x (1 + d xdot) for a penetration x."""

    multibody: MultibodyPlantConfig = dataclasses.field(default_factory=_chosen_multibody)
    #   Drake's plant config: time_step (s, the discrete step, (0, 0.01]),
    #   discrete_contact_approximation ("similar", the chosen, "lagged" or "sap":
    #   CONTACT_APPROXIMATIONS), stiction_tolerance (m/s, friction's regularization of
    #   "similar" and "lagged"; SAP sets its own from the step, (0, 0.1]); its other
    #   fields Drake's (the sole contact below takes precedence over penetration_allowance)
    contact_stiffness: float = 50000.0  # N/m, k of one sole sphere on the ground, (0, 1e7]
    contact_dissipation: float = 5.0  # s/m, Hunt-Crossley d of that pair, [0, 100]
    sole_friction: float = 0.0  # 1, the soles' Coulomb friction, [0, 3]; 0: the terrain's,
    #   so that the pair's friction is the terrain's (Drake combines the two harmonically)

    def record(self) -> dict:
        """The record a genome file stores (flat keys with their units)."""
        multibody = _multibody_fields(self.multibody)
        out = {key: multibody[field] for key, (field, _) in _MULTIBODY_KEYS.items()}
        out.update({key: getattr(self, field) for key, (field, _) in _CONTACT_KEYS.items()})
        named = {field for field, _ in _MULTIBODY_KEYS.values()}
        out.update({_OTHER_PREFIX + name: value for name, value in multibody.items()
                    if name not in named and value != _DRAKE_DEFAULTS[name]})
        return out

    @classmethod
    def from_record(cls, record: dict | None) -> "PlantConfig":
        """The plant a genome file's ``numerics`` record names. What it leaves out is the
        reference's (files written before a field was recorded were made on it); a record
        without ``contact_stiffness_n_per_m`` was made before the contact was named, on
        Drake's default proximity properties, :data:`LEGACY_CONTACT` (its
        ``penetration_allowance_m`` never reached the contact: Drake's defaults take
        precedence over it)."""
        record = dict(record or {})
        legacy = "contact_stiffness_n_per_m" not in record
        record.pop("penetration_allowance_m", None)
        if legacy:
            record = {**LEGACY_CONTACT, **record}
        reference = REFERENCE_PLANT.record()
        multibody = {field: kind(record.pop(key, reference[key]))
                     for key, (field, kind) in _MULTIBODY_KEYS.items()}
        contact = {field: kind(record.pop(key, reference[key]))
                   for key, (field, kind) in _CONTACT_KEYS.items()}
        for key in [k for k in record if k.startswith(_OTHER_PREFIX)]:
            name = key[len(_OTHER_PREFIX):]
            if name in MULTIBODY_FIELDS:
                multibody[name] = type(_DRAKE_DEFAULTS[name])(record.pop(key))
        if record:
            raise ValueError(f"unknown numerics {', '.join(sorted(record))}")
        return cls(multibody=multibody_config(**multibody), **contact)

    def validate(self) -> None:
        mb = self.multibody
        check_intervals(mb, (("time_step", 0.0, 0.01, True),
                             ("stiction_tolerance", 0.0, 0.1, True)), label="plant ")
        check_intervals(self, (("contact_stiffness", 0.0, 1e7, True),
                               ("contact_dissipation", 0.0, 100.0, False),
                               ("sole_friction", 0.0, 3.0, False)), label="plant ")
        if mb.discrete_contact_approximation not in CONTACT_APPROXIMATIONS:
            raise ValueError(f"unknown discrete_contact_approximation "
                             f"{mb.discrete_contact_approximation!r}; choose one of "
                             f"{', '.join(CONTACT_APPROXIMATIONS)}")

    def replace(self, **changes) -> "PlantConfig":
        """This config with ``changes`` made: its own fields, or Drake's config's."""
        multibody = {k: changes.pop(k) for k in list(changes) if k in MULTIBODY_FIELDS}
        if multibody:
            changes["multibody"] = multibody_config(
                **{**_multibody_fields(self.multibody), **multibody})
        return dataclasses.replace(self, **changes)

    def key(self) -> tuple:
        """A hashable key of this config (a cache's)."""
        return tuple(sorted(self.record().items()))

    def __eq__(self, other) -> bool:
        return isinstance(other, PlantConfig) and self.key() == other.key()

    __hash__ = None


# The contact older genomes walked on (reproduced bit for bit, see
# tests/model/test_contact.py): Drake's default proximity properties (a geometry stiffness
# of 1e6 N/m on each side, so 5e5 N/m for the pair, and a dissipation of 50 s/m: they take
# precedence over the penetration allowance those genomes recorded), the URDF parser's
# friction of 1.0 on the soles (so a terrain's friction mu paired as 2 mu / (1 + mu): 0.667
# at mu = 0.5, 1.2 at 1.5) and MultibodyPlantConfig's stiction tolerance.
LEGACY_CONTACT = {"contact_stiffness_n_per_m": 5e5, "contact_dissipation_s_per_m": 50.0,
                  "stiction_tolerance_m_per_s": 1e-4, "sole_friction": 1.0}

# The numerics the first genomes were evolved on (the bench times both), on the reference
# robot (biped.REFERENCE_ROBOT).
REFERENCE_PLANT = PlantConfig(
    multibody=multibody_config(time_step=0.002, discrete_contact_approximation="lagged",
                               stiction_tolerance=1e-4),
    contact_stiffness=LEGACY_CONTACT["contact_stiffness_n_per_m"],
    contact_dissipation=LEGACY_CONTACT["contact_dissipation_s_per_m"],
    sole_friction=LEGACY_CONTACT["sole_friction"])

# The numerics chosen next, before the contact was named (4 ms, "lagged", the legacy
# contact; on the chosen robot's heel and toe): what the bench sets the chosen numerics
# against.
PREVIOUS_PLANT = REFERENCE_PLANT.replace(time_step=0.004)


def _contact_side(config: PlantConfig) -> tuple[float, float]:
    """(stiffness N/m, dissipation s/m) of one side of a sole-ground pair: each side's
    stiffness twice the pair's (Drake combines them in series), the same dissipation
    (combined as their stiffness-weighted mean)."""
    return 2.0 * config.contact_stiffness, config.contact_dissipation


def contact_properties(config: PlantConfig, friction: float):
    """Proximity properties of one side of a sole-ground pair (``_contact_side``) with
    ``friction``: the ground's."""
    stiffness, dissipation = _contact_side(config)
    props = ProximityProperties()
    AddContactMaterial(dissipation=dissipation, point_stiffness=stiffness,
                       friction=CoulombFriction(friction, friction), properties=props)
    return props


def sole_material(config: PlantConfig, friction: float) -> str:
    """The URDF's Drake proximity properties of a sole sphere: the other side of the pair
    ``contact_properties`` makes (``_contact_side``) with ``friction``."""
    stiffness, dissipation = _contact_side(config)
    values = {"point_contact_stiffness": stiffness, "hunt_crossley_dissipation": dissipation,
              "mu_dynamic": friction, "mu_static": friction}
    return ("<drake:proximity_properties>"
            + "".join(f'<drake:{tag} value="{value!r}"/>' for tag, value in values.items())
            + "</drake:proximity_properties>")


# The record's keys of the controller's numerics (the plant's are PlantConfig.record()).
_CONTROL_KEYS = {"control_period_s": ("control_period", float),
                 "cpg_substeps": ("cpg_substeps", int)}


@dataclasses.dataclass(kw_only=True)
class Numerics:
    """The numerics of a trial (typed config). The defaults are the chosen numerics."""

    plant: PlantConfig = dataclasses.field(default_factory=PlantConfig)  # the plant's step,
    #                 contact approximation and sole contact (PlantConfig)
    control_period: float = 0.008  # s, the CPG's and sensors' sampling period, (0, 0.02]
    cpg_substeps: int = 4  # RK4 steps of the CPG per control period, >= 1

    def validate(self) -> None:
        self.plant.validate()
        check_intervals(self, (("control_period", 0.0, MAX_CONTROL_PERIOD_S, True),))
        if not (isinstance(self.cpg_substeps, int) and self.cpg_substeps >= 1):
            raise ValueError(f"cpg_substeps must be an integer >= 1, got {self.cpg_substeps}")

    def record(self) -> dict:
        """The record a genome file stores (flat keys with their units)."""
        return {**self.plant.record(), "control_period_s": self.control_period,
                "cpg_substeps": self.cpg_substeps}

    @classmethod
    def from_record(cls, record: dict | None) -> "Numerics":
        """The numerics a genome file's record names, validated. What the record leaves
        out of the plant is read as ``PlantConfig.from_record`` says (the reference's,
        and the legacy contact before the contact was named); of the controller, today's
        defaults (which every run before they were recorded used)."""
        record = dict(record or {})
        control = {field: kind(record.pop(key)) for key, (field, kind) in
                   _CONTROL_KEYS.items() if key in record}
        numerics = cls(plant=PlantConfig.from_record(record), **control)
        numerics.validate()
        return numerics

    def key(self) -> tuple:
        """A hashable key of these numerics (a cache's)."""
        return (self.plant.key(), self.control_period, self.cpg_substeps)

    def with_plant(self, **changes) -> "Numerics":
        """These numerics with the plant's fields ``changes`` replaced (``PlantConfig``'s
        own or its ``multibody`` config's)."""
        return dataclasses.replace(self, plant=self.plant.replace(**changes))
