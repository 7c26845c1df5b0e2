# bindings/python/python.mk — the Python package: a venv under $(BUILD)/py-venv with the package
# built against this tree's library, and its pytest suite. Run from the repository root:
#   make -f bindings/python/python.mk python    # install into the CURRENT python environment
#   make -f bindings/python/python.mk py-test   # venv + package + pytest (what `make test` runs)
#   make -f bindings/python/python.mk py-asan-test  # the same suite with the library and the extension
#                                                  # under ASan+UBSan (library in $(ASAN_BUILD))
BUILD   ?= build
PYTHON  ?= python3
VENV    := $(BUILD)/py-venv
VPY     := $(VENV)/bin/python
STAMP   := $(VENV)/.neatbiped-installed
PY_SRC  := $(wildcard bindings/swig/*.i bindings/python/*.i bindings/python/setup.py bindings/python/pyproject.toml \
             bindings/python/neatbiped/*.py)
ABS_BUILD := $(abspath $(BUILD))
ASAN_BUILD ?= $(BUILD)-asan
ABS_ASAN  := $(abspath $(ASAN_BUILD))
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer

.PHONY: py-test py-asan-test py-venv python py-lib

# The library and the programs the tests compare against (build/bin/replay, build/bin/xor).
py-lib:
	@$(MAKE) --no-print-directory -f Makefile BUILD=$(BUILD) lib programs

# The venv sees the system's packages: with Debian's python3-numpy, -pytest, -matplotlib,
# -setuptools and -wheel (make deps) nothing comes from PyPI; whatever is missing is installed
# from PyPI into the venv.
PY_NEEDS := setuptools wheel numpy pytest matplotlib
$(VPY):
	$(PYTHON) -m venv --system-site-packages $(VENV)
	@missing=$$(for m in $(PY_NEEDS); do $(VPY) -c "import $$m" 2>/dev/null || echo $$m; done); \
	 if [ -n "$$missing" ]; then echo "py-venv: from PyPI: $$missing"; $(VPY) -m pip install -q $$missing; fi

py-venv: $(VPY)

$(STAMP): $(VPY) $(PY_SRC) $(BUILD)/lib/libneatbiped.a
	rm -rf bindings/python/build bindings/python/neatbiped.egg-info
	NB_BUILD=$(ABS_BUILD) $(VPY) -m pip install -q --no-build-isolation --force-reinstall --no-deps ./bindings/python
	rm -rf bindings/python/build bindings/python/neatbiped.egg-info
	touch $@

py-test: py-lib
	@$(MAKE) --no-print-directory -f bindings/python/python.mk BUILD=$(BUILD) PYTHON=$(PYTHON) $(STAMP)
	NB_BUILD=$(ABS_BUILD) NB_ROOT=$(abspath .) $(VPY) -m pytest -q -p no:cacheprovider bindings/python/tests

# One command to install the package into the current environment (pip of $(PYTHON)).
python: py-lib
	NB_BUILD=$(ABS_BUILD) $(PYTHON) -m pip install ./bindings/python
	rm -rf bindings/python/build bindings/python/neatbiped.egg-info

# The extension built with the sanitizers against $(ASAN_BUILD)'s SAN=1 library, installed into
# $(ASAN_BUILD)/py-asan-pkg (not the venv), and the suite run with libasan/libubsan preloaded into
# the (uninstrumented) interpreter. Leak detection is off: CPython and numpy keep memory until exit.
py-asan-test: $(VPY)
	@$(MAKE) --no-print-directory -f Makefile BUILD=$(ASAN_BUILD) SAN=1 lib programs
	rm -rf $(ABS_ASAN)/py-asan-pkg bindings/python/build bindings/python/neatbiped.egg-info
	NB_BUILD=$(ABS_ASAN) CFLAGS="$(SAN_FLAGS)" LDFLAGS="-fsanitize=address,undefined" \
	  $(VPY) -m pip install -q --no-build-isolation --no-deps --target $(ABS_ASAN)/py-asan-pkg ./bindings/python
	rm -rf bindings/python/build bindings/python/neatbiped.egg-info
	LD_PRELOAD="$$(gcc -print-file-name=libasan.so) $$(gcc -print-file-name=libubsan.so)" ASAN_OPTIONS=detect_leaks=0 \
	  PYTHONPATH=$(ABS_ASAN)/py-asan-pkg NB_BUILD=$(ABS_ASAN) NB_ROOT=$(abspath .) \
	  $(VPY) -m pytest -q -p no:cacheprovider bindings/python/tests
