"""The README is the front door: short, and its Python example runs as written."""

import re
import subprocess
import sys

from tests import REPO

README = REPO / "README.md"


def test_readme_is_at_most_15_kb():
    assert len(README.read_bytes()) <= 15_000


def test_the_readmes_python_example_runs(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert len(blocks) == 1
    script = tmp_path / "example.py"
    script.write_text(blocks[0])
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=300, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    assert len(lines) == 3 and "weights" in lines[1]


def test_every_file_the_readme_links_exists():
    for target in re.findall(r"\]\(([^)#]+)\)", README.read_text()):
        if not target.startswith("http"):
            assert (REPO / target).exists(), target
