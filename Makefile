# Makefile for robusthunt (GNU make).
#
#   make venv    build .venv from environment.lock (hash-checked), install robusthunt editable
#   make test    run the test suite
#   make paper   build the paper (main job) -- placeholder for now
#   make bench   run the design-of-experiments benchmark
#   make lock    regenerate environment.lock from requirements.in (needs `uv`)
#   make clean   remove the venv and build/test byproducts

PYTHON ?= python3
VENV   := .venv

# Lock command: resolves requirements.in for CPython 3.11 on x86_64 Linux and
# records sha256 hashes of every distribution (setuptools/wheel included).
UV        ?= uv
LOCK_CMD   = $(UV) pip compile requirements.in --generate-hashes \
             --python-version 3.11 --python-platform x86_64-unknown-linux-gnu \
             -o environment.lock

.PHONY: venv test bench paper lock clean

venv: $(VENV)/.installed

# (Re)create the venv from scratch whenever it is missing or older than the
# lock / pyproject.toml. --no-deps + --require-hashes: exactly the locked set.
$(VENV)/.installed: environment.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { \
	  echo "error: PYTHON=$(PYTHON) not found; robusthunt needs Python 3.11." >&2; exit 1; }
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info[:2] == (3, 11) else 1)' || { \
	  echo "error: robusthunt needs Python 3.11, but PYTHON=$(PYTHON) is $$($(PYTHON) -V 2>&1)." >&2; \
	  echo "       Run e.g. 'make PYTHON=python3.11 venv'." >&2; \
	  exit 1; }
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --require-hashes --no-deps -r environment.lock
	$(VENV)/bin/python -m pip install --no-deps --no-build-isolation -e .
	touch $@

test: $(VENV)/.installed
	$(VENV)/bin/python -m pytest

bench: $(VENV)/.installed
	$(VENV)/bin/python benchmarks/bench_doe.py

# PLACEHOLDER -- to be replaced by the notebook pipeline (issue #4).
# Fails loudly so that nobody mistakes it for a successful paper build.
paper:
	@echo "make paper: notebooks not yet implemented (issue #4)" >&2
	@exit 1

# Regenerate the lock after editing requirements.in (needs uv: `pip install uv`).
# Commit requirements.in and environment.lock together.
lock:
	$(LOCK_CMD)

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache
	find . -name __pycache__ -type d -not -path './.git/*' -prune -exec rm -rf {} +
