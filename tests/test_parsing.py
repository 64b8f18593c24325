"""The command-line value parsers (nmcpg_drake.parsing)."""

import pytest

from nmcpg_drake.parsing import join_negative_values, parse_floats


def test_parse_floats():
    assert parse_floats("3, -4,5.5,", flag="--slopes", unit="degrees") == [3.0, -4.0, 5.5]
    with pytest.raises(ValueError, match="--slopes takes comma-separated degrees, got 'up'"):
        parse_floats("up", flag="--slopes", unit="degrees")
    with pytest.raises(ValueError, match="--slopes is empty"):
        parse_floats(" , ", flag="--slopes", unit="degrees")


def test_join_negative_values():
    # A list that starts with a negative number is joined to its flag ...
    assert join_negative_values(["--slopes", "-4,-5", "--levels", "3"]) == [
        "--slopes=-4,-5", "--levels", "3"]
    assert join_negative_values(["--centre", "-0.2,1e-1"]) == ["--centre=-0.2,1e-1"]
    # ... and nothing else is touched: one negative number (argparse takes it as it is),
    # a list that starts positive, a flag already joined, a flag followed by a flag.
    for argv in (["--slope-deg", "-5"], ["--slopes", "3,-4"], ["--slopes=-1,-2"],
                 ["--no-progress", "--slopes", "1"], ["-h"]):
        assert join_negative_values(argv) == argv
