"""The one place that finds the project's resources (URDF, shipped genomes).

Paths are resolved relative to this package, never the working directory. The package is
installed in editable mode (``pip install -e .``), so the repository's ``models/`` folder
sits next to the package folder.
"""

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


def models_dir() -> Path:
    """The repository's ``models/`` folder."""
    candidate = _PACKAGE_DIR.parent / "models"
    if not candidate.is_dir():
        raise FileNotFoundError(
            f"models/ not found next to the package at {candidate}; install the project "
            "with `pip install -e .` from a checkout")
    return candidate


def resource_path(relative: str) -> Path:
    """A file under ``models/``, e.g. ``resource_path("biped.urdf")``."""
    path = models_dir() / relative
    if not path.exists():
        raise FileNotFoundError(f"resource not found: {path}")
    return path


def urdf_path() -> Path:
    return resource_path("biped.urdf")


def genome_path(name: str) -> Path:
    """A shipped genome by its stem, e.g. ``genome_path("stage2")``."""
    return resource_path(f"genomes/{name}.json")
