# repro: one command per job (`make help`).  Every target depends on the setup stamp, so any of
# them works as the first command on a fresh clone (only Python 3.11 and make are needed).
#
# The figures are a real build: each `figures/<stem>.png` (with its .pdf, its .csv sidecar and the
# executed notebook in build/notebooks/) is a target of its own, rebuilt when its notebook, a
# library source or a shipped data file is newer.  Notebooks that draw the same cached result
# (repro.runner.cached) may run at once under -j2: the cache computes each entry once, under a lock.

PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.setup-stamp
BUILD  := build
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0

# Where the figures and the executed notebooks go; `make verify` points both at a temporary folder.
FIGDIR ?= figures
NBDIR  ?= $(BUILD)/notebooks

# Notebook stems come from the jupytext sources (a leading underscore marks a private helper file);
# what every figure depends on: the library and the shipped data (not `make data`'s cache).
STEMS    := $(sort $(filter-out _%,$(basename $(notdir $(wildcard notebooks/*.py)))))
# Under -j2 the three longest notebooks start first, so the build does not end on one of them alone
# (any order gives the same figures).
FIRST    := fatigue_learning_fig10_pen_path arbitration_app08_fatigue_adaptation arbitration_app02_fatigue_long
ORDERED  := $(filter $(STEMS),$(FIRST)) $(filter-out $(FIRST),$(STEMS))
LIB_SRC  := $(shell find src/repro -name '*.py' -not -path '*/__pycache__/*')
DATA_SRC := $(shell find data -type f -not -path 'data/synthetic/*' 2>/dev/null)
FIGURES  := $(foreach ext,png csv pdf,$(ORDERED:%=$(FIGDIR)/%.$(ext)))
MANIFEST := figures/MANIFEST.sha256

.PHONY: help setup data list figures figure-files manifest verify book book-check test lint bench \
	sweeps lab test-browser sync clean

help:  ## this list
	@grep -hE '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/^([a-z-]+):.*## /make \1\t- /' | expand -t 20

setup: $(STAMP)  ## create .venv from environment.toml (exact versions), install repro and its kernel

$(STAMP): environment.toml pyproject.toml tools/env.py
	$(PYTHON) tools/env.py check-python
	$(PYTHON) tools/env.py check-pyproject
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PYTHON) tools/env.py requirements runtime test bench > $(VENV)/requirements.txt
	$(PYTHON) tools/env.py constraints > $(VENV)/constraints.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements.txt -c $(VENV)/constraints.txt
	$(PY) -m pip install --quiet --no-deps -e .
	$(PY) -m ipykernel install --sys-prefix --name $$($(PYTHON) tools/env.py kernel) --display-name "Python (repro)" > /dev/null
	$(PY) tools/compile_kernels.py
	touch $(STAMP)

# An optional dependency group of environment.toml, installed once into .venv (its own stamp).
$(VENV)/.%-stamp: $(STAMP) environment.toml
	$(PYTHON) tools/env.py requirements $* > $(VENV)/requirements-$*.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-$*.txt -c $(VENV)/constraints.txt
	touch $@

data: $(STAMP)  ## write the cached synthetic datasets to data/synthetic/
	$(PY) -m repro.synthetic.cache data

list:  ## print the notebook stems
	@printf '%s\n' $(STEMS)

# One notebook run writes the sidecar, the PDF, the executed notebook and the PNG (one recipe).  The
# PNG hangs on the sidecar because it is committed and the sidecar is not: on a fresh clone `make
# figures/<stem>.png` must still run the notebook.  The setup stamp is order-only: re-creating
# .venv does not make every figure stale.
$(FIGDIR)/%.csv $(FIGDIR)/%.pdf $(NBDIR)/%.ipynb: notebooks/%.ipynb notebooks/%.py $(LIB_SRC) $(DATA_SRC) | $(STAMP)
	$(PY) tools/run_notebooks.py --output-dir $(FIGDIR) --build-dir $(NBDIR) $(RUN_ARGS) $*

# Keep every file a rule made (make would delete them as intermediate files).
.PRECIOUS: $(FIGDIR)/%.csv $(FIGDIR)/%.pdf $(NBDIR)/%.ipynb

notebooks/%.ipynb:
	@echo "$@ is missing: run \`make sync\` to pair notebooks/$*.py"; exit 1

$(STEMS:%=$(FIGDIR)/%.png): $(FIGDIR)/%.png: $(FIGDIR)/%.csv
	@test -s $@ || { echo "$< was written but $@ was not"; exit 1; }
	@touch $@

figures: $(MANIFEST)  ## execute the notebooks whose inputs changed, write figures/ and its manifest

figure-files: $(FIGURES) $(FIGDIR)/claims.csv  ## the figure files alone, without the manifest

$(FIGDIR)/claims.csv: $(STEMS:%=$(FIGDIR)/%.csv) tools/collect_claims.py
	$(PY) tools/collect_claims.py $(FIGDIR)

# Committed: the SHA-256 of every sidecar and PNG, and the sidecars' numbers (MANIFEST.numbers.json).
$(MANIFEST): $(FIGURES) figures/claims.csv tools/manifest.py
	$(PY) tools/manifest.py write figures --stems $(STEMS)

manifest: $(STAMP)  ## rewrite figures/MANIFEST.* from the figures there
	$(PY) tools/manifest.py write figures --stems $(STEMS)

# From scratch (fresh figure, notebook and cache folders); `make -j2 verify STEMS="a b"` for some.
VERIFY_STEMS := $(if $(filter command line,$(origin STEMS)),--stems $(STEMS))
verify: $(STAMP)  ## rebuild every figure in a temporary folder, compare with the manifest
	@tmp=$$(mktemp -d "$${TMPDIR:-/tmp}/repro-verify.XXXXXX"); echo "rebuilding every figure in $$tmp"; \
	REPRO_CACHE=$$tmp/cache $(MAKE) --no-print-directory FIGDIR=$$tmp/figures NBDIR=$$tmp/notebooks \
		figure-files && \
	$(PY) tools/manifest.py verify $$tmp/figures --reference figures $(VERIFY_STEMS); \
	status=$$?; mkdir -p $(BUILD); cp -f $$tmp/figures/claims.csv $(BUILD)/verify-claims.csv 2>/dev/null; \
	rm -rf "$$tmp"; exit $$status

book: $(VENV)/.docs-stamp  ## render build/notebooks (never executed here) into build/book/
	$(PY) docs/build.py --notebooks $(NBDIR) --sidecars $(FIGDIR) --out $(BUILD)/book

book-check: $(STAMP)  ## open every page of build/book in headless Chromium, check it
	$(PY) tools/book_check.py $(BUILD)/book

lint: $(STAMP)  ## ruff: lint and format check (part of make test)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

test: lint  ## unit and ground-truth tests, a quick papermill run of every notebook
	$(PY) -m pytest

bench: $(STAMP)  ## benchmarks against peer libraries, printed as a table
	$(PY) benchmarks/run.py

sweeps: $(STAMP)  ## the stored grids into data/sweeps/: paper 1's weighting, paper 2's loops (REPRO_JOBS)
	$(PY) tools/sweeps.py
	$(PY) tools/sweeps_loops.py

LAB_ARGS ?=
lab: $(VENV)/.interactive-stamp  ## open the pinned JupyterLab on notebooks/ (kernel "Python (repro)")
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks --config=tools/jupyter_server_config.py $(LAB_ARGS)

test-browser: $(VENV)/.interactive-stamp  ## both explorers in that JupyterLab, in headless Chromium
	$(PY) -m pytest -m browser -rs tests/test_explore_jupyterlab.py

sync: $(STAMP)  ## re-pair notebooks/*.py with their .ipynb (jupytext)
	$(VENV)/bin/jupytext --sync notebooks/*.py

clean:  ## remove build/
	rm -rf $(BUILD) .pytest_cache
