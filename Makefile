# spoutbed: two commands do everything on a fresh Debian 12 machine.
#   make demo   installs what is missing, then runs the embedded default study
#   make test   installs what is missing, then runs the test suite (< 15 min on 2 cores)
# Each installs only what is missing: a second call skips straight to the job.

VENV     := .venv
PY       := $(VENV)/bin/python
SYSPY    := /usr/bin/python3
APT_PKGS := python3-dolfinx-real python3-petsc4py-real python3-gmsh python3-venv python3-netcdf4 python3-h5py chromium paraview python3-paraview
STAMP    := $(VENV)/.spoutbed-installed
DEMO_OUT ?= demo-out

.PHONY: all setup apt demo test validate bench mutate mutate-dem mutate-coupling clean

all: test

apt:
	@scripts/ensure-apt $(APT_PKGS)

# The venv sees Debian's dolfinx/petsc4py/gmsh (--system-site-packages) and keeps its numpy (constraints.txt).
$(STAMP): pyproject.toml constraints.txt | apt
	@test -x $(PY) || $(SYSPY) -m venv --system-site-packages $(VENV)
	$(PY) -m pip install -q --disable-pip-version-check -c constraints.txt -e '.[test]'
	@$(PY) -c "import numpy, dolfinx; assert numpy.__version__ == '1.24.2', numpy.__version__"
	@touch $(STAMP)

setup: apt $(STAMP)

demo: setup
	$(VENV)/bin/spoutbed demo --out $(DEMO_OUT)

# make test spreads the tests over TEST_WORKERS processes (pytest-xdist; auto: one per core; an idle
# worker takes tests queued for another) and lists the 25 slowest.
TEST_WORKERS ?= auto

test: setup
	$(PY) -m pytest -q -n $(TEST_WORKERS) --dist worksteal --durations=25 -m "not validate"

validate: setup
	$(PY) -m pytest -q -m validate

bench: setup
	$(VENV)/bin/spoutbed bench

mutate: setup
	$(PY) scripts/mutate_closures.py

mutate-dem: setup
	$(PY) scripts/mutate_dem.py

mutate-coupling: setup
	$(PY) scripts/mutate_coupling.py

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache
