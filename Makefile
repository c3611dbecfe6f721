# agentbox: two commands on a fresh clone.
#   make demo   set up .venv and run the headline demo
#   make test   set up .venv (and the Debian tools the tests use), then lint, type-check and test

PYTHON  ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed-stamp
# Debian packages the tests need: the command each provides, then the package name.
DEB_TOOLS := spin:spin chromium:chromium chromedriver:chromium-driver

.PHONY: demo test lint typecheck unit bench system-deps clean

# reinstall when the project's metadata or its set of packages changes
$(STAMP): pyproject.toml $(wildcard agentbox/*/__init__.py checker/__init__.py checker/*/__init__.py)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/agentbox run models/grid --scenario paper

system-deps:
	@missing=""; \
	for pair in $(DEB_TOOLS); do \
	  cmd=$${pair%%:*}; pkg=$${pair#*:}; \
	  command -v $$cmd >/dev/null 2>&1 || missing="$$missing $$pkg"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

lint: $(STAMP)
	$(BIN)/ruff check agentbox checker tests benchmarks models examples
	$(BIN)/ruff format --check agentbox checker tests benchmarks models examples

typecheck: $(STAMP)
	$(BIN)/mypy agentbox checker models/grid/model.py examples/authors/navigator_world.py

unit: $(STAMP) system-deps
	$(BIN)/pytest

test: lint typecheck unit

bench: $(STAMP)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b; done

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .mypy_cache .ruff_cache .hypothesis
