# Makefile for robusthunt (GNU make).
#
#   make venv    build .venv from environment.lock (hash-checked), install robusthunt editable
#   make test    the fast tier of the tests, on two xdist workers (installs TeX Live first when it can:
#                see `tex`); the paper-size and whole-chain checks (marker `slow`) are left out
#   make test-all   every test, the `slow` tier included (what CI runs besides `make test`)
#   make paper   run the notebooks, build paper/main.pdf (main job); QUICK=1: small search,
#                into build/paper-quick/ (NB_ARGS: build/paper-args/), never over the committed files
#   make notebooks  derive notebooks/*.ipynb from the jupytext sources notebooks/*.py
#   make tex     make sure latexmk + TeX Live are there (apt-get install when root on Debian)
#   make browser make sure Debian's chromium is there, for the docs' browser test (apt-get as for tex)
#   make run-notebook NB=03_matching_rules OUT=myrun NB_ARGS='-p zeta_low_max -0.30'   one notebook
#   make search  the paper-size design search alone (progress bar; resumes after Ctrl-C;
#                RECOMPUTE=1: recompute it when its shipped file is corrupt)
#   make bench   run the design-of-experiments benchmark
#   make outputs list every figure, table and macro file of the paper (robusthunt/paper/outputs.py)
#   make lint    ruff (rules in pyproject.toml) over robusthunt/, tests/, benchmarks/, notebooks/*.py
#   make docs    the documentation site (Sphinx + myst-nb, pydata theme) into docs/_build/html, warnings are errors
#   make reproduce  rerun the paper-size search and compare it with data/shipped/ (about an hour)
#   make lock    regenerate environment.lock from pyproject.toml, all extras (needs `uv`)
#   make clean   remove the venv and build/test byproducts

PYTHON ?= python3
VENV   := .venv

# Lock command: resolves pyproject.toml (core dependencies and every extra: paper, dask,
# docs, test, beyond, build = setuptools/wheel) for CPython 3.11 on x86_64 Linux and records
# sha256 hashes of every distribution. uv is a dev tool outside the venv (`pip install uv`).
UV        ?= uv
LOCK_CMD   = $(UV) pip compile pyproject.toml --all-extras --generate-hashes \
             --python-version 3.11 --python-platform x86_64-unknown-linux-gnu \
             -o environment.lock

.PHONY: venv test test-all lint docs reproduce bench paper notebooks run-notebook tex browser lock clean paper-clean search outputs FORCE

venv: $(VENV)/.installed

# (Re)create the venv from scratch whenever it is missing or older than the
# lock / pyproject.toml. --no-deps + --require-hashes: exactly the locked set. --no-compile: no
# byte-compiling of every installed module up front (Python compiles what is imported, once).
$(VENV)/.installed: environment.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { \
	  echo "error: PYTHON=$(PYTHON) not found; robusthunt needs Python 3.11." >&2; exit 1; }
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info[:2] == (3, 11) else 1)' || { \
	  echo "error: robusthunt needs Python 3.11, but PYTHON=$(PYTHON) is $$($(PYTHON) -V 2>&1)." >&2; \
	  echo "       Run e.g. 'make PYTHON=python3.11 venv'." >&2; \
	  exit 1; }
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --require-hashes --no-deps --no-compile -r environment.lock
	$(VENV)/bin/python -m pip install --no-deps --no-build-isolation -e .
	touch $@

# pytest-xdist: TEST_WORKERS processes (make test TEST_WORKERS=4 on a bigger machine; 0: none);
# --dist loadscope keeps each module on one worker, so a module's fixtures are built once.
# In a worker every test starts with one numba thread (tests/conftest.py).  The numba kernels
# are cached on disk (cache=True, in robusthunt/model/__pycache__): only the first run of a
# fresh clone compiles them.
# PYTEST_ARGS: more pytest options, e.g. make test PYTEST_ARGS='--durations=40' or PYTEST_ARGS='-k notebooks'.
TEST_WORKERS ?= 2
PYTEST = $(VENV)/bin/python -m pytest $(if $(filter-out 0,$(TEST_WORKERS)),-n $(TEST_WORKERS) --dist loadscope)
test: TEX_REQUIRED = 0
test: $(VENV)/.installed lint tex browser
	$(PYTEST) -m "not slow" $(PYTEST_ARGS)

