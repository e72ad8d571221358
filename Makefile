# repro: one command per job.  Every target depends on the setup stamp, so any of them works as the
# first command on a fresh clone (only Python 3.11 and make are needed).

PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.setup-stamp
LAB_STAMP := $(VENV)/.lab-stamp
BUILD  := build
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0

.PHONY: setup data figures test lint bench sync lab clean help

help:
	@echo "make figures  - set up, build synthetic datasets, execute every notebook, write figures/"
	@echo "make test     - set up, run unit/ground-truth tests and a quick papermill run of every notebook"
	@echo "make lint     - ruff: lint and format check (part of make test)"
	@echo "make bench    - set up, run benchmarks/ and print the table"
	@echo "make data     - write the cached synthetic datasets to data/"
	@echo "make sync     - re-pair notebooks/*.py with their .ipynb (jupytext)"
	@echo "make lab      - install the pinned JupyterLab (once) and open it on notebooks/ with the repro kernel"

setup: $(STAMP)

$(STAMP): environment.toml pyproject.toml tools/env.py
	$(PYTHON) tools/env.py check-python
	$(PYTHON) tools/env.py check-pyproject
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PYTHON) tools/env.py requirements runtime test bench > $(VENV)/requirements.txt
	$(PYTHON) tools/env.py constraints > $(VENV)/constraints.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements.txt -c $(VENV)/constraints.txt
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m ipykernel install --sys-prefix --name $$($(PYTHON) tools/env.py kernel) --display-name "Python (repro)" > /dev/null
	touch $(STAMP)

data: $(STAMP)
	$(PY) -m repro.synthetic.cache data

figures: data
	$(PY) tools/run_notebooks.py --output-dir figures --build-dir $(BUILD)/notebooks

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

test: lint
	$(PY) -m pytest

bench: $(STAMP)
	$(PY) benchmarks/run.py

# JupyterLab is pinned in environment.toml's `interactive` group; installed once, on first `make lab`.
$(LAB_STAMP): $(STAMP) environment.toml
	$(PYTHON) tools/env.py requirements interactive > $(VENV)/requirements-interactive.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-interactive.txt -c $(VENV)/constraints.txt
	touch $(LAB_STAMP)

LAB_ARGS ?=
lab: $(LAB_STAMP)
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks --config=tools/jupyter_server_config.py $(LAB_ARGS)

sync: $(STAMP)
	$(VENV)/bin/jupytext --sync notebooks/*.py

clean:
	rm -rf $(BUILD) .pytest_cache
