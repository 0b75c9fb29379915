# The two commands of the README: `make demo` and `make test`.
# Both create .venv if it is absent and (re)install the project only when pyproject.toml changed.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

export MPLBACKEND := Agg
export MUJOCO_GL ?= egl

.PHONY: demo test lint bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m lab compare
	$(BIN)/python -m lab compare --random 10000 --seed 0

# Only the project's own files (what `ruff check .` covered before, by name): a submissions/
# folder of student code, a release/ or a student pack left by the README's commands is not
# linted. tests/test_tree.py runs this target's command in a copy of the tree.
LINT_PATHS := lab tests benchmarks models notebooks pyproject.toml

lint: $(STAMP)
	$(BIN)/ruff check $(LINT_PATHS)

# Two workers (the machines have 2 cores); each test file runs whole in one worker, and the
# files that grade as `nobody` share one (tests/conftest.py: pytest_collection_modifyitems).
TEST_JOBS ?= 2

test: $(STAMP) lint
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadgroup

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_fk.py
	$(BIN)/python benchmarks/bench_grade.py
	$(BIN)/python benchmarks/bench_jacobian.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis .ruff_cache
