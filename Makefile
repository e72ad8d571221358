# repro: one command per job.  Every target depends on the setup stamp, so any of them works as the
# first command on a fresh clone (only Python 3.11 and make are needed).
#
# The figures are a real build: each `figures/<stem>.png` (with its .pdf, its .csv sidecar and the
# executed notebook in build/notebooks/) is a target of its own, rebuilt when its notebook, a
# library source or a shipped data file is newer.  `make figures` builds only what is stale,
# `make -j2 figures` runs two notebooks at once, `make figures/<stem>.png` rebuilds one.

PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.setup-stamp
DOCS_STAMP := $(VENV)/.docs-stamp
LAB_STAMP := $(VENV)/.lab-stamp
BUILD  := build
export MPLBACKEND := Agg
export PYTHONHASHSEED := 0

# Where the figures and the executed notebooks go; `make verify` points both at a temporary folder.
FIGDIR ?= figures
NBDIR  ?= $(BUILD)/notebooks

# Notebook stems come from the jupytext sources (a leading underscore marks a private helper file).
STEMS    := $(sort $(filter-out _%,$(basename $(notdir $(wildcard notebooks/*.py)))))
# What every figure depends on: the library and the shipped data (data/synthetic/ is `make data`'s
# git-ignored cache, which no notebook reads).
LIB_SRC  := $(shell find src/repro -name '*.py' -not -path '*/__pycache__/*')
DATA_SRC := $(shell find data -type f -not -path 'data/synthetic/*' 2>/dev/null)
# Slowest first, so that under -j2 the longest notebook does not start last: the durations that
# run_notebooks.py measured last time ($(NBDIR)/<stem>.seconds), else this guess for a fresh clone
# (the 20-seed sweep of paper 1's Fig. 10, then the longest closed-loop runs), then the rest.
SLOW_GUESS := fatigue_learning_fig10_pen_path arbitration_app08_fatigue_adaptation \
	arbitration_app02_fatigue_long arbitration_app07_force_feedback \
	arbitration_app01_manipulability_long arbitration_app03_high_manipulability_long
MEASURED := $(shell for f in $(NBDIR)/*.seconds; do [ -f "$$f" ] && printf '%s %s\n' "$$(cat "$$f")" \
	"$$(basename "$$f" .seconds)"; done 2>/dev/null | sort -rn | cut -d' ' -f2)
uniq = $(if $1,$(firstword $1) $(call uniq,$(filter-out $(firstword $1),$1)))
ORDERED := $(filter $(STEMS),$(call uniq,$(MEASURED) $(SLOW_GUESS) $(STEMS)))
FIG_PNGS := $(ORDERED:%=$(FIGDIR)/%.png)
FIG_CSVS := $(ORDERED:%=$(FIGDIR)/%.csv)
FIG_PDFS := $(ORDERED:%=$(FIGDIR)/%.pdf)
MANIFEST := figures/MANIFEST.sha256

.PHONY: setup data figures figure-files list verify manifest test lint bench sync lab test-browser book book-check docs-setup clean help sweeps

help:
	@echo "make figures             - set up, execute the notebooks whose inputs changed, write figures/ and its manifest"
	@echo "make -j2 figures         - the same, two notebooks at once"
	@echo "make figures/<stem>.png  - rebuild one figure (PNG, PDF, CSV sidecar) if it is stale"
	@echo "make verify              - rebuild every figure from scratch in a temporary folder, compare with figures/MANIFEST.sha256"
	@echo "make book                - render the executed notebooks of build/notebooks into build/book/ (no re-execution)"
	@echo "make book-check          - open every page of build/book in headless Chromium; screenshot to build/book/screenshot.png"
	@echo "make test                - set up, run unit/ground-truth tests and a quick papermill run of every notebook"
	@echo "make lint                - ruff: lint and format check (part of make test)"
	@echo "make bench               - set up, run benchmarks/ and print the table"
	@echo "make data                - write the cached synthetic datasets to data/synthetic/"
	@echo "make sweeps              - compute paper 1's weighting-sensitivity grid into data/sweeps/ (parallel, REPRO_JOBS)"
	@echo "make sync                - re-pair notebooks/*.py with their .ipynb (jupytext)"
	@echo "make list                - print the notebook stems"
	@echo "make lab                 - install the pinned JupyterLab (once) and open it on notebooks/ with the repro kernel"
	@echo "make test-browser        - run both explorer notebooks in that JupyterLab in headless Chromium, move their sliders"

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

list:
	@printf '%s\n' $(ORDERED)

# One notebook run writes the sidecar, the PDF, the executed notebook and the PNG (a pattern rule
# with several targets is one recipe in GNU make).  The PNG hangs on the sidecar rather than being
# a target of the same rule because it is committed and the sidecar is not: on a fresh clone
# `make figures/<stem>.png` must still run the notebook.  The setup stamp is order-only:
# re-creating .venv does not make every figure stale.
$(FIGDIR)/%.csv $(FIGDIR)/%.pdf $(NBDIR)/%.ipynb: notebooks/%.ipynb notebooks/%.py $(LIB_SRC) $(DATA_SRC) | $(STAMP)
	$(PY) tools/run_notebooks.py --output-dir $(FIGDIR) --build-dir $(NBDIR) $(RUN_ARGS) $*

# Notebooks that draw a cached result another notebook computes (build/cache, repro.runner.cached)
# start after it, so that under -j2 the two never compute it at the same time.  Order-only: the
# reader is not rebuilt when the producer is; `make figures/<reader>.png` on a fresh clone builds
# the producer first.  reader:producer pairs (the run they share):
# (a shorter closed-loop run is read as the start of a longer one of the same experiment:
# repro.experiments.arbitration.figure_run)
SHARED_RUNS := fatigue_learning_fig09_joints:fatigue_learning_fig08_wgmm \
	arbitration_fig09_fatigue_experiment:arbitration_app02_fatigue_long \
	arbitration_fig10_multi_metric_experiment:arbitration_app07_force_feedback \
	arbitration_fig01_task:arbitration_app07_force_feedback \
	arbitration_app03_high_manipulability_long:arbitration_app08_fatigue_adaptation \
	arbitration_fig11_high_manipulability:arbitration_app08_fatigue_adaptation \
	arbitration_fig08_manipulability_experiment:arbitration_app01_manipulability_long
$(foreach pair,$(SHARED_RUNS),$(eval $(FIGDIR)/$(firstword $(subst :, ,$(pair))).csv: | \
	$(FIGDIR)/$(lastword $(subst :, ,$(pair))).csv))

# Keep every file a rule made: `make figures/<stem>.png` builds the sidecar, PDF and executed
# notebook on the way, and make would otherwise delete them as intermediate files.
.PRECIOUS: $(FIGDIR)/%.csv $(FIGDIR)/%.pdf $(NBDIR)/%.ipynb

# A notebook's .ipynb is its jupytext pair, written by `make sync`, never by the build.
notebooks/%.ipynb:
	@echo "$@ is missing: run \`make sync\` to pair notebooks/$*.py"; exit 1

# save_figure writes the PNG just before the sidecar; the notebook run above made it.
# (a static pattern rule, so the sidecar is an explicit prerequisite: rebuilt when it is missing)
$(FIG_PNGS): $(FIGDIR)/%.png: $(FIGDIR)/%.csv
	@test -s $@ || { echo "$< was written but $@ was not"; exit 1; }
	@touch $@

figures: $(MANIFEST)

# The figure files alone, without the manifest (what `make verify` builds in its temporary folder).
figure-files: $(FIG_PNGS) $(FIG_CSVS) $(FIG_PDFS) $(FIGDIR)/claims.csv

# Every claims panel of the sidecars in one table (an explicit rule: it wins over the %.csv pattern).
$(FIGDIR)/claims.csv: $(FIG_CSVS) tools/collect_claims.py
	$(PY) tools/collect_claims.py $(FIGDIR)

# The manifest (SHA-256 of every sidecar and PNG, and the sidecars' numbers in
# figures/MANIFEST.numbers.json) is committed: the sidecars are not, and `make verify` needs it.
$(MANIFEST): $(FIG_PNGS) $(FIG_CSVS) $(FIG_PDFS) figures/claims.csv tools/manifest.py
	$(PY) tools/manifest.py write figures --stems $(STEMS)

manifest: $(STAMP)
	$(PY) tools/manifest.py write figures --stems $(STEMS)

# `make verify STEMS="a b"` checks only those figures.
VERIFY_STEMS := $(if $(filter command line,$(origin STEMS)),--stems $(STEMS))

# From scratch: a fresh figure folder, executed-notebook folder and experiment cache, so nothing
# already computed is reused.  `make -j2 verify` passes -j2 on to the rebuild.
verify: $(STAMP)
	@tmp=$$(mktemp -d "$${TMPDIR:-/tmp}/repro-verify.XXXXXX"); \
	echo "rebuilding every figure in $$tmp"; \
	REPRO_CACHE=$$tmp/cache $(MAKE) --no-print-directory FIGDIR=$$tmp/figures NBDIR=$$tmp/notebooks \
		figure-files && \
	$(PY) tools/manifest.py verify $$tmp/figures --reference figures $(VERIFY_STEMS); \
	status=$$?; rm -rf "$$tmp"; exit $$status

# Sphinx + myst-nb are pinned in environment.toml's `docs` group; installed once, on first `make book`.
$(DOCS_STAMP): $(STAMP) environment.toml
	$(PYTHON) tools/env.py requirements docs > $(VENV)/requirements-docs.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-docs.txt -c $(VENV)/constraints.txt
	touch $(DOCS_STAMP)

docs-setup: $(DOCS_STAMP)

# Renders what build/notebooks holds (run `make figures` first); never executes a notebook.
book: $(DOCS_STAMP)
	$(PY) docs/build.py --notebooks $(NBDIR) --sidecars $(FIGDIR) --out $(BUILD)/book

book-check: $(STAMP)
	$(PY) tools/book_check.py $(BUILD)/book

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

test: lint
	$(PY) -m pytest

bench: $(STAMP)
	$(PY) benchmarks/run.py

sweeps: $(STAMP)
	$(PY) tools/sweeps.py

# JupyterLab is pinned in environment.toml's `interactive` group; installed once, on first `make lab`.
$(LAB_STAMP): $(STAMP) environment.toml
	$(PYTHON) tools/env.py requirements interactive > $(VENV)/requirements-interactive.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-interactive.txt -c $(VENV)/constraints.txt
	touch $(LAB_STAMP)

LAB_ARGS ?=
lab: $(LAB_STAMP)
	$(VENV)/bin/jupyter lab --notebook-dir=notebooks --config=tools/jupyter_server_config.py $(LAB_ARGS)

# Both explorers in a real JupyterLab, through headless Chromium (skipped, with the reason, without it).
test-browser: $(LAB_STAMP)
	$(PY) -m pytest -m browser -rs tests/test_explore_jupyterlab.py

sync: $(STAMP)
	$(VENV)/bin/jupytext --sync notebooks/*.py

clean:
	rm -rf $(BUILD) .pytest_cache
