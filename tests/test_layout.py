"""The package layout is the architecture: LeafSystems in systems/, and imports run downward.

Wings, lowest first: model/ -> systems/ -> evolve/, stability/. The top-level modules join
them. The import rules are read from the source (every ``import`` and ``from`` statement,
at module level or inside a function), so a lazy import cannot slip past them.
"""

import ast
import importlib
import inspect

import pytest
from pydrake.systems.framework import LeafSystem

from tests import REPO

PACKAGE = REPO / "nmcpg_drake"
WINGS = ("model", "systems", "evolve", "stability")
# What each wing may not import from.
FORBIDDEN = {
    "model": {"systems", "evolve", "stability"},
    "systems": {"evolve", "stability"},
}
# The helpers that live beside the LeafSystems without being one.
SYSTEM_HELPERS = {"_params", "controller"}


def _modules(folder):
    return sorted(p for p in folder.glob("*.py") if p.name != "__init__.py")


def _imported(path):
    """Every module that ``path`` imports, as a dotted name below nmcpg_drake (or outside)."""
    package = path.relative_to(REPO).with_suffix("").parts[:-1]  # e.g. ("nmcpg_drake", "model")
    names = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - node.level + 1]
                names.append(".".join([*base, *(node.module.split(".") if node.module else [])]))
            else:
                names.append(node.module)
        elif isinstance(node, ast.Import):
            names.extend(alias.name for alias in node.names)
    return names


def _wing_of(dotted):
    parts = dotted.split(".")
    if parts[0] == "nmcpg_drake" and len(parts) >= 2 and parts[1] in WINGS:
        return parts[1]
    return None


def test_the_import_reader_resolves_relative_imports(tmp_path):
    assert _wing_of("nmcpg_drake.model.biped") == "model"
    assert _wing_of("nmcpg_drake.evolve") == "evolve"
    assert _wing_of("nmcpg_drake.builder") is None
    names = _imported(PACKAGE / "systems" / "hip_feedback.py")
    assert "nmcpg_drake.model.network" in names
    assert "nmcpg_drake.systems._params" in names


@pytest.mark.parametrize("wing", sorted(FORBIDDEN))
def test_no_import_runs_from_a_lower_wing_to_a_higher_one(wing):
    offenders = []
    for path in _modules(PACKAGE / wing):
        for name in _imported(path):
            if _wing_of(name) in FORBIDDEN[wing]:
                offenders.append(f"{path.relative_to(REPO)} imports {name}")
    assert not offenders, "\n".join(offenders)


def test_every_wing_is_a_package_with_a_docstring():
    for wing in WINGS:
        module = importlib.import_module(f"nmcpg_drake.{wing}")
        assert module.__doc__ and len(module.__doc__) > 100, wing


def _leaf_systems(module):
    return [obj for _, obj in inspect.getmembers(module, inspect.isclass)
            if issubclass(obj, LeafSystem) and obj.__module__ == module.__name__]


@pytest.mark.parametrize("path", _modules(PACKAGE / "systems"), ids=lambda p: p.stem)
def test_each_systems_module_defines_a_leaf_system(path):
    module = importlib.import_module(f"nmcpg_drake.systems.{path.stem}")
    if path.stem in SYSTEM_HELPERS:
        assert not _leaf_systems(module)
    else:
        assert len(_leaf_systems(module)) == 1, path.stem


@pytest.mark.parametrize("path", _modules(PACKAGE), ids=lambda p: p.stem)
def test_no_top_level_module_is_a_leaf_system(path):
    module = importlib.import_module(f"nmcpg_drake.{path.stem}")
    assert not _leaf_systems(module)


