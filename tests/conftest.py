import logging

import pytest

logging.getLogger("drake").setLevel(logging.ERROR)


@pytest.fixture(scope="session")
def example_genome():
    from nmcpg_drake.model.genome import load_genome
    from nmcpg_drake.resources import genome_path
    return load_genome(genome_path("example")).genome


@pytest.fixture(scope="session")
def stage1_genome():
    """A genome that walks (tests/data/walker.json: fixed, whatever is shipped later)."""
    from pathlib import Path
    from nmcpg_drake.model.genome import load_genome
    return load_genome(Path(__file__).resolve().parent / "data" / "walker.json").genome
