# make run   - set everything up and open the explorer on the default scene
# make test  - set everything up and run the test suite
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test system-deps reference-images clean

$(STAMP): pyproject.toml
	scripts/install-system-deps.sh test
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/fractalview $(SCENE)

test: $(STAMP)
	$(BIN)/python -m pytest -q

reference-images: $(STAMP)
	$(BIN)/python tests/reference_images.py

clean:
	rm -rf $(VENV) build dist .pytest_cache
