# symtop-gen: `make check` (set-up, derive, verify, report) and `make test`.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DOCS_STAMP := $(VENV)/.installed-docs
# the lowest supported versions of the runtime dependencies (pyproject.toml's lower bounds),
# in their own virtual environment with their own caches of compiled code
LOWEST := .venv-lowest
LOWEST_PY := $(LOWEST)/bin/python
LOWEST_STAMP := $(LOWEST)/.installed
LOWEST_ENV := NUMBA_CACHE_DIR=$(CURDIR)/$(LOWEST)/numba-cache SYMTOP_GEN_CACHE_DIR=$(CURDIR)/$(LOWEST)/symtop-cache
export PYTHONHASHSEED := 0

.PHONY: all env derive check test bench mutate results docs dist env-lowest test-lowest clean

all: check

$(STAMP): pyproject.toml symtop_gen/_version.py
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q -e ".[test,results]"
	touch $(STAMP)

env: $(STAMP)

## regenerate generated/ from derive/ (commit the result)
derive: $(STAMP)
	$(VPY) -m symtop_gen.derive

## is generated/ current, every memo equation vs the derivation, numerical checks; then the
## cores of the documented models compiled into the cache (a user's first run loads them)
check: $(STAMP)
	$(VPY) -m symtop_gen.verify.check
	$(VPY) -m symtop_gen.cli cache --precompile

## the test suite
test: $(STAMP)
	$(VPY) -m pytest -p no:cacheprovider --durations=15

## benchmarks (not tests): ratios against baselines run in the same process
bench: $(STAMP)
	$(VPY) scripts/bench.py

## mutation run (not CI; long): each curated mutant of scripts/mutants.py against the numerical
## tests in a dedicated worktree (build/mutate/tree); writes docs/reference/mutations.md
mutate: $(STAMP)
	nice -n 10 $(VPY) scripts/mutate.py $(ARGS)

## build/results/report.md: plots and tables; ARGS=--full for larger ensembles
results: $(STAMP)
	$(VPY) -m symtop_gen.analysis.report $(ARGS)

$(DOCS_STAMP): $(STAMP) pyproject.toml
	$(VPY) -m pip install -q -e ".[docs]"
	touch $(DOCS_STAMP)

## the documentation site into build/docs: every example executed, warnings are errors
docs: $(DOCS_STAMP)
	rm -rf build/docs build/docs-doctrees
	$(VPY) -m sphinx -W --keep-going -j 2 -b html -d build/docs-doctrees docs build/docs

## sdist and wheel into dist/ (python -m build: the wheel is built from the sdist)
dist: $(STAMP)
	rm -rf dist
	$(VPY) -m build --outdir dist

$(LOWEST_STAMP): pyproject.toml .ci/lowest_constraints.py
	rm -rf $(LOWEST)
	$(PYTHON) -m venv $(LOWEST)
	$(LOWEST_PY) -m pip install -q --upgrade pip
	$(PYTHON) .ci/lowest_constraints.py > $(LOWEST)/constraints.txt
	$(LOWEST_PY) -m pip install -q -c $(LOWEST)/constraints.txt -e ".[test,results]"
	$(LOWEST_PY) -m pip list --format=freeze > $(LOWEST)/installed.txt
	touch $(LOWEST_STAMP)

env-lowest: $(LOWEST_STAMP)

## the lowest supported numpy, scipy, numba/llvmlite, sympy, mpmath, tqdm: symtop check (the
## memo's equations and the numerics; generated/ by source hash when SymPy differs) and the
## test suite, less two tests: the one that installs the built wheel (its clean environment
## resolves the newest versions) and the bench script's smoke run (a benchmark of the newest
## versions; numba < 0.68 compiles the specialised cores again in each of its fresh processes,
## over 10 minutes on 2 shared cores)
test-lowest: $(LOWEST_STAMP)
	@grep -i -E '^(numpy|scipy|numba|llvmlite|sympy|mpmath|tqdm)==' $(LOWEST)/installed.txt | tr '\n' ' '; echo
	$(LOWEST_ENV) $(LOWEST_PY) -m symtop_gen.verify.check --out build/lowest
	$(LOWEST_ENV) $(LOWEST_PY) -m pytest -p no:cacheprovider --durations=10 -m "not built_wheel" \
		--deselect tests/test_ensembles.py::test_bench_quick_runs

clean:
	rm -rf build dist .pytest_cache
