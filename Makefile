# The course kit's commands.  Every target first makes sure .venv/ exists and
# matches environment.txt (it is rebuilt when environment.txt or
# pyproject.toml is newer than the last install).
#
#   make demo      the main job: build the student release, grade the sample submissions
#                  (grading/samples/ -> grading/results/, both git-ignored)
#   make test      the whole test suite
#   make lab       JupyterLab on notebooks/
#   make bench     the benchmarks (ratios against baselines measured in the same run)
#   make release   regenerate notebooks/ from solutions/ with nbgrader

PYTHON ?= python3
VENV := .venv
BIN := $(abspath $(VENV))/bin
STAMP := $(VENV)/.installed

# nbgrader runs `alembic` as a subprocess: the venv's bin/ must be on PATH.
export PATH := $(BIN):$(PATH)
# No bytecode files in the source tree.  (No MPLBACKEND here: it would
# override the notebooks' inline backend and their figures would vanish.)
export PYTHONDONTWRITEBYTECODE := 1

.PHONY: demo test lab bench release setup clean

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "Python 3.11+ is needed, found " + sys.version)'
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r environment.txt
	@touch $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m autograder release
	$(BIN)/python -m autograder samples grading/samples
	$(BIN)/python -m autograder grade grading/samples --out grading/results --force

test: $(STAMP)
	$(BIN)/python -m pytest

# JupyterLab 4 with nbgrader's extensions (Validate for students, Formgrader and the
# Nbgrader menu for instructors); run from here so formgrader finds nbgrader_config.py.
lab: $(STAMP)
	$(BIN)/jupyter lab --ServerApp.root_dir=notebooks $(if $(filter 0,$(shell id -u)),--allow-root)

bench: $(STAMP)
	$(BIN)/python bench/run.py

release: $(STAMP)
	$(BIN)/python -m autograder release

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
