"""The test suite, mirroring the package's wings (systems/, model/, evolve/, stability/)."""

from pathlib import Path

TESTS_DIR = Path(__file__).resolve().parent
REPO = TESTS_DIR.parent
DATA = TESTS_DIR / "data"