# Every test, the slow tier too: the six notebooks end to end and the PDF, the README example
# at paper size, the paper-size population check, the small identification end to end, the
# documentation site and its browser test.
test-all: TEX_REQUIRED = 0
test-all: $(VENV)/.installed lint tex browser
	$(PYTEST) $(PYTEST_ARGS)

# ruff: rules and paths in [tool.ruff] of pyproject.toml (the jupytext percent sources
# notebooks/*.py included).  `make lint RUFF_ARGS=--fix` applies the safe fixes.
RUFF_ARGS ?=
lint: $(VENV)/.installed
	$(VENV)/bin/ruff check $(RUFF_ARGS) robusthunt tests benchmarks notebooks

# The documentation site: docs/*.md + API reference from the docstrings + the committed
# executed notebooks docs/notebooks/*.ipynb (shown as they are, never re-executed).
# -W --keep-going: every warning fails the build, all of them are reported.
DOCS_OUT := docs/_build/html
docs: $(VENV)/.installed
	$(VENV)/bin/sphinx-build -b html -W --keep-going -q docs $(DOCS_OUT)
	@echo "docs: open $(DOCS_OUT)/index.html"

# Recompute the shipped paper-size search (data/shipped/, see robusthunt/artefacts/shipped.py) and
# compare it bit for bit: prints "identical" or the differences (exit 1).  Resumable:
# an interrupted `make reproduce` continues where it stopped.
reproduce: $(VENV)/.installed
	$(VENV)/bin/python -m robusthunt.cli.shipped reproduce $(if $(REPRODUCE_OUT),--out $(REPRODUCE_OUT)) $(if $(MODEL),--model $(MODEL))

bench: $(VENV)/.installed
	$(VENV)/bin/python benchmarks/bench_doe.py
	$(VENV)/bin/python benchmarks/bench_eigen.py

# The GPU variant of the eigen-solver (robusthunt/search/eigen_cuda.py) timed against the CPU
# solvers; says so and stops cleanly where no GPU (or numba.cuda) is present.
.PHONY: bench-gpu
bench-gpu: $(VENV)/.installed
	$(VENV)/bin/python benchmarks/bench_gpu.py

