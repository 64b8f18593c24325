"""A run's folder: its checkpoint (written atomically, read to resume), its history CSV
and the helpers both the GA (``evolution``) and CMA-ES (``refine``) write them with.
A run whose config holds an option since retired resumes only at the commit that wrote
it, which the refusal names."""

import csv
import dataclasses
import io
import json
import subprocess
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from ..model.biped import ROBOT_KEYS
from ..model.genome import atomic_write_text

CHECKPOINT_NAME = "checkpoint.json"
HISTORY_NAME = "history.csv"
CHAMPION_NAME = "champion.json"


def open_checkpoint(out_dir, config, *, resume: bool, extend: str) -> dict | None:
    """The checkpoint in ``out_dir`` to resume from, or None to start afresh (creating the
    folder). Raises ValueError when the folder holds a run and ``resume`` is off, or when
    the checkpoint's configuration differs from ``config`` (a dataclass) in anything but
    the field ``extend`` (the run's length, which a resume may raise). A field added since
    the checkpoint was written reads as its default; one retired since stops the resume
    with the commit that wrote the checkpoint (runs/README.md names each kept run's)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / CHECKPOINT_NAME
    if not path.exists():
        return None
    if not resume:
        raise ValueError(f"{out_dir} already holds a run; pass --resume to continue it or "
                         "choose another --out")
    state = read_checkpoint(out_dir)
    fields = {f.name for f in dataclasses.fields(config)}
    stored = _robot_apart(dict(state["config"]), fields)
    retired = sorted(set(stored) - fields)
    if retired:
        written = (state.get("commits") or ["an earlier commit"])[-1][:7]
        raise ValueError(f"--resume: {path} was written with {', '.join(retired)}, "
                         f"options since retired; resume it at commit {written}, which "
                         f"wrote it")
    stored[extend] = getattr(config, extend)
    try:  # the stored config read as this build's: fields added since (nested ones too)
        #   read as their defaults
        saved = _as_json(yaml_load_typed(schema=type(config), data=json.dumps(stored)))
    except (RuntimeError, ValueError, TypeError) as e:
        raise ValueError(f"--resume: {path} holds a configuration this build cannot read "
                         f"({e})") from None
    if saved != _as_json(config):
        raise ValueError(f"--resume: {path} was written with another configuration "
                         f"({saved})")
    return state


def _as_json(config) -> dict:
    """A config dataclass as its checkpoint stores it (tuples as lists)."""
    return json.loads(json.dumps(config_record(config)))


def config_record(value):
    """A config as plain data: a dataclass, or a Drake struct (``MultibodyPlantConfig``),
    as a record of its fields, nested ones too; tuples as lists."""
    if dataclasses.is_dataclass(value):
        return {f.name: config_record(getattr(value, f.name))
                for f in dataclasses.fields(value)}
    if hasattr(type(value), "__fields__"):  # a Drake struct's serialized fields
        return {f.name: config_record(getattr(value, f.name)) for f in type(value).__fields__}
    if isinstance(value, dict):
        return {key: config_record(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [config_record(item) for item in value]
    return value


# A plant config's fields stored before Drake's MultibodyPlantConfig was embedded, and
# their names there.
_MULTIBODY_RENAMED = {"time_step": "time_step",
                      "contact_approximation": "discrete_contact_approximation",
                      "stiction_tolerance": "stiction_tolerance"}


def _robot_apart(stored: dict, fields) -> dict:
    """A stored run config read as this build's: one written with the robot inside the
    numerics' plant has it moved to its own ``robot`` (None where the numerics were the
    start's), and the plant's step, contact approximation and stiction tolerance into
    Drake's ``multibody`` config."""
    if "robot" not in fields or "robot" in stored:
        return stored
    numerics = stored.get("numerics")
    if numerics is None:
        return {**stored, "robot": None}
    plant = dict(numerics.get("plant") or {})
    robot = {name: plant.pop(name) for name in ROBOT_KEYS if name in plant}
    plant["multibody"] = {**plant.get("multibody", {}),
                          **{new: plant.pop(old) for old, new in _MULTIBODY_RENAMED.items()
                             if old in plant}}
    return {**stored, "robot": robot, "numerics": {**numerics, "plant": plant}}


def write_history(out_dir, history, fields) -> None:
    """Writes ``out_dir``/history.csv (atomically): one row per generation, ``fields``
    and any other a row holds (a resumed run's older columns, such as the trial counts of
    a run raced before racing was retired) after them."""
    fields = list(dict.fromkeys([*fields, *(key for row in history for key in row)]))
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields, lineterminator="\n")
    writer.writeheader()
    writer.writerows(history)
    atomic_write_text(Path(out_dir) / HISTORY_NAME, buffer.getvalue())


def progress_bar(enabled: bool, *, total: int, initial: int, unit: str, desc: str):
    """A tqdm bar, or None when ``enabled`` is off."""
    if not enabled:
        return None
    from tqdm import tqdm
    return tqdm(total=total, initial=initial, unit=unit, desc=desc, dynamic_ncols=True)


def read_checkpoint(run_dir) -> dict:
    path = Path(run_dir) / CHECKPOINT_NAME
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"no checkpoint in {run_dir}") from None
    except json.JSONDecodeError as e:
        raise ValueError(f"corrupt checkpoint {path}: {e.msg}") from None


HISTORY_COLUMNS = ("generation", "best", "mean", "std")  # what every history.csv holds


def read_history(path) -> list[dict]:
    """The rows of a run's history.csv, numbers as floats; ValueError if it is not one."""
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        missing = [c for c in HISTORY_COLUMNS if c not in (reader.fieldnames or ())]
        if missing:
            raise ValueError(f"not a history file: no {', '.join(missing)} column")
        return [{k: float(v) for k, v in row.items()} for row in reader]


def _bits_to_str(bits) -> str:
    return "".join("1" if b else "0" for b in bits)


def _str_to_bits(text: str) -> np.ndarray:
    return np.array([c == "1" for c in text], dtype=np.uint8)


def _git_commit() -> str:
    """HEAD of the package's repository, with "-dirty" when its tracked files under
    ``nmcpg_drake/`` differ from it (the run's code is then not that commit's)."""
    here = Path(__file__).resolve().parents[1]  # the package folder, every wing
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                             cwd=here, timeout=5)
        commit = out.stdout.strip()
        if not commit:
            return "unknown"
        changed = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no",
                                  "--", "."], capture_output=True, text=True, cwd=here,
                                 timeout=5)
        return commit + ("-dirty" if changed.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


