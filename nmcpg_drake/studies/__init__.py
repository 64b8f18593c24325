"""The study's experiments (its Figures 5-10), one module each, as the report runs them.

Each module has a ``Config`` (a dataclass: the genome(s), durations and the output folder)
and ``run(*, config) -> dict`` (writes its figures and JSON under ``config.out`` and returns
its summary). ``nmcpg report`` runs them all (``report.STUDIES``, in its order);
``analysis/<name>.py`` runs one from the command line (``python analysis/flat_gait.py
--help``). They sit above the wings (model, systems, evolve, stability) and import from
them, never the reverse.
"""