# ---------------------------------------------------------------------------- the paper
# notebooks/NN_*.py (jupytext sources) -> notebooks/NN_*.ipynb (derived, git-ignored)
# -> executed by papermill into docs/notebooks/NN_*.ipynb (+ .html), which write
# paper/figures, paper/tables and paper/generated/numbers.tex -> latexmk -> paper/main.pdf.
# A notebook re-runs only when its source, the package, data/*, the run configuration
# (QUICK, NB_ARGS) or an upstream notebook changed.  The design search is cached in
# data/results/ by its configuration (robusthunt.paper.cache.cached_search).
#
#   make paper                 the paper-size run (50,000 designs; minutes with a cached search)
#   make paper QUICK=1         a small search (quick_n_sets designs) and notebook 05's quick mode
#   make paper NB_ARGS='-p seed 7'   extra papermill parameters for every notebook
#
# Where a run writes.  Only the paper-size run (QUICK and NB_ARGS both empty) writes the
# committed artefacts: docs/notebooks/NN_*.ipynb and paper/main.pdf (+ the ignored
# paper/figures, tables, generated).  A QUICK=1 run writes everything (figures/, tables/,
# generated/, notebooks/, a copy of main.tex and its main.pdf) into build/paper-quick/, a run
# with NB_ARGS into build/paper-args/ (both git-ignored), so that neither can overwrite the
# paper-size results (tests/test_rendered.py checks the dry run `make -n paper QUICK=1`).
#
# Renders are reproducible: the notebooks get a relative output_dir, `rendered stamp`
# removes timestamps, absolute paths and random cell ids (robusthunt/artefacts/rendered.py), and
# latexmk runs with a fixed SOURCE_DATE_EPOCH; main.tex's preamble drops the PDF's dates and
# trailer /ID (\pdfinfoomitdate, \pdftrailerid{}, \pdfsuppressptexinfo), so a rerun on the same
# results gives the same bytes and a fresh clone's `make paper` leaves `git status` clean.
QUICK    ?=
NB_ARGS  ?=
NB_NAMES := 00_identification 01_vehicle_model 02_design_process 03_matching_rules 04_stability_analysis 05_beyond_the_paper
ALT_RUN  := $(if $(strip $(QUICK)$(NB_ARGS)),1)
ALT_DIR  := build/paper-$(if $(strip $(NB_ARGS)),args,quick)
RENDERED := $(if $(ALT_RUN),$(ALT_DIR)/notebooks,docs/notebooks)
PAPER_DIR := $(if $(ALT_RUN),$(ALT_DIR),paper)
NB_SRC   := $(addprefix notebooks/,$(addsuffix .ipynb,$(NB_NAMES)))
NB_RUN   := $(addprefix $(RENDERED)/,$(addsuffix .ipynb,$(NB_NAMES)))
NB_HTML  := $(NB_RUN:.ipynb=.html)
# every module of the package (robusthunt/*.py, robusthunt/paper/*.py, robusthunt/paper/rules/*.py,
# robusthunt/cli/*.py), the figure style and data/: a change re-runs the notebooks
PKG_SRC  := $(wildcard robusthunt/*.py robusthunt/*/*.py robusthunt/*/*/*.py) robusthunt/paper/robusthunt.mplstyle
# the inputs: the package data (each model's files, what the paper prints) and the workflow's
# inputs at the top of data/; not data/generated/ (caches the notebooks write, keyed by their
# inputs) nor data/shipped/ (keyed results)
DATA_SRC := $(wildcard robusthunt/data/models/*/*.toml robusthunt/data/paper/*.csv robusthunt/data/paper/*.toml \
                       data/*.csv data/*.toml)
RUN_CONFIG := $(if $(ALT_RUN),$(ALT_DIR)/run-config.txt,build/paper-config.txt)
# output_dir relative to the repository root (papermill's --cwd): no absolute path is recorded
NB_PARAMS = -p output_dir $(PAPER_DIR) $(if $(QUICK),-p quick True) $(NB_EXTRA) $(NB_ARGS)

# The PDF's dates: main.tex omits them (\pdfinfoomitdate=1); a fixed SOURCE_DATE_EPOCH (with
# FORCE_SOURCE_DATE=1, also for \today) keeps anything date-dependent the same on every build.
SOURCE_DATE_EPOCH ?= 1700000000
LATEX_ENV = SOURCE_DATE_EPOCH=$(SOURCE_DATE_EPOCH) FORCE_SOURCE_DATE=1 \
            $(if $(ALT_RUN),TEXINPUTS=.:$(CURDIR)/paper: BIBINPUTS=.:$(CURDIR)/paper:)

# Minimal TeX Live (Debian/Ubuntu package names) that builds paper/main.tex.
TEX_PACKAGES := latexmk texlive-latex-recommended texlive-fonts-recommended
TEX_REQUIRED ?= 1

paper: $(VENV)/.installed tex $(PAPER_DIR)/main.pdf $(NB_HTML)
	@echo "paper: wrote $(PAPER_DIR)/main.pdf; figures, tables, macros in $(PAPER_DIR)/{figures,tables,generated}/; rendered notebooks in $(RENDERED)/"
	@$(if $(ALT_RUN),echo "paper: a QUICK=1 / NB_ARGS run: the committed renderings and PDF were not touched")
	@$(if $(ALT_RUN),,$(VENV)/bin/python -m robusthunt.cli.readme >/dev/null && echo "paper: README.md's scorecard and times regenerated")

notebooks: $(NB_SRC)

notebooks/%.ipynb: notebooks/%.py $(VENV)/.installed
	$(VENV)/bin/jupytext --quiet --to ipynb --output $@ $<

# The run configuration as a file that changes only when the configuration does.
$(RUN_CONFIG): FORCE
	@mkdir -p $(dir $@)
	@printf 'QUICK=%s\nNB_ARGS=%s\n' '$(QUICK)' '$(NB_ARGS)' > $@.new
	@if cmp -s $@.new $@; then rm -f $@.new; else mv $@.new $@; fi

FORCE:

# Execute one notebook, then stamp it (robusthunt.artefacts.rendered): metadata.robusthunt records the
# sha256 of notebooks/<name>.py, the configuration key of the search it used and `quick`, so
# tests/test_rendered.py can tell whether a committed rendering is current.  Only the
# paper-size run (QUICK and NB_ARGS both empty) is stamped with the paper-size key; a QUICK=1
# or NB_ARGS run is stamped with key "none" (its search is not the paper's, and NB_ARGS may
# change anything), and quick as papermill ran it (true for QUICK=1), so committing such a
# rendering fails the currency test instead of passing for the paper's.
# On failure nothing is left that looks up to date.
STAMP_KEY = $(if $(QUICK)$(NB_ARGS),none,paper)
$(RENDERED)/%.ipynb: notebooks/%.ipynb $(PKG_SRC) $(DATA_SRC) $(RUN_CONFIG)
	@mkdir -p $(RENDERED)
	$(VENV)/bin/papermill --cwd $(CURDIR) $< $(RENDERED)/.$*.running.ipynb $(NB_PARAMS)
	$(VENV)/bin/python -m robusthunt.cli.rendered stamp $(RENDERED)/.$*.running.ipynb notebooks/$*.py $(STAMP_KEY) --output $@
	@mv $(RENDERED)/.$*.running.ipynb $@

# The paper-size design search runs first, from the terminal, so that its progress bar is
# visible (in the notebook it is switched off) and an interrupted run resumes on the next
# `make paper`; it writes the search cache's own file, data/results/doe-<key>.parquet, where
# notebooks 02-04 find it before any shipped file.  Its size and seed are the doe command's
# defaults, defined once in robusthunt/data/paper/search.toml (nothing is passed here).
# Skipped for QUICK=1 and when NB_ARGS changes the notebooks' parameters.
# When the shipped results (data/shipped/, robusthunt.artefacts.shipped) are those of the current
# configuration, nothing is computed: the notebooks read them.  `shipped current` exits 1
# when nothing is shipped for the configuration (then the search runs) and 2 when the
# shipped file is corrupt (sha256 mismatch): `make paper` stops with the restore command,
# unless RECOMPUTE=1 asks for the search to be computed instead.
RECOMPUTE ?=
search: $(VENV)/.installed
	@rc=0; $(VENV)/bin/python -m robusthunt.cli.shipped current || rc=$$?; \
	if [ $$rc = 0 ]; then exit 0; fi; \
	if [ $$rc != 1 ] && [ -z "$(RECOMPUTE)" ]; then exit $$rc; fi; \
	key=$$($(VENV)/bin/python -m robusthunt.cli.shipped key) || exit 2; \
	$(VENV)/bin/python -m robusthunt doe --out data/results/doe-$$key.parquet --resume
$(RENDERED)/02_design_process.ipynb: | $(if $(QUICK)$(NB_ARGS),,search)

# Upstream results: 03 uses the design search run (and cached) by 02.
$(RENDERED)/03_matching_rules.ipynb: $(RENDERED)/02_design_process.ipynb
# 05 (beyond the paper: Sobol' indices, NSGA-II vs DOE) needs no upstream result; it runs
# after 04 (also with make -j: the machine is busy enough).  QUICK=1 gives it its quick mode
# (small samples and budgets, about a minute); the full run is much longer (README).
$(RENDERED)/05_beyond_the_paper.ipynb: | $(RENDERED)/04_stability_analysis.ipynb
# No progress bar in the executed notebooks of the search (it would fill them).
$(RENDERED)/02_design_process.ipynb $(RENDERED)/03_matching_rules.ipynb: NB_EXTRA = -p progress False

$(RENDERED)/%.html: $(RENDERED)/%.ipynb
	$(VENV)/bin/jupyter nbconvert --to html --log-level WARN --output-dir $(RENDERED) $<

# Every figure, table and macro file the paper needs (robusthunt/paper/outputs.py, the one
# registry the notebooks and tests read too) must be there before LaTeX runs.
# A QUICK=1 / NB_ARGS run builds a copy of paper/main.tex in its own folder (other inputs of
# paper/, e.g. a bibliography, are found through TEXINPUTS/BIBINPUTS).
$(PAPER_DIR)/main.pdf: paper/main.tex $(NB_RUN) | tex
	$(VENV)/bin/python -m robusthunt.cli.outputs --check $(PAPER_DIR)
	$(if $(ALT_RUN),cp paper/main.tex $(PAPER_DIR)/main.tex)
	cd $(PAPER_DIR) && $(LATEX_ENV) latexmk -pdf -interaction=nonstopmode -halt-on-error -file-line-error main.tex

# latexmk + TeX Live: nothing to do if latexmk is there; apt-get install when root on
# Debian/Ubuntu; otherwise say what to install and stop (make paper) or warn (make test,
# whose end-to-end test then skips the PDF step visibly).
tex:
	@if command -v latexmk >/dev/null 2>&1; then exit 0; fi; \
	if [ "$$(id -u)" = 0 ] && [ -f /etc/debian_version ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "latexmk not found: installing TeX Live with apt-get: $(TEX_PACKAGES)"; \
	  if apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $(TEX_PACKAGES); then exit 0; fi; \
	  echo "error: apt-get could not install $(TEX_PACKAGES)." >&2; \
	else \
	  echo "error: latexmk not found. The paper needs TeX Live; on Debian/Ubuntu run (as root):" >&2; \
	  echo "         apt-get install --no-install-recommends $(TEX_PACKAGES)" >&2; \
	  echo "       elsewhere install latexmk and a TeX Live with the LaTeX 'recommended' packages and fonts." >&2; \
	fi; \
	if [ "$(TEX_REQUIRED)" = 1 ]; then exit 1; fi; \
	echo "warning: continuing without TeX; the PDF step of the end-to-end test will be skipped." >&2

# Chromium for tests/test_docs_browser.py (playwright drives it; playwright downloads no browser
# here): nothing to do if `chromium` is there; apt-get install when root on Debian/Ubuntu (an
# install that fails there is an error, as CI runs as root); otherwise say what to install and
# continue: the browser test then skips with that message.
BROWSER_PACKAGES := chromium
browser:
	@if command -v chromium >/dev/null 2>&1; then exit 0; fi; \
	if [ "$$(id -u)" = 0 ] && [ -f /etc/debian_version ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "chromium not found: installing it with apt-get: $(BROWSER_PACKAGES)"; \
	  if apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $(BROWSER_PACKAGES); then exit 0; fi; \
	  echo "error: apt-get could not install $(BROWSER_PACKAGES)." >&2; exit 1; \
	fi; \
	echo "warning: chromium not found and not root on Debian/Ubuntu: install Chromium (Debian: apt-get install chromium)" >&2; \
	echo "         or set ROBUSTHUNT_CHROMIUM=/path/to/chromium; tests/test_docs_browser.py will skip." >&2

# One notebook, into a folder of your choice (nothing under paper/ is touched):
#   make run-notebook NB=03_matching_rules OUT=myrun NB_ARGS='-p quick True -p zeta_low_max -0.30'
# First robusthunt.cli.rerun checks NB_ARGS (-p/-r parameters) against the notebook's parameters
# (a bad one: one line, exit 2), prints what the design search will do and how long it should
# take, refuses a new paper-size search without -p allow_new_search True, runs an allowed new
# search here with its progress bar, and gives a new OUT folder a .gitignore of '*' (git status
# stays clean); then papermill runs the notebook.
run-notebook:
	@if [ -z "$(NB)" ] || [ -z "$(OUT)" ]; then \
	  echo "usage: make run-notebook NB=<one of: $(NB_NAMES)> OUT=<folder> [NB_ARGS='-p name value ...']" >&2; exit 2; fi
	@$(VENV)/bin/python -m robusthunt.cli.rerun $(NB) --out $(OUT) $(NB_ARGS)
	@$(MAKE) --no-print-directory notebooks/$(NB).ipynb
	$(VENV)/bin/papermill --cwd $(CURDIR) notebooks/$(NB).ipynb $(OUT)/$(NB).ipynb -p output_dir $(abspath $(OUT)) $(NB_ARGS)

# The paper's outputs, one path a line (relative to paper/), from the registry.
outputs: $(VENV)/.installed
	@$(VENV)/bin/python -m robusthunt.cli.outputs

# Remove the paper's generated outputs (not the cached design searches in data/results/).
paper-clean:
	rm -rf $(PAPER_DIR)/figures $(PAPER_DIR)/tables $(PAPER_DIR)/generated $(RENDERED) $(RUN_CONFIG) $(NB_SRC) \
	  build/paper-quick build/paper-args
	cd $(PAPER_DIR) && rm -f main.pdf *.aux *.log *.out *.toc *.fls *.fdb_latexmk *.synctex.gz

# Regenerate the lock after editing the dependencies in pyproject.toml (needs uv:
# `pip install uv`, outside the venv).  Commit pyproject.toml and environment.lock together.
lock:
	$(LOCK_CMD)

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .ruff_cache docs/_build docs/api docs/_generated
	find . -name __pycache__ -type d -not -path './.git/*' -prune -exec rm -rf {} +
