# riemannsph: Riemann-ALE SPH for LAMMPS.
#   make            set everything up (first time: Debian packages, LAMMPS, Python env) and run
#                   the flagship example, the 2D dam break, with its checks and plot
#   make test       every test: C++ unit tests, LAMMPS-level pytest, serial = MPI
#   make examples   every example at CI size, one line per check, out/examples.json
#   make bench      rsph against LAMMPS's sph/taitwater on the same particles, out/bench.json;
#                   a refined run (10 deg ditching, 5 levels) on 1 and 2 ranks, out/bench/refined
#   make stress     stiff and extreme cases (real c0, 2-4 deg, 40 m/s, 30 m/s flat, long and random tanks)
#   make paper      the refined paper-size runs (fix rsph/apr), 2 ranks, hours: out/paper/report.md
# Variables: RSPH_CACHE (cache dir), LAMMPS_SOURCE_DIR / LAMMPS_BUILD_DIR (use your own LAMMPS).

RSPH_CACHE ?= $(HOME)/.cache/riemannsph
export RSPH_CACHE
-include $(RSPH_CACHE)/env.mk

PY       = $(RSPH_VENV)/bin/python
LMP      = $(LAMMPS_BUILD_DIR)/lmp
MPIRUN   = mpirun -np 2 --oversubscribe
export LD_LIBRARY_PATH := $(LAMMPS_BUILD_DIR):$(LD_LIBRARY_PATH)
export PYTHONPATH := $(CURDIR)/python
export OMP_NUM_THREADS = 1
export OMPI_ALLOW_RUN_AS_ROOT = 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM = 1
export RSPH_LMP = $(LMP)
export PYTHONDONTWRITEBYTECODE = 1

.PHONY: all setup build test examples bench stress plate-study paper clean _flagship _test _examples _bench _stress

all: setup
	@$(MAKE) --no-print-directory _flagship

setup:
	@bash scripts/setup.sh

build: setup
	@$(MAKE) --no-print-directory build/riemannsphplugin.so

build/riemannsphplugin.so: CMakeLists.txt $(wildcard src/USER-RIEMANNSPH/*.cpp src/USER-RIEMANNSPH/*.h tests/unit/*.cpp)
	@mkdir -p build
	@cmake -S . -B build -G Ninja -DLAMMPS_SOURCE_DIR=$(LAMMPS_SOURCE_DIR)/src \
	   -DLAMMPS_LIBRARY=$(LAMMPS_BUILD_DIR)/liblammps.so >build/cmake.log 2>&1 || (cat build/cmake.log; exit 1)
	@cmake --build build
	@touch $@

_flagship: build/riemannsphplugin.so
	$(PY) examples/dambreak/run.py

test: setup
	@$(MAKE) --no-print-directory _test

_test: build/riemannsphplugin.so
	cd build && ctest --output-on-failure
	$(PY) -m pytest -q -p no:cacheprovider tests/python tests/lammps
	$(MPIRUN) $(PY) -m pytest -q -p no:cacheprovider tests/mpi

examples: setup
	@$(MAKE) --no-print-directory _examples

_examples: build/riemannsphplugin.so
	$(PY) scripts/run_examples.py

bench: setup
	@$(MAKE) --no-print-directory _bench

_bench: build/riemannsphplugin.so
	$(PY) bench/bench.py
	$(PY) bench/refined.py

stress: setup
	@$(MAKE) --no-print-directory _stress

_stress: build/riemannsphplugin.so
	$(PY) scripts/stress.py

# the 4-degree plate: tank, resolution and sound-speed study on 2 ranks (about 1.5 hours here)
plate-study: setup
	@$(MAKE) --no-print-directory build/riemannsphplugin.so
	PY=$(PY) bash examples/plate4deg/study.sh
	$(PY) examples/plate4deg/study_report.py

# the refined paper-size runs on 2 ranks (vertical plate, 2D ditching series, 3D ditching): hours
paper: setup
	@$(MAKE) --no-print-directory build/riemannsphplugin.so
	PY=$(PY) bash scripts/paper.sh

clean:
	rm -rf build out
