# repro: one command per job.  Every target depends on the setup stamp, so any of them works as the
# first command on a fresh clone (only Python 3.11 and make are needed).

PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.setup-stamp
BUILD  := build
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0

.PHONY: setup data figures test lint bench sync clean help

help:
	@echo "make figures  - set up, build synthetic datasets, execute every notebook, write figures/"
	@echo "make test     - set up, run unit/ground-truth tests and a quick papermill run of every notebook"
	@echo "make lint     - ruff: lint and format check (part of make test)"
	@echo "make bench    - set up, run benchmarks/ and print the table"
	@echo "make data     - write the cached synthetic datasets to data/"
	@echo "make sync     - re-pair notebooks/*.py with their .ipynb (jupytext)"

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

sync: $(STAMP)
	$(VENV)/bin/jupytext --sync notebooks/*.py

clean:
	rm -rf $(BUILD) .pytest_cache
