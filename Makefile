# contact_estimator: one-command set-up, tests, demo, benchmarks.
#
#   make demo    create/update .venv, then run the end-to-end demo
#   make test    create/update .venv, then run the whole test suite
#
# .venv is created with $(PYTHON) (Python 3.11) and updated only when requirements/*.txt change
# (stamp file .venv/.stamp-requirements); the package itself is installed in editable mode so
# that `contact-estimator` and the node console scripts live in .venv/bin.
#
# DDS isolation: every process started from here talks DDS on loopback only
# (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, ROS_LOCALHOST_ONLY unset) and in a domain reserved
# through domain_coordinator (the test suite's session fixture, or `contact-estimator demo` /
# `bench` themselves), never in a ROS_DOMAIN_ID inherited from the caller's shell.

PYTHON ?= python3.11
VENV := .venv
VPY := $(VENV)/bin/python
PIP := $(VPY) -m pip
CLI := $(VENV)/bin/contact-estimator
REQS := requirements/runtime.txt requirements/test.txt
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

.PHONY: help venv test demo bench study clean distclean

help:
	@echo 'make demo       set up .venv if needed, then run the end-to-end demo'
	@echo 'make test       set up .venv if needed, then run the whole test suite (TESTS=, PYTEST_ARGS=)'
	@echo 'make venv       create/update .venv only (idempotent)'
	@echo 'make bench      run all benchmarks (BENCH_ARGS=--quick for a smoke run)'
	@echo 'make study      run the comparison study (STUDY_ARGS=... passed through)'
	@echo 'make clean      remove build/install/log folders and caches (keeps .venv and reports/)'
	@echo 'make distclean  clean, and remove .venv, reports/ and out/ too'

venv: $(STAMP_PKG)

$(VPY):
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "$(PYTHON) not found: Python 3.11 is required" >&2; exit 1; }
	$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "Python 3.11 required, got " + sys.version'
	$(PYTHON) -m venv $(VENV)

$(STAMP_REQS): $(REQS) | $(VPY)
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

study: venv
	$(CLI) study $(STUDY_ARGS)

clean:
	rm -rf build install log .pytest_cache *.egg-info
	find . -path ./$(VENV) -prune -o -type d -name __pycache__ -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV) reports out
