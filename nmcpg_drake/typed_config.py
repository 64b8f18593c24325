"""Typed configs that compose: a YAML file may name a ``base`` file, which it overrides.

A run config is a dataclass read by Drake's ``yaml_load_typed``. A file whose root holds
``base: OTHER.yaml`` (a path relative to the file's folder) is read over that file's
config: what it sets replaces the base's, nested records merged key by key (Drake's
``defaults`` with ``retain_map_defaults``), lists replaced whole. Bases may chain; a cycle
is refused.

A run config's ``numerics`` (a schema with that field: ``EvolutionConfig``,
``RefineConfig``) is said, never implied: a record of them (``{plant: {...}}``), or one
word, ``start`` (the start genome's own, or on resume the run's own) or ``chosen`` (today's
defaults, ``Numerics()``). A file, with its bases, that says neither, or says ``{}`` (which
read as the defaults while leaving the key out read as the start's), is refused.

Its ``robot`` (``biped.RobotConfig``: the feet, the torso axis, the base) goes with the
numerics unless the file names one: the start's with ``numerics: start``, else the chosen
robot. ``robot: {}`` is refused likewise.
"""

import dataclasses
from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_load_typed

BASE_KEY = "base"
NUMERICS_KEY = "numerics"
ROBOT_KEY = "robot"
NUMERICS_WORDS = ("start", "chosen")


def load_typed_config(schema, filename):
    """``schema``'s config from ``filename``, over its ``base`` (if it names one)."""
    config, said = _load(schema, Path(filename), ())
    if _has_numerics(schema) and said is None:
        raise ValueError(f"{filename}: say the run's numerics: numerics: start (the start's "
                         f"own), numerics: chosen (today's defaults), or a record of them")
    if said == "start":
        config = dataclasses.replace(config, numerics=None)
    elif said == "chosen":
        from .model.numerics import Numerics
        config = dataclasses.replace(config, numerics=Numerics())
    if said not in (None, "start") and getattr(config, ROBOT_KEY, "") is None:
        from .model.biped import RobotConfig
        config = dataclasses.replace(config, robot=RobotConfig())
    return config


def _has_numerics(schema) -> bool:
    return NUMERICS_KEY in {field.name for field in dataclasses.fields(schema)}


def _numerics_word(root: dict, path: Path):
    """What ``root`` says of the numerics: None (nothing), a word, or "record"; a word is
    taken out of ``root`` (the typed reader sees a record only)."""
    if NUMERICS_KEY not in root:
        return None
    value = root[NUMERICS_KEY]
    if isinstance(value, str):
        if value not in NUMERICS_WORDS:
            raise ValueError(f"{path}: numerics: {value} is not one of "
                             f"{', '.join(NUMERICS_WORDS)} nor a record")
        del root[NUMERICS_KEY]
        return value
    if value == {} or value is None:
        raise ValueError(f"{path}: numerics: {{}} is refused (it read as today's defaults "
                         f"while no key read as the start's): say numerics: chosen or "
                         f"numerics: start")
    return "record"


def _load(schema, path: Path, seen):
    """(config, what the file and its bases said of the numerics: None, a word, "record")."""
    text = path.read_text()
    root = yaml.safe_load(text) or {}
    if not isinstance(root, dict):
        raise ValueError(f"{path}: a config is a mapping, got {type(root).__name__}")
    said = _numerics_word(root, path) if _has_numerics(schema) else None
    if ROBOT_KEY in root and not root[ROBOT_KEY]:
        raise ValueError(f"{path}: robot: {{}} is refused (it read as the chosen robot "
                         f"while no key reads as the numerics' own): name the robot's "
                         f"fields or leave the key out")
    if BASE_KEY not in root:
        data = text if said in (None, "record") else yaml.safe_dump(root)
        return yaml_load_typed(schema=schema, data=data), said
    base_path = (path.parent / str(root.pop(BASE_KEY))).resolve()
    if base_path in seen or base_path == path.resolve():
        raise ValueError(f"{path}: its bases form a cycle through {base_path.name}")
    if not base_path.is_file():
        raise ValueError(f"{path}: base config not found: {base_path}")
    base, base_said = _load(schema, base_path, seen + (path.resolve(),))
    if said in NUMERICS_WORDS:  # the word replaces the base's record whole
        base = dataclasses.replace(base, numerics=None)
    config = yaml_load_typed(schema=schema, data=yaml.safe_dump(root), defaults=base)
    return config, said or base_said
