"""Typed configs that compose: a YAML file may name a ``base`` file, which it overrides.

A run config is a dataclass read by Drake's ``yaml_load_typed``. A file whose root holds
``base: OTHER.yaml`` (a path relative to the file's folder) is read over that file's
config: what it sets replaces the base's, nested records merged key by key (Drake's
``defaults`` with ``retain_map_defaults``), lists replaced whole. Bases may chain; a cycle
is refused.
"""

from pathlib import Path

import yaml
from pydrake.common.yaml import yaml_load_typed

BASE_KEY = "base"


def load_typed_config(schema, filename, *, _seen=()):
    """``schema``'s config from ``filename``, over its ``base`` (if it names one)."""
    path = Path(filename)
    text = path.read_text()
    root = yaml.safe_load(text) or {}
    if not isinstance(root, dict):
        raise ValueError(f"{path}: a config is a mapping, got {type(root).__name__}")
    if BASE_KEY not in root:
        return yaml_load_typed(schema=schema, data=text)
    base_path = (path.parent / str(root.pop(BASE_KEY))).resolve()
    if base_path in _seen or base_path == path.resolve():
        raise ValueError(f"{path}: its bases form a cycle through {base_path.name}")
    if not base_path.is_file():
        raise ValueError(f"{path}: base config not found: {base_path}")
    base = load_typed_config(schema, base_path, _seen=_seen + (path.resolve(),))
    return yaml_load_typed(schema=schema, data=yaml.safe_dump(root), defaults=base)
