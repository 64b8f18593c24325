"""One check for a typed config's numeric fields: each within its interval."""

import math


def check_intervals(config, checks, *, label: str = "") -> None:
    """Raises ValueError, in one line, for the first field of ``config`` that is not a
    finite number in its interval. ``checks``: (field, low, high, low end open) tuples,
    the high end closed; ``label`` prefixes the field's name in the message."""
    for name, lo, hi, lo_open in checks:
        value = getattr(config, name)
        if not (math.isfinite(value) and (value > lo if lo_open else value >= lo)
                and value <= hi):
            raise ValueError(f"{label}{name} must be in {'(' if lo_open else '['}{lo:g}, "
                             f"{hi:g}], got {value}")
