# The course kit's commands.  Every target first makes sure .venv/ exists and
# matches environment.txt (it is rebuilt when environment.txt or
# pyproject.toml is newer than the last install).
#
#   make demo      the main job: build the student release, grade the sample submissions of every
#                  assignment (grading/samples/<assignment>/ -> grading/results/<assignment>/, git-ignored)
#   make test      the whole test suite
#   make lab       JupyterLab on the students' workspace work/ (git-ignored; missing notebooks
#                  copied in from notebooks/, nothing ever written over)
#   make workspace the same copying, and which notebooks have a newer release;
#                  TAKE="02_matrix_logarithm ..." takes it (your copy goes to work/kept/)
#   make instructor-lab   JupyterLab on the whole course (solutions/, formgrader's links)
#   make bench     the benchmarks (ratios against baselines measured in the same run)
#   make release   regenerate notebooks/ from solutions/ with nbgrader (never writes over work/)
#
# Both labs take JupyterLab's own options in ARGS: make lab ARGS="--port 8899 --no-browser".
# WORK=DIR puts the workspace elsewhere.

PYTHON ?= python3
VENV := .venv
BIN := $(abspath $(VENV))/bin
STAMP := $(VENV)/.installed

# nbgrader runs `alembic` as a subprocess: the venv's bin/ must be on PATH.
export PATH := $(BIN):$(PATH)
# No bytecode files in the source tree.  (No MPLBACKEND here: it would
# override the notebooks' inline backend and their figures would vanish.)
export PYTHONDONTWRITEBYTECODE := 1

# The course's assignments, as autograder/course.py lists them (tests/test_samples.py checks they agree).
ASSIGNMENTS := matrix_logarithm velocities_and_screws

# The students' workspace, and JupyterLab's extra options (both labs).
WORK ?= work
ARGS ?=
ALLOW_ROOT := $(if $(filter 0,$(shell id -u)),--allow-root)

.PHONY: demo test lab workspace instructor-lab bench release setup clean

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "Python 3.11+ is needed, found " + sys.version)'
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r environment.txt
	@touch $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m autograder release
	@for assignment in $(ASSIGNMENTS); do \
		echo "== $$assignment"; \
		$(BIN)/python -m autograder samples grading/samples/$$assignment --assignment $$assignment || exit 1; \
		$(BIN)/python -m autograder grade grading/samples/$$assignment --out grading/results/$$assignment \
			--assignment $$assignment --force || exit 1; \
	done

test: $(STAMP)
	$(BIN)/python -m pytest

# JupyterLab 4 with nbgrader's extensions (Validate for students, Formgrader and the
# Nbgrader menu for instructors); run from here so nbgrader finds nbgrader_config.py.
# Students: the lab's root is the workspace, so it cannot save into notebooks/.
lab: $(STAMP)
	@$(BIN)/python -m autograder workspace $(WORK)
	$(BIN)/jupyter lab --ServerApp.root_dir=$(WORK) $(ALLOW_ROOT) $(ARGS)

workspace: $(STAMP)
	@$(BIN)/python -m autograder workspace $(WORK) $(if $(TAKE),--take $(TAKE))

# Instructors and maintainers: the root is the course, where formgrader's links point
# (/solutions/matrix_logarithm, submitted/, autograded/, feedback/).
instructor-lab: $(STAMP)
	$(BIN)/jupyter lab --ServerApp.root_dir=. $(ALLOW_ROOT) $(ARGS)

bench: $(STAMP)
	$(BIN)/python bench/run.py

release: $(STAMP)
	$(BIN)/python -m autograder release

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
