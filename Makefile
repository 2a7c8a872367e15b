# The two commands of the README. Both create .venv on first use, with the versions of
# constraints.txt (refreshed on purpose by `make lock`, never by an install).
PY ?= python3
PIP_VERSION := 26.3.1
LOCK := constraints.txt
VENV := .venv
BIN := $(VENV)/bin
STAMP_RUN := $(VENV)/.installed-run
STAMP_TEST := $(VENV)/.installed-test
STAMP_BUNDLE := $(VENV)/.installed-bundle
BUNDLE := dist/phototheo/phototheo
BUNDLE_SOURCES := $(shell find app core resources packaging -type f ! -path '*__pycache__*')

.PHONY: run test lint bench samples clean bundle bundle-test lock

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q "pip==$(PIP_VERSION)"

$(STAMP_RUN): pyproject.toml $(LOCK) | $(BIN)/python
	$(BIN)/pip install -q -c $(LOCK) -e .
	touch $@

$(STAMP_TEST): pyproject.toml $(LOCK) | $(BIN)/python
	$(BIN)/pip install -q -c $(LOCK) -e ".[test]"
	touch $@ $(STAMP_RUN)

$(STAMP_BUNDLE): pyproject.toml $(LOCK) | $(BIN)/python
	$(BIN)/pip install -q -c $(LOCK) -e ".[bundle]"
	touch $@ $(STAMP_RUN)

# The newest versions that pyproject.toml admits, for every Python from 3.11 and every platform.
# Run it on purpose (a new library, a new year), then `make test` before committing the lock.
lock: | $(BIN)/python
	$(BIN)/pip install -q "uv>=0.9"
	$(BIN)/uv pip compile pyproject.toml --extra test --extra bundle --universal \
	    --python-version 3.11 --quiet -o $(LOCK)

run: $(STAMP_RUN)
	$(BIN)/phototheo gui

test: $(STAMP_TEST)
	$(BIN)/ruff check .
	$(BIN)/mypy core app
	$(BIN)/lint-imports
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest

lint: $(STAMP_TEST)
	$(BIN)/ruff check .
	$(BIN)/mypy core app
	$(BIN)/lint-imports

bench: $(STAMP_TEST)
	$(BIN)/python benchmarks/bench_solver.py

samples: $(STAMP_RUN)
	$(BIN)/python scripts/make_samples.py

# The standalone one-folder program dist/phototheo/ (README "The standalone bundle").
bundle: $(BUNDLE)
	@du -sh dist/phototheo | sed 's/\t.*/ dist\/phototheo (unpacked)/'

$(BUNDLE): $(STAMP_BUNDLE) $(BUNDLE_SOURCES)
	@start=$$(date +%s); \
	$(BIN)/python -m PyInstaller --noconfirm --clean --log-level WARN \
	    --distpath dist --workpath build/pyinstaller packaging/phototheo.spec && \
	echo "bundle built in $$(( $$(date +%s) - start )) s"
	touch $@

# The bundle from a clean environment against the installed program (scripts/bundle_smoke.sh).
bundle-test: bundle
	scripts/bundle_smoke.sh dist/phototheo $(BIN)/phototheo

clean:
	rm -rf $(VENV) build dist *.egg-info
