"""The parameter set (genome): named fields with units and ranges, and JSON files.

Every evolved parameter is a field of :class:`Genome` whose metadata gives its range, unit,
and the evolution stage that evolves it (1: gait, 2: neuromodulation, "monolithic": the
baseline's incline feedback), or none (a design choice held by the genome and never evolved:
``receptor_site_34``). Genes are left/right symmetric: one gene serves both legs.

JSON file format (``GENOME_FORMAT``, version ``GENOME_VERSION``)::

    {"format": "nmcpg-genome", "version": 1, "controller": "neuromodulated",
     "parameters": {"tau_r": 0.05, ...every field...}, "metadata": {...free-form...}}

``controller`` is ``"neuromodulated"`` (diffuser + receptor synapses) or ``"monolithic"``
(the baseline's fixed incline feedback, eqs 9-10). Loading validates everything and raises
:class:`GenomeError` with a one-line message.

The chromosome the genetic algorithm evolves, the genes as bits: ``chromosome``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import tempfile
from pathlib import Path

from .design import DesignConfig

GENOME_FORMAT = "nmcpg-genome"
GENOME_VERSION = 1
CONTROLLERS = ("neuromodulated", "monolithic")
BITS_PER_GENE = 10


class GenomeError(ValueError):
    """A genome file or value that cannot be used; the message is one line."""


# Genes that take integer values only, every one of their range's (a chromosome codes each
# value as one level).
INTEGER_GENES = ("signal", "incline_source", "receptor_site_34", "hip_feedback_frame",
                 "stance_feedback", "roll_feedback", "pitch_feedback")
# Real genes with a range symmetric about 0 that code 2**bits - 1 levels (the last code reads
# as the top level), so that 0, where they act not at all, is a level: a population seeded
# without them takes them at exactly 0.
CENTRED_GENES = ("stance_hip", "stance_knee", "stance_ankle", "stance_torso", "roll_hip",
                 "roll_torso", "pitch_ankle", "speed_lean", "heading_hip")


def _gene(default, lo, hi, unit, stage, doc, *, needs=None):
    """A gene's field; ``stage`` is the stage (1, 2, "monolithic") that evolves it, or a
    tuple of them (the incline neuron's genes: both controllers read through it), or ()
    for a design choice that no stage evolves (``receptor_site_34``). ``needs`` (a design
    choice's name, a value): the stage evolves the gene only in a design whose choice is
    at least that value (the stance gains, with ``stance_feedback`` 1)."""
    stages = stage if isinstance(stage, tuple) else (stage,)
    return dataclasses.field(default=default, metadata=dict(
        range=(lo, hi), unit=unit, stage=stages, doc=doc, needs=needs))


_SENSING = (2, "monolithic")  # the stages that evolve the incline neuron's genes


@dataclasses.dataclass(frozen=True, kw_only=True)
class Genome:
    """All evolved parameters of the CPG controller. Field metadata: range, unit, stage."""

    # Stage 1: the CPG circuit (SPEC section 5).
    tau_r: float = _gene(0.04, 0.01, 0.075, "s", 1, "rise time constant")
    tau_a: float = _gene(0.3, 0.04, 0.75, "s", 1, "adaptation time constant")
    b: float = _gene(2.0, 1.25, 2.0, "1", 1, "adaptation strength")
    bias: float = _gene(2.0, 0.0, 5.0, "1", 1, "bias neuron output s")
    w_torso_mutual: float = _gene(2.0, 0.5, 3.0, "1", 1, "torso ext<->flex inhibition")
    w_hip_mutual: float = _gene(2.0, 0.5, 3.0, "1", 1, "hip ext<->flex inhibition")
    w_knee_mutual: float = _gene(2.0, 0.5, 3.0, "1", 1, "knee ext<->flex inhibition")
    w_ankle_mutual: float = _gene(2.0, 0.5, 3.0, "1", 1, "ankle ext<->flex inhibition")
    w_hip_hip: float = _gene(1.0, 0.0, 3.0, "1", 1, "left<->right hip, like to like")
    w_hip_knee_same: float = _gene(0.0, 0.0, 3.0, "1", 1, "hip -> knee, ext->ext & flex->flex")
    w_hip_knee_cross: float = _gene(0.0, 0.0, 3.0, "1", 1, "hip -> knee, ext->flex & flex->ext")
    w_hip_ankle_same: float = _gene(0.0, 0.0, 3.0, "1", 1, "hip -> ankle, like to like")
    w_hip_ankle_cross: float = _gene(0.0, 0.0, 3.0, "1", 1, "hip -> ankle, crossed")
    w_hip_torso_same: float = _gene(0.0, 0.0, 3.0, "1", 1, "both hips -> torso, like to like")
    w_hip_torso_cross: float = _gene(0.0, 0.0, 3.0, "1", 1, "both hips -> torso, crossed")
    wd_torso_ext: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_torso_flex: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_hip_ext: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_hip_flex: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_knee_ext: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_knee_flex: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_ankle_ext: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    wd_ankle_flex: float = _gene(1.0, 0.0, 2.0, "1", 1, "default external-input weight w_d")
    feedback_gain: float = _gene(1.0, 0.0, 3.0, "1/rad", 1, "hip feedback gain k (eqs 4-5)")
    posture_gain: float = _gene(0.0, 0.0, 5.0, "1/rad", 1, "incline -> torso posture reflex")
    p_torso: float = _gene(10.0, 0.0, 30.0, "N m", 1, "torque gain p")
    p_hip: float = _gene(10.0, 0.0, 30.0, "N m", 1, "torque gain p")
    p_knee: float = _gene(10.0, 0.0, 30.0, "N m", 1, "torque gain p")
    p_ankle: float = _gene(10.0, 0.0, 30.0, "N m", 1, "torque gain p")
    k_torso: float = _gene(30.0, 0.0, 60.0, "N m/rad", 1, "passive joint stiffness about 0")
    k_hip: float = _gene(10.0, 0.0, 60.0, "N m/rad", 1, "passive joint stiffness about 0")
    k_knee: float = _gene(30.0, 0.0, 60.0, "N m/rad", 1, "passive joint stiffness about 0")
    k_ankle: float = _gene(20.0, 0.0, 60.0, "N m/rad", 1, "passive joint stiffness about 0")
    # Stage 2: neuromodulation (SPEC section 4).
    theta_nm1: float = _gene(1.0, 0.0, 1.0, "rad", 2, "NM1 threshold")
    theta_nm2: float = _gene(1.0, 0.0, 1.0, "rad", 2, "NM2 threshold")
    theta_nm3: float = _gene(-1.0, -1.0, 0.0, "rad", 2, "NM3 threshold")
    theta_nm4: float = _gene(-1.0, -1.0, 0.0, "rad", 2, "NM4 threshold")
    c_nm1: float = _gene(0.0, -1.5, 4.0, "1", 2, "NM1 concentration")
    c_nm2: float = _gene(0.0, -1.5, 4.0, "1", 2, "NM2 concentration")
    c_nm3: float = _gene(0.0, -1.5, 4.0, "1", 2, "NM3 concentration")
    c_nm4: float = _gene(0.0, -1.5, 4.0, "1", 2, "NM4 concentration")
    # The incline sensory neuron's own dynamics (ours; 0 and 0 are the study's instantaneous
    # reading): a leak of this time constant, then this offset. Evolved by stage 2 (the NMs
    # read it) and by the monolithic baseline (its fixed hip feedback reads it) alike.
    tau_incline: float = _gene(0.0, 0.0, 2.0, "s", _SENSING, "incline neuron time constant")
    incline_offset: float = _gene(0.0, -0.6, 0.6, "rad", _SENSING, "incline neuron offset")
    # What the incline neuron reads (ours): 0 the torso's pitch (the
    # study's), 1 the ground's incline under a still foot (systems/ground_incline.py).
    incline_source: int = _gene(0, 0, 1, "1", _SENSING,
                                "incline neuron input: 0 torso, 1 ground")
    # Where receptors R3 and R4 sit (ours; network.receptor_matrix): 0 the
    # hips' synapses, as R1 and R2 (the study's), 1 the knees'. A design choice that no stage
    # evolves (adding it to stage 2 would change every stage-2 checkpoint's chromosome).
    receptor_site_34: int = _gene(0, 0, 1, "1", (), "R3, R4 on: 0 the hips, 1 the knees")
    # What the hip feedback (eqs 4-5) reads (ours; systems/hip_feedback.py):
    # 0 the hip angle, the thigh's to the waist (the study's), 1 the thigh's angle to the
    # vertical. A design choice that no stage evolves; a run holds it fixed
    # (EvolutionConfig.design). (Its value 2, a blend of the two, is retired: RETIRED_GENES.)
    hip_feedback_frame: int = _gene(0, 0, 1, "1", (),
                                    "hip feedback angle: 0 thigh to waist, 1 to vertical")
    # Stance feedback (ours; systems/stance_feedback.py): a leg whose foot
    # stands excites its hip, knee and ankle extensors and inhibits their flexors by these
    # gains. A design choice (0 off: the study's circuit, the gains unread); a run with it
    # on (EvolutionConfig.design) evolves the three gains with stage 1's genes.
    # The gains are signed: positive, the standing leg's extensors excited and flexors
    # inhibited; negative, the reverse. (Its value 2, the swing hip's speed feed, is
    # retired: RETIRED_GENES.)
    stance_feedback: int = _gene(0, 0, 1, "1", (), "stance feedback: 0 off, 1 on")
    stance_hip: float = _gene(0.0, -2.0, 2.0, "1", 1, "stance -> +hip ext, -hip flex",
                              needs=("stance_feedback", 1))
    stance_knee: float = _gene(0.0, -2.0, 2.0, "1", 1, "stance -> +knee ext, -knee flex",
                               needs=("stance_feedback", 1))
    stance_ankle: float = _gene(0.0, -2.0, 2.0, "1", 1, "stance -> +ankle ext, -ankle flex",
                                needs=("stance_feedback", 1))
    # Sway feedback (ours, for the robot in 3D; systems/incline_feedback.py): the waist's roll
    # to the hips, antisymmetrically (leaning right swings the left leg), and to the torso;
    # with 2 also the feet's lateral load to the torso (systems/stance_feedback.py); with 3
    # also the waist's heading to the hips, as the roll (systems/heading_sensor.py). A design
    # choice (0 off: the study's circuit, the gains unread; on the planar base the roll and
    # the heading are 0).
    roll_feedback: int = _gene(0, 0, 3, "1", (), "sway feedback: 0 off, 1 the roll, 2 + load, "
                               "3 + heading")
    roll_hip: float = _gene(0.0, -8.0, 8.0, "1/rad", 1, "roll -> +left hip flex, +right ext",
                            needs=("roll_feedback", 1))
    roll_torso: float = _gene(0.0, -8.0, 8.0, "1/rad", 1, "roll -> +torso ext, -torso flex",
                              needs=("roll_feedback", 1))
    stance_torso: float = _gene(0.0, -4.0, 4.0, "1", 1, "right stance -> +torso ext, left -",
                                needs=("roll_feedback", 2))
    heading_hip: float = _gene(0.0, -1.0, 1.0, "1/rad", 1,
                               "heading -> +left hip flex, +right ext",
                               needs=("roll_feedback", 3))
    # Pitch feedback (ours, for the rolling torso in 3D; systems/incline_feedback.py): the
    # torso's pitch to both ankles, a forward lean exciting their extensors (the ankle's
    # reflex); with 2 the lean that reflex and the posture reflex answer adds the waist's
    # speed (or its leaky mean, with speed_tau > 0) over a set speed
    # (systems/speed_sensor.py). A design choice (0 off: the study's circuit, the gains
    # unread).
    pitch_feedback: int = _gene(0, 0, 2, "1", (), "pitch feedback: 0 off, 1 on, 2 + speed")
    pitch_ankle: float = _gene(0.0, -2.0, 2.0, "1/rad", 1, "pitch -> +ankle ext, -ankle flex",
                               needs=("pitch_feedback", 1))
    speed_lean: float = _gene(0.0, -0.5, 0.5, "rad s/m", 1, "speed - set -> the lean",
                              needs=("pitch_feedback", 2))
    speed_set: float = _gene(0.3, 0.0, 1.0, "m/s", 1, "the speed adding no lean",
                             needs=("pitch_feedback", 2))
    speed_tau: float = _gene(0.0, 0.0, 2.0, "s", 1, "the speed's mean: 0 none, its leak",
                             needs=("pitch_feedback", 2))
    # The monolithic baseline (SPEC eqs 9-10).
    signal: int = _gene(0, -1, 1, "1", "monolithic", "incline feedback sign {-1, 0, 1}")
    w_e: float = _gene(0.0, 0.0, 20.0, "1/rad", "monolithic", "incline -> hip extensors")
    w_f: float = _gene(0.0, 0.0, 20.0, "1/rad", "monolithic", "incline -> hip flexors")

    def __post_init__(self):
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            lo, hi = field.metadata["range"]
            if field.name in INTEGER_GENES:
                if not isinstance(value, int) or isinstance(value, bool) or not (
                        lo <= value <= hi):
                    raise GenomeError(f"{field.name} must be one of "
                                      f"{', '.join(map(str, range(lo, hi + 1)))}, got {value!r}")
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise GenomeError(f"{field.name} must be a number, got {value!r}")
            if not math.isfinite(value) or not lo <= value <= hi:
                raise GenomeError(f"{field.name} = {value} is out of range [{lo}, {hi}] "
                                  f"{field.metadata['unit']}")

    def replace(self, **changes) -> "Genome":
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


GENES = tuple(dataclasses.fields(Genome))
GENE_NAMES = tuple(f.name for f in GENES)
# Genes added after files of this version were first written, with the value that keeps
# such a file's genome as it was: a file without them reads these.
ADDED_GENES = {"tau_incline": 0.0, "incline_offset": 0.0, "incline_source": 0,
               "receptor_site_34": 0, "hip_feedback_frame": 0,
               "stance_feedback": 0, "stance_hip": 0.0, "stance_knee": 0.0,
               "stance_ankle": 0.0, "roll_feedback": 0, "roll_hip": 0.0, "roll_torso": 0.0,
               "stance_torso": 0.0, "pitch_feedback": 0, "pitch_ankle": 0.0,
               "speed_lean": 0.0, "speed_set": 0.3, "speed_tau": 0.0, "heading_hip": 0.0}
# Genes retired since files of this version were written: the feedbacks that the
# side-by-side comparison measured no better than none (docs/research-log.md).
# A file that carries them still reads where they do nothing (the design choice that
# turns them on off, or every gain at 0), and they are dropped; a file that uses them is
# refused, with the last commit whose code reads it.
_SPEED, _PLACEMENT = (("the swing hip's speed feed (stance_feedback 2)", "342bf8c"),
                      ("the placement reflex", "342bf8c"))
RETIRED_GENES = {  # name: (what it served, the last commit that reads it)
    # the swing hip's speed feed: stance_feedback 2, its gain and reference
    "speed_gain": _SPEED, "speed_ref": _SPEED,
    # the placement reflex beside the CPG: its design choice, two gains and reference
    "placement_reflex": _PLACEMENT, "placement_fast": _PLACEMENT,
    "placement_slow": _PLACEMENT, "placement_ref": _PLACEMENT,
    # the blended hip-feedback frame: hip_feedback_frame 2 and its share
    "hip_vertical_share": ("the blended hip-feedback frame (hip_feedback_frame 2)", "85ac735"),
}


def read_parameters(parameters: dict) -> dict:
    """A genome file's parameters as this build's genes: the added ones at their old values
    (ADDED_GENES), the retired ones dropped where they did nothing and refused where they
    acted (a GenomeError naming the commit that reads them)."""
    def used(name, value):
        what, commit = RETIRED_GENES[name]
        raise GenomeError(f"{name} = {value} uses {what}, retired; read the file at commit "
                          f"{commit}")

    parameters = dict(parameters)
    if parameters.get("placement_reflex", 0) != 0:
        used("placement_reflex", parameters["placement_reflex"])
    if parameters.get("stance_feedback") == 2:
        if parameters.get("speed_gain", 0.0) != 0.0:
            used("speed_gain", parameters["speed_gain"])
        parameters["stance_feedback"] = 1  # the speed feed at gain 0 feeds nothing
    if parameters.get("hip_feedback_frame") == 2:  # the blend's ends are the two frames
        share = parameters.get("hip_vertical_share", 0.0)
        if share not in (0.0, 1.0):
            used("hip_vertical_share", share)
        parameters["hip_feedback_frame"] = int(share)
    for name in RETIRED_GENES:
        parameters.pop(name, None)
    return {**ADDED_GENES, **parameters}


def stage_genes(stage, design=None) -> tuple[str, ...]:
    """Names of the genes a stage evolves: 1, 2 or "monolithic", in a ``design`` (a
    ``DesignConfig``, a dict of design choices, the defaults for those it leaves out; or a
    Genome, its own): a gene that ``needs`` a design choice is evolved where the design
    makes that choice."""
    if isinstance(design, Genome):
        design = design_of(design)
    elif isinstance(design, DesignConfig):
        design = design.record()
    design = {**design_of(Genome()), **(design or {})}
    names = tuple(f.name for f in GENES if stage in f.metadata["stage"]
                  and (f.metadata["needs"] is None
                       or design[f.metadata["needs"][0]] >= f.metadata["needs"][1]))
    if not names:
        raise ValueError(f"unknown stage {stage!r}")
    return names


def design_of(genome: Genome) -> dict:
    """A genome's design choices (the fields that no stage evolves), by name."""
    return {name: getattr(genome, name) for name in design_choices()}


def design_choices() -> dict:
    """The fields that no stage evolves (design choices), each with its range."""
    return {f.name: f.metadata["range"] for f in dataclasses.fields(Genome)
            if f.metadata.get("stage") == ()}


def gene_range(name: str) -> tuple[float, float]:
    return Genome.__dataclass_fields__[name].metadata["range"]


# ----------------------------------------------------------------------------- files

@dataclasses.dataclass(frozen=True, kw_only=True)
class GenomeFile:
    genome: Genome
    controller: str = "neuromodulated"
    metadata: dict = dataclasses.field(default_factory=dict)

    @property
    def design(self) -> DesignConfig:
        """The genome's design switches (the file's ``design``)."""
        return DesignConfig.of(self.genome)

    @property
    def numerics(self):
        """The numerics the genome was evolved on, plant and controller (its metadata's
        ``numerics`` record; the reference set-up where the file records none): a
        ``numerics.Numerics``."""
        from .numerics import Numerics
        return self._read(Numerics, self._records()[1], "numerics")

    @property
    def robot(self):
        """The robot the genome was evolved on (its metadata's ``robot`` record; a file
        written before the robot was recorded apart holds it in its ``numerics``; the
        reference robot where the file records neither): a ``biped.RobotConfig``."""
        from .biped import RobotConfig
        return self._read(RobotConfig, self._records()[0], "robot")

    def _records(self) -> tuple[dict, dict]:
        """(robot, numerics) records of the metadata, an older file's mix parted."""
        from .biped import ROBOT_KEYS
        robot, numerics = (self.metadata.get(name) for name in ("robot", "numerics"))
        for name, record in (("robot", robot), ("numerics", numerics)):
            if record is not None and not isinstance(record, dict):
                raise GenomeError(f"genome metadata {name!r} must be an object")
        numerics = dict(numerics or {})
        if "robot" not in self.metadata:  # written before the robot was its own
            robot = {k: numerics.pop(k) for k in ROBOT_KEYS if k in numerics}
        return dict(robot or {}), numerics

    @staticmethod
    def _read(schema, record: dict, name: str):
        try:
            return schema.from_record(record)
        except (TypeError, ValueError) as e:
            raise GenomeError(f"bad {name} in genome metadata: {e}") from None


def genome_document(genome: Genome, *, controller: str = "neuromodulated",
                    metadata: dict | None = None) -> dict:
    if controller not in CONTROLLERS:
        raise GenomeError(f"unknown controller {controller!r}; choose one of "
                          f"{', '.join(CONTROLLERS)}")
    design = design_of(genome)
    genes = {k: v for k, v in genome.to_dict().items() if k not in design}
    return {"format": GENOME_FORMAT, "version": GENOME_VERSION, "controller": controller,
            "parameters": genes, "design": design, "metadata": dict(metadata or {})}


def parse_genome_document(document) -> GenomeFile:
    if not isinstance(document, dict):
        raise GenomeError("genome file must hold a JSON object")
    if document.get("format") != GENOME_FORMAT:
        raise GenomeError(f"not a genome file: 'format' must be {GENOME_FORMAT!r}")
    if document.get("version") != GENOME_VERSION:
        raise GenomeError(f"unsupported genome version {document.get('version')!r}; "
                          f"this build reads version {GENOME_VERSION}")
    controller = document.get("controller", "neuromodulated")
    if controller not in CONTROLLERS:
        raise GenomeError(f"unknown controller {controller!r}; choose one of "
                          f"{', '.join(CONTROLLERS)}")
    parameters = document.get("parameters")
    if not isinstance(parameters, dict):
        raise GenomeError("genome file needs a 'parameters' object")
    unknown = sorted(set(parameters) - set(GENE_NAMES) - set(RETIRED_GENES))
    if unknown:
        raise GenomeError(f"unknown parameter(s) in genome file: {', '.join(unknown)}")
    parameters = read_parameters({**_design_block(document, parameters), **parameters})
    missing = [name for name in GENE_NAMES if name not in parameters]
    if missing:
        raise GenomeError(f"genome file lacks parameter(s): {', '.join(missing)}")
    metadata = document.get("metadata", {})
    if not isinstance(metadata, dict):
        raise GenomeError("genome 'metadata' must be an object")
    return GenomeFile(genome=Genome(**parameters), controller=controller, metadata=metadata)


def _design_block(document: dict, parameters: dict) -> dict:
    """A genome file's ``design`` (a file written before the design was its own holds the
    choices among its parameters, and none here)."""
    design = document.get("design", {})
    if not isinstance(design, dict):
        raise GenomeError("genome 'design' must be an object")
    for names, problem in ((set(design) - set(design_choices()), "unknown design choice(s)"),
                           (set(design) & set(parameters), "design and parameters both give")):
        if names:
            raise GenomeError(f"genome file: {problem} {', '.join(sorted(names))}")
    return design


def load_genome(path) -> GenomeFile:
    """Reads and validates a genome JSON file; raises GenomeError (one line) on bad input."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise GenomeError(f"genome file not found: {path}") from None
    except OSError as e:
        raise GenomeError(f"cannot read genome file {path}: {e.strerror}") from None
    except UnicodeDecodeError:
        raise GenomeError(f"not a genome file: {path} is binary, not UTF-8 JSON") from None
    try:
        document = json.loads(text)
    except json.JSONDecodeError as e:
        raise GenomeError(f"malformed genome file {path}: {e.msg} at line {e.lineno}") from None
    try:
        return parse_genome_document(document)
    except (GenomeError, TypeError) as e:
        raise GenomeError(f"{path}: {e}") from None


def load_genome_named(name_or_path) -> GenomeFile:
    """A genome file by path, or a shipped genome by name (``stage1``, ``example``, ...)."""
    from ..resources import models_dir
    path = Path(name_or_path)
    text = str(name_or_path)
    if not path.exists() and "/" not in text and not text.endswith(".json"):
        path = models_dir() / "genomes" / f"{text}.json"
    return load_genome(path)


def atomic_write_text(path, text: str) -> None:
    """Writes a file atomically: a temporary file in the same folder, then a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def save_genome(path, genome: Genome, *, controller: str = "neuromodulated",
                metadata: dict | None = None) -> None:
    document = genome_document(genome, controller=controller, metadata=metadata)
    atomic_write_text(path, json.dumps(document, indent=2) + "\n")
