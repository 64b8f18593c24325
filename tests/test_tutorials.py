"""Every tutorial notebook runs top to bottom, headless; a failing cell fails the test."""


import nbformat
import pytest
from nbclient import NotebookClient
from tests import REPO

TUTORIALS = sorted((REPO / "tutorials").glob("*.ipynb"))


def test_tutorials_are_there_and_stored_without_outputs():
    assert len(TUTORIALS) == 6
    for path in TUTORIALS:
        book = nbformat.read(path, as_version=4)
        assert book.cells[0].cell_type == "markdown" and "What this teaches" in book.cells[0].source
        assert "What to try next" in book.cells[-1].source
        for cell in book.cells:
            if cell.cell_type == "code":
                assert not cell.outputs and cell.execution_count is None, path.name


@pytest.mark.parametrize("path", TUTORIALS, ids=[p.stem for p in TUTORIALS])
def test_tutorial_executes(path, monkeypatch):
    monkeypatch.setenv("NMCPG_TUTORIAL_FAST", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    book = nbformat.read(path, as_version=4)
    # Run where a user opens it, beside the notebooks: what it writes must not land there.
    before = {p.name for p in path.parent.iterdir()}
    client = NotebookClient(book, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError when a cell fails
    assert {p.name for p in path.parent.iterdir()} == before, "a generated file in tutorials/"
    errors = [o for c in book.cells if c.cell_type == "code" for o in c.outputs
              if o.output_type == "error"]
    assert not errors
