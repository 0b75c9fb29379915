# The two commands of the README: `make demo` and `make test`.
# Both create .venv if it is absent and (re)install the project only when pyproject.toml changed.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

export MPLBACKEND := Agg
export MUJOCO_GL ?= egl

.PHONY: demo test lint bench mutation clean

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

# Mutation testing with mutmut ([tool.mutmut] in pyproject.toml): one module, with the test files
# that test it, in a fresh mutants/ copy of the tree. Slow (minutes), so neither `make test` nor CI
# runs it. `make mutation MODULE=lab/grading/source.py`; MUTATION_TESTS='tests/…' sets the test
# files (needed for a module not listed below), FUNCTIONS='x__rows* xǁCasesǁ*' runs only the
# mutants of some functions (mutmut's names: x_<function>, xǁ<Class>ǁ<method>). Then every
# mutant that was not killed: `$(BIN)/mutmut results`; one's diff: `$(BIN)/mutmut show NAME`.
MODULE ?= lab/grading/plugin.py
FUNCTIONS ?= *
MUTATION_TESTS_lab/grading/plugin.py := tests/grading/test_scoring.py tests/grading/test_plugin_hooks.py
MUTATION_TESTS_lab/grading/source.py := tests/grading/test_source.py
MUTATION_TESTS_lab/grading/isolation/probe.py := tests/grading/test_probe.py tests/grading/test_probe_canaries.py
MUTATION_TESTS_lab/assignment.py := tests/test_assignment_mutation.py
MUTATION_TESTS_lab/extract.py := tests/test_extract.py
MUTATION_TESTS ?= $(MUTATION_TESTS_$(MODULE))

# mutmut reads its settings once, from pyproject.toml; the module and its tests are set on them
# here, before its command line runs.
define MUTMUT_RUN
import sys
from mutmut import configuration
module, tests, functions = sys.argv[1:]
settings = configuration.config()
settings.only_mutate = [module]
settings.pytest_add_cli_args_test_selection = tests.split()
from mutmut.__main__ import cli
prefix = module.removesuffix(".py").replace("/", ".")
cli(["run", *(f"{prefix}.{f}" for f in functions.split())])
endef
export MUTMUT_RUN

mutation: $(STAMP)
	@test -f "$(MODULE)" && test -n "$(MUTATION_TESTS)" || \
	  { echo "make mutation: MODULE=$(MODULE) is no file, or has no test files: set MUTATION_TESTS"; exit 2; }
	rm -rf mutants
	$(BIN)/python -c "$$MUTMUT_RUN" "$(MODULE)" "$(MUTATION_TESTS)" "$(FUNCTIONS)"

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis .ruff_cache mutants
