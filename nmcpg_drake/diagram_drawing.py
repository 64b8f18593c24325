"""Drawing a Drake diagram with pydot; falls back to the .dot text without Graphviz."""

from __future__ import annotations

import shutil
from pathlib import Path

import pydot


def write_diagram(diagram, out, *, max_depth: int = 1) -> str:
    """Writes the diagram's graph to ``out``; returns a one-line account of what it wrote."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    dot_text = diagram.GetGraphvizString(max_depth=max_depth)
    fmt = out.suffix.lstrip(".").lower() or "svg"
    if fmt == "dot":
        out.write_text(dot_text)
        return f"wrote {out}"
    if shutil.which("dot") is None:
        fallback = out.with_suffix(".dot")
        fallback.write_text(dot_text)
        return (f"Graphviz's `dot` was not found; wrote the graph as text to {fallback} "
                "(install graphviz to render it)")
    (graph,) = pydot.graph_from_dot_data(dot_text)
    graph.write(str(out), format=fmt)
    return f"wrote {out}"
