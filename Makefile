# Short verbs for wamp. `make run` and `make test` each set up .venv themselves.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
WAMP   := $(BIN)/wamp
OUT    := out

.PHONY: run test lint bench paper fuzz clean bytecode

# Byte-compile the package: a process then reads .pyc files instead of compiling every module
# (about 0.3 s of each start-up) where PYTHONDONTWRITEBYTECODE keeps Python from writing them.
bytecode: | $(BIN)/python
	$(BIN)/python -m compileall -q wamp_cli

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e .
	touch $@

$(VENV)/.installed-dev: pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e '.[dev]'
	touch $@ $(VENV)/.installed

run: $(VENV)/.installed
	mkdir -p $(OUT)
	$(WAMP) solve instances/example.yaml -o $(OUT)/example.plan.json --seed 0
	$(WAMP) validate $(OUT)/example.plan.json --instance instances/example.yaml
	$(WAMP) render $(OUT)/example.plan.json -o $(OUT)/example.png
	@echo "plan: $(OUT)/example.plan.json  picture: $(OUT)/example.png"

test: $(VENV)/.installed-dev
	$(BIN)/python -m pytest -n 2

lint: $(VENV)/.installed-dev
	$(BIN)/ruff check wamp_cli tests scripts

bench: $(VENV)/.installed bytecode
	$(BIN)/python scripts/bench_application.py

# The paper's experiments: docs/results.md and docs/results/ (about half an hour, one job).
# The optional peers (OR-Tools, PyVRP) come from the bench extra.
paper: $(VENV)/.installed bytecode
	$(BIN)/python -c "import ortools, pyvrp" 2>/dev/null || $(BIN)/pip install -q -e '.[bench]'
	$(BIN)/python scripts/paper.py --jobs 1

# Thousands of random instances through solve, thousands of mutated plans through validate
# (scripts/fuzz.py; arguments in FUZZ_ARGS, e.g. make fuzz FUZZ_ARGS="--examples 500 --jobs 4").
fuzz: $(VENV)/.installed-dev
	$(BIN)/python scripts/fuzz.py $(FUZZ_ARGS)

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache
