"""nmcpg_drake: neuromodulated Matsuoka CPGs walking a Drake biped.

A rebuild, on Drake, of Ishiguro, Fujii and Eggenberger Hotz, "Neuromodulated Control of
Bipedal Locomotion Using a Polymorphic CPG Circuit" (Adaptive Behavior 11(1), 2003).

The package in wings, each importing only from the wings below it:

* :mod:`nmcpg_drake.model`: what is simulated: the biped (``biped``), the terrains
  (``terrain``), the circuit's layout (``network``), the evolved parameters (``genome``)
  and the numerics they walk on (``numerics``).
* :mod:`nmcpg_drake.systems`: the controller's Drake LeafSystems, one a module: Matsuoka
  oscillators, hip feedback, incline sensor, incline neuron, neuromodulator diffuser,
  receptor synapses, incline feedback, actuators, foot contact, and the fused controller.
* :mod:`nmcpg_drake.evolve`: fitness evaluation (pool or Dask), the binary GA, CMA-ES.
* :mod:`nmcpg_drake.stability`: Poincare return maps and Floquet multipliers of the gait.

At the top, the pieces that join the wings: ``builder`` (the diagram), ``trial`` (one
simulated trial), ``gait`` (gait metrics), ``experiments``, ``report``, ``bench``, ``plots``,
``cli``, ``resources``, ``parsing`` and ``diagram_drawing``.

The public surface for scripts and notebooks, imported on first use (so that ``nmcpg
--help`` does not load Drake)::

    from nmcpg_drake import CpgBipedDiagram, TerrainConfig, TrialConfig, TrialRunner
    from nmcpg_drake import load_genome_named
    from nmcpg_drake import add_biped, add_cpg_controller  # on one's own DiagramBuilder
"""

import importlib

__version__ = "0.1.0"

_PUBLIC = {
    "ControllerConfig": "nmcpg_drake.builder",
    "CpgBipedDiagram": "nmcpg_drake.builder",
    "add_cpg_controller": "nmcpg_drake.builder",
    "add_biped": "nmcpg_drake.model.biped",
    "TrialConfig": "nmcpg_drake.trial",
    "TrialResult": "nmcpg_drake.trial",
    "TrialRunner": "nmcpg_drake.trial",
    "PushConfig": "nmcpg_drake.trial",
    "TerrainConfig": "nmcpg_drake.model.terrain",
    "PlantConfig": "nmcpg_drake.model.numerics",
    "RobotConfig": "nmcpg_drake.model.biped",
    "Numerics": "nmcpg_drake.model.numerics",
    "Genome": "nmcpg_drake.model.genome",
    "load_genome": "nmcpg_drake.model.genome",
    "load_genome_named": "nmcpg_drake.model.genome",
    "save_genome": "nmcpg_drake.model.genome",
    "gait_metrics": "nmcpg_drake.gait",
}

__all__ = sorted(_PUBLIC)


def __getattr__(name):
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'nmcpg_drake' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(list(globals()) + __all__)
