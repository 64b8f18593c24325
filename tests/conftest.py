import logging

import pytest

logging.getLogger("drake").setLevel(logging.ERROR)


@pytest.fixture(scope="session")
def example_genome():
    from nmcpg_drake.genome import load_genome
    from nmcpg_drake.resources import genome_path
    return load_genome(genome_path("example")).genome
