# agentbox: two commands on a fresh clone.
#   make demo   set up .venv and run the headline demo
#   make test   set up .venv (and the Debian tools the tests use), then lint, type-check and test

PYTHON  ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed-stamp
# Debian packages the tests need: the command each provides, then the package name.
DEB_TOOLS := cc:gcc spin:spin chromium:chromium chromedriver:chromium-driver rosmaster:python3-rosmaster
# Debian Python modules the ROS 1 tests need (for the system python3): module, then package.
DEB_PY := rospy:python3-rospy std_msgs:python3-std-msgs geometry_msgs:python3-geometry-msgs nav_msgs:python3-nav-msgs sensor_msgs:python3-sensor-msgs

.PHONY: demo test lint typecheck unit bench system-deps clean tables bytecode native

# reinstall when the project's metadata or its set of packages changes
$(STAMP): pyproject.toml $(wildcard agentbox/*/__init__.py checker/__init__.py checker/*/__init__.py)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev,ros,cluster]'
	touch $(STAMP)

demo: bytecode native
	$(BIN)/agentbox run models/grid --scenario paper

# compiled modules written ahead, so that each `agentbox` start reads them even where Python is
# told not to write any (PYTHONDONTWRITEBYTECODE): start-up 0.1 s instead of 0.3 s
bytecode: $(STAMP)
	@$(BIN)/python -m compileall -q agentbox checker >/dev/null

# the reasoning cycle's hot modules compiled to C (mypyc; about a minute, again after they are
# edited); without a C compiler the pure-Python modules run, slower (agentbox/native.py)
native: $(STAMP)
	@$(BIN)/python tools/compile_native.py

system-deps:
	@missing=""; \
	for pair in $(DEB_TOOLS); do \
	  cmd=$${pair%%:*}; pkg=$${pair#*:}; \
	  command -v $$cmd >/dev/null 2>&1 || missing="$$missing $$pkg"; \
	done; \
	[ -e "$$($(PYTHON) -c 'import sysconfig; print(sysconfig.get_paths()["include"])')/Python.h" ] || \
	  missing="$$missing python3-dev"; \
	for pair in $(DEB_PY); do \
	  mod=$${pair%%:*}; pkg=$${pair#*:}; \
	  /usr/bin/python3 -c "import $$mod" >/dev/null 2>&1 || missing="$$missing $$pkg"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

lint: $(STAMP)
	$(BIN)/ruff check agentbox checker tests benchmarks models examples docs/examples tools
	$(BIN)/ruff format --check agentbox checker tests benchmarks models examples docs/examples tools

typecheck: $(STAMP)
	$(BIN)/mypy agentbox checker models/grid/model.py examples/authors/navigator_world.py
	@# each model folder on its own: mypy refuses two modules both named model
	$(BIN)/mypy models/car/model.py models/car/actions.py
	$(BIN)/mypy models/mail/model.py
	$(BIN)/mypy docs/examples/corridor/model.py

# the suite on the compiled modules, then the engine's own tests on the pure-Python ones
unit: system-deps bytecode native
	$(BIN)/pytest
	AGENTBOX_PURE_PYTHON=1 $(BIN)/pytest tests/semantics tests/conformance

test: lint typecheck unit

# the grammar's parse tables shipped in the package (after editing agentbox/lang/grammar.lark)
tables: $(STAMP)
	$(BIN)/python -m agentbox.lang.tables

bench: bytecode native
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b; done

clean:
	-$(BIN)/python tools/compile_native.py --clean
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .mypy_cache .ruff_cache .hypothesis
