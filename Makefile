# symtop-gen: `make check` (set-up, derive, verify, report) and `make test`.
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DOCS_STAMP := $(VENV)/.installed-docs
export PYTHONHASHSEED := 0

.PHONY: all env derive check test bench mutate results docs clean

all: check

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q -e ".[test,results]"
	touch $(STAMP)

env: $(STAMP)

## regenerate generated/ from derive/ (commit the result)
derive: $(STAMP)
	$(VPY) -m symtop_gen.derive

## is generated/ current, every memo equation vs the derivation, numerical checks
check: $(STAMP)
	$(VPY) -m symtop_gen.verify.check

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

clean:
	rm -rf build .pytest_cache
