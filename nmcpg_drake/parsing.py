"""Small parsers of command-line values, shared by the CLI and the analysis scripts."""


def parse_floats(text: str, *, flag: str, unit: str) -> list[float]:
    """A comma-separated list of numbers (``flag`` and ``unit`` name it in the error)."""
    try:
        values = [float(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise ValueError(f"{flag} takes comma-separated {unit}, got {text!r}") from None
    if not values:
        raise ValueError(f"{flag} is empty")
    return values
