# Two commands do all the set-up on a fresh machine (Python 3.11 + pip):
#   make demo   # creates .venv, installs the project, runs the demo on the shipped genome
#   make test   # creates .venv, installs the project and test tools, runs the tests
PYTHON ?= python3.11
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $(STAMP)

demo: $(STAMP)
	bash scripts/system-deps.sh graphviz
	$(BIN)/nmcpg demo --out out/demo

test: $(STAMP)
	bash scripts/system-deps.sh graphviz chromium
	$(BIN)/python -m pytest -q -n 2 --timeout 1800

bench: $(STAMP)
	$(BIN)/nmcpg bench

clean:
	rm -rf $(VENV) out
