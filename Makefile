# contact_estimator: one-command set-up, tests, demo, benchmarks.
#
#   make demo    create/update .venv, then run the end-to-end demo
#   make test    create/update .venv, then run the whole test suite
#
# .venv is created with $(PYTHON): Python 3.11 or 3.12, by default the first of python3,
# python3.12, python3.11 on the PATH that is one of them (override: make test PYTHON=python3.12).
# It is updated only when requirements/*.txt change (stamp files .venv/.stamp-*): first torch
# alone, the CPU build, from $(TORCH_INDEX) with --no-deps (so that no other package is looked up
# there and torch never comes from PyPI, whose Linux wheel is the CUDA build with GBs of nvidia-*
# libraries); then requirements/test.txt from PyPI (torch is then already satisfied; its few
# dependencies come from PyPI). The package itself is installed in editable mode so that
# `contact-estimator` and the executables live in .venv/bin.
#
# DDS isolation: every process started from here talks DDS on loopback only
# (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, ROS_LOCALHOST_ONLY unset) and in a domain reserved
# through domain_coordinator (the test suite's session fixture, or `contact-estimator demo` /
# `bench` themselves), never in a ROS_DOMAIN_ID inherited from the caller's shell.

SUPPORTED_PYTHONS := 3.11 3.12
ifeq ($(origin PYTHON),undefined)
PYTHON := $(firstword $(foreach p,python3 python3.12 python3.11,$(shell $(p) -c 'import sys; print("$(p)" if "%d.%d" % sys.version_info[:2] in "$(SUPPORTED_PYTHONS)".split() else "")' 2>/dev/null)))
endif
VENV := .venv
VPY := $(VENV)/bin/python
PIP := $(VPY) -m pip
CLI := $(VENV)/bin/contact-estimator
REQS := $(wildcard requirements/*.txt)
# torch: the pinned line of requirements/python.txt, installed first and alone (see above).
TORCH_REQ = $(shell sed -n 's/^\(torch==[^ #]*\).*/\1/p' requirements/python.txt)
TORCH_INDEX ?= https://download.pytorch.org/whl/cpu
STAMP_TORCH := $(VENV)/.stamp-torch
STAMP_REQS := $(VENV)/.stamp-requirements
STAMP_PKG := $(VENV)/.stamp-package
TESTS ?= test
PYTEST_ARGS ?= -q
STUDY_ARGS ?=
BENCH_ARGS ?=
DEMO_ARGS ?=

export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST
unexport ROS_LOCALHOST_ONLY
unexport ROS_DOMAIN_ID
unexport ROS_STATIC_PEERS
export PYTHONUNBUFFERED := 1

.PHONY: help venv test demo bench study rosdep-check clean distclean

help:
	@echo 'make demo          set up .venv if needed, then run the end-to-end demo'
	@echo 'make test          set up .venv if needed, then run the whole test suite (TESTS=, PYTEST_ARGS=)'
	@echo 'make venv          create/update .venv only (idempotent; PYTHON=python3.11|python3.12, TORCH_INDEX=)'
	@echo 'make rosdep-check  resolve every package.xml key with rosdep (jazzy, ubuntu:noble), offline'
	@echo 'make bench         run all benchmarks (BENCH_ARGS=--quick for a smoke run)'
	@echo 'make study         run the comparison study on an embedded Ray instance (STUDY_ARGS=...'
	@echo '                   passed through, e.g. --quick, --workers N, --address auto: a Ray cluster)'
	@echo 'make clean         remove build/install/log folders and caches (keeps .venv and reports/)'
	@echo 'make distclean     clean, and remove .venv, reports/ and out/ too'

venv: $(STAMP_PKG)

$(VPY):
	@test -n '$(PYTHON)' || { echo 'No Python 3.11 or 3.12 found (tried python3, python3.12, python3.11): install one, or pass PYTHON=/path/to/python3.12' >&2; exit 1; }
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "$(PYTHON) not found" >&2; exit 1; }
	@$(PYTHON) -c 'import sys; v = "%d.%d" % sys.version_info[:2]; sys.exit(0 if v in "$(SUPPORTED_PYTHONS)".split() else "Python 3.11 or 3.12 required, $(PYTHON) is " + v)'
	$(PYTHON) -m venv $(VENV) || { rm -rf $(VENV); echo "'$(PYTHON) -m venv' failed: on Debian/Ubuntu install python3-venv (python3.12-venv for python3.12)" >&2; exit 1; }

$(STAMP_TORCH): requirements/python.txt | $(VPY)
	@test -n '$(TORCH_REQ)' || { echo 'requirements/python.txt has no torch==VERSION line' >&2; exit 1; }
	$(PIP) install --retries 2 --no-deps --index-url $(TORCH_INDEX) '$(TORCH_REQ)'
	@$(VPY) -c 'import importlib.metadata as m; print("torch", m.version("torch"), "from $(TORCH_INDEX)")'
	@touch $@

$(STAMP_REQS): $(REQS) $(STAMP_TORCH)
	$(PIP) install -r requirements/test.txt
	@touch $@

# Editable install without dependencies (they come from requirements/) and without build
# isolation (uses the pinned setuptools<80 of the venv): console scripts go to .venv/bin.
$(STAMP_PKG): $(STAMP_REQS) setup.py setup.cfg package.xml
	$(PIP) install --no-deps --no-build-isolation -e .
	@$(CLI) --version
	@touch $@

test: venv
	$(VPY) -m pytest $(TESTS) $(PYTEST_ARGS)

demo: venv
	$(CLI) demo $(DEMO_ARGS)

bench: venv
	$(CLI) bench $(BENCH_ARGS)

# The study starts its own Ray instance on 127.0.0.1 (or joins STUDY_ARGS='--address auto|HOST:PORT').
study: venv
	$(CLI) study $(STUDY_ARGS)

rosdep-check: venv
	$(VPY) tools/rosdep_check.py

clean:
	rm -rf build install log .pytest_cache *.egg-info
	find . -path ./$(VENV) -prune -o -type d -name __pycache__ -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV) reports out
