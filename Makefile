# The two commands of the README. Both create .venv on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP_RUN := $(VENV)/.installed-run
STAMP_TEST := $(VENV)/.installed-test
STAMP_BUNDLE := $(VENV)/.installed-bundle
BUNDLE := dist/phototheo/phototheo
BUNDLE_SOURCES := $(shell find app core resources packaging -type f ! -path '*__pycache__*')

.PHONY: run test lint bench samples clean bundle bundle-test

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

$(STAMP_RUN): pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e .
	touch $@

$(STAMP_TEST): pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e ".[test]"
	touch $@ $(STAMP_RUN)

$(STAMP_BUNDLE): pyproject.toml | $(BIN)/python
	$(BIN)/pip install -q -e ".[bundle]"
	touch $@ $(STAMP_RUN)

run: $(STAMP_RUN)
	$(BIN)/phototheo gui

test: $(STAMP_TEST)
	$(BIN)/ruff check .
	$(BIN)/mypy core app
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest

lint: $(STAMP_TEST)
	$(BIN)/ruff check .
	$(BIN)/mypy core app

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
