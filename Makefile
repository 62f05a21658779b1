# The two commands of the README: `make demo` (the main job) and `make test` (the suite).
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test lint bench clean

$(BIN)/fspo: pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	touch $(BIN)/fspo

demo: $(BIN)/fspo
	$(BIN)/fspo train tasks/delivery.yaml

test: $(BIN)/fspo
	$(BIN)/python -m pytest -q -n auto --dist load --maxschedchunk 2 -m 'not alone'
	$(BIN)/python -m pytest -q -m alone

lint: $(BIN)/fspo
	$(BIN)/ruff check ltl2rm fspo cli tests bench
	$(BIN)/mypy

clean:
	rm -rf $(VENV) build *.egg-info
