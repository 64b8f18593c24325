"""Small parsers of command-line values, shared by the CLI and the analysis scripts."""

import math
import re


def parse_floats(text: str, *, flag: str, unit: str) -> list[float]:
    """A comma-separated list of numbers (``flag`` and ``unit`` name it in the error)."""
    try:
        values = [float(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise ValueError(f"{flag} takes comma-separated {unit}, got {text!r}") from None
    if not values:
        raise ValueError(f"{flag} is empty")
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"{flag} takes finite {unit}, got {text!r}")
    return values


def join_negative_values(argv: list[str]) -> list[str]:
    """``argv`` with each ``--flag -4,-5`` written ``--flag=-4,-5``: argparse takes a value
    that starts with ``-`` for an option unless it is one plain negative number, so a list
    of numbers that starts with a negative one (``--slopes -4,-5``) would be refused."""
    out = []
    for token in argv:
        if (out and out[-1].startswith("--") and "=" not in out[-1]
                and re.fullmatch(r"-[\d.][\d.eE+-]*(,\s*-?[\d.][\d.eE+-]*)+,?", token)):
            out[-1] = f"{out[-1]}={token}"
        else:
            out.append(token)
    return out