def test_the_public_surface_builds_a_diagram_and_runs_a_trial():
    import nmcpg_drake

    for name in nmcpg_drake.__all__:  # each name imports (dir() would only echo __all__)
        assert getattr(nmcpg_drake, name) is not None, name
    genome_file = nmcpg_drake.load_genome_named("stage1")
    built = nmcpg_drake.CpgBipedDiagram(
        controller=genome_file.controller, terrain=nmcpg_drake.TerrainConfig(kind="flat"),
        robot=genome_file.robot, numerics=genome_file.numerics)
    result = nmcpg_drake.TrialRunner(built).run(
        genome_file.genome, nmcpg_drake.TrialConfig(duration=1.0))
    assert result.sim_time_s == pytest.approx(1.0)
    assert not result.fell and result.distance_m > 0.1
    assert set(result.logs) >= {"time", "plant_state"}
    # A genome's numerics without its robot would walk it on the chosen feet: refused.
    with pytest.raises(ValueError, match="numerics without a robot"):
        nmcpg_drake.CpgBipedDiagram(numerics=genome_file.numerics)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        nmcpg_drake.nope


def test_the_systems_surface_exports_every_leaf_system_and_its_params():
    """``from nmcpg_drake.systems import MatsuokaCpg, MatsuokaParams, CpgController`` and
    the like: every LeafSystem of the systems wing, and every params dataclass, by name; a
    name in ``__all__`` that does not import fails here."""
    import dataclasses
    import nmcpg_drake.systems as systems
    for name in systems.__all__:
        assert getattr(systems, name).__name__ == name
    modules = [importlib.import_module(f"nmcpg_drake.systems.{p.stem}")
               for p in _modules(PACKAGE / "systems")]
    leaves = {cls.__name__ for m in modules for cls in _leaf_systems(m)}
    params = {obj.__name__ for m in modules for _, obj in inspect.getmembers(m, inspect.isclass)
              if dataclasses.is_dataclass(obj) and obj.__module__ == m.__name__
              and obj.__name__.endswith("Params")}
    assert leaves and params and leaves | params <= set(systems.__all__)


def _package_sources():
    return sorted(PACKAGE.rglob("*.py"))


def _docstrings(tree):
    """The ids of the string constants that are docstrings (module, class, function)."""
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                ids.add(id(body[0].value))
    return ids


def test_modules_and_functions_stay_small():
    """A module a newcomer can read: at most 500 lines, each function at most 80."""
    too_long = []
    for path in _package_sources():
        text = path.read_text()
        if text.count("\n") > 500:
            too_long.append(f"{path.relative_to(REPO)}: {text.count(chr(10))} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > 80:
                    too_long.append(f"{path.relative_to(REPO)}:{node.lineno} {node.name}: "
                                    f"{length} lines")
    assert not too_long, "\n".join(too_long)


def test_the_package_is_self_contained():
    """No file executed by path, no run folder read: the package's code names neither
    (``runs/`` may appear in a docstring, as where a result came from)."""
    offenders = []
    for path in _package_sources():
        tree = ast.parse(path.read_text())
        docstrings = _docstrings(tree)
        for node in ast.walk(tree):
            name = (node.attr if isinstance(node, ast.Attribute)
                    else node.id if isinstance(node, ast.Name) else None)
            if name in ("exec", "runpy", "spec_from_file_location", "exec_module",
                        "run_path"):
                offenders.append(f"{path.relative_to(REPO)}:{node.lineno} {name}")
            if (isinstance(node, ast.Constant) and isinstance(node.value, str)
                    and id(node) not in docstrings
                    and "runs/" in node.value):
                offenders.append(f"{path.relative_to(REPO)}:{node.lineno} {node.value!r}")
    assert not offenders, "\n".join(offenders)


def test_history_lives_in_the_docs():
    """Dated notes go in docs/ (design.md's history, the research log), not the code."""
    import re
    dated = [f"{path.relative_to(REPO)}:{k}" for path in _package_sources()
             for k, line in enumerate(path.read_text().splitlines(), 1)
             if re.search(r"20\d\d-\d\d-\d\d", line)]
    assert len(dated) <= 5, "\n".join(dated)
