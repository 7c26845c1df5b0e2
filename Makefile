# libneatbiped — build, test, bench, install.
# Targets: all (default) lib programs test asan-test fuzz bench demo install uninstall clean
# Sources are found by wildcard: lib/<part>/*.c|*.cpp -> the library, examples/*.c -> build/bin/<name>,
# tests/test_*.c -> build/tests/test_<name> (each a Check suite), tests/support/*.c linked into every test.

BUILD   ?= build
PREFIX  ?= /usr/local
CC      ?= cc
CXX     ?= c++
PKG_CONFIG ?= pkg-config
JOBS    ?= $(shell nproc 2>/dev/null || echo 2)

SOVERSION := 0
VERSION   := 0.1.0

BULLET_PC := bullet-float64
DEP_CFLAGS := $(shell $(PKG_CONFIG) --cflags libcjson)
BULLET_CFLAGS := $(shell $(PKG_CONFIG) --cflags $(BULLET_PC))
DEP_LIBS := $(shell $(PKG_CONFIG) --libs $(BULLET_PC) libcjson) -lstdc++ -lm -pthread
CHECK_CFLAGS := $(shell $(PKG_CONFIG) --cflags check)
CHECK_LIBS := $(shell $(PKG_CONFIG) --libs check)
# OpenMPI (optional): evolve --mpi and sweep --mpi are built when pkg-config finds it (make deps
# installs it); without it they build and run as before, and refuse --mpi. Not in sanitizer builds
# (MPI_Init's own allocations would read as leaks).
MPI_PC ?= ompi-c
HAVE_MPI := $(if $(SAN),,$(shell $(PKG_CONFIG) --exists $(MPI_PC) 2>/dev/null && echo 1))
MPI_CFLAGS := $(if $(HAVE_MPI),$(shell $(PKG_CONFIG) --cflags $(MPI_PC)) -DNB_WITH_MPI)
MPI_LIBS := $(if $(HAVE_MPI),$(shell $(PKG_CONFIG) --libs $(MPI_PC)))

OPT ?= -O2
ifeq ($(SAN),fuzz)
  # the library for the fuzz targets (make fuzz: clang, libFuzzer's coverage, the same sanitizers)
  OPT := -O1 -g -fno-omit-frame-pointer
  SANFLAGS := -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all
endif
ifeq ($(SAN),1)
  OPT := -O1 -g -fno-omit-frame-pointer
  # -fsanitize=undefined leaves out float-cast-overflow (a double too large for its int: undefined
  # behaviour), in GCC and in clang alike; it is asked for by name.
  SANFLAGS := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
endif

WARN    := -Wall -Wextra
# Results must be the same bits on every build: no fused multiply-add contraction, whatever the dialect.
FPFLAGS := -ffp-contract=off
CFLAGS  ?=
CXXFLAGS ?=
ALL_CFLAGS   := -std=c99 -pedantic $(WARN) $(FPFLAGS) $(OPT) -g -fPIC -fvisibility=hidden -D_POSIX_C_SOURCE=200809L \
                -Iinclude -Ilib/common -I$(BUILD)/gen $(DEP_CFLAGS) $(SANFLAGS) $(CFLAGS)
ALL_CXXFLAGS := -std=c++11 $(WARN) $(FPFLAGS) $(OPT) -g -fPIC -fvisibility=hidden -Iinclude -Ilib/common -I$(BUILD)/gen \
                $(BULLET_CFLAGS) $(DEP_CFLAGS) $(SANFLAGS) $(CXXFLAGS)
PROG_CFLAGS  := -std=c99 -pedantic $(WARN) $(FPFLAGS) $(OPT) -g -D_POSIX_C_SOURCE=200809L -Iinclude -Ilib/common $(DEP_CFLAGS) $(SANFLAGS) $(CFLAGS)
LDFLAGS ?=

LIB_C   := $(sort $(wildcard lib/*/*.c))
LIB_CXX := $(sort $(wildcard lib/*/*.cpp))
EMBED_FILES := $(sort $(wildcard data/morphology/*.json)) lib/viewer/viewer.html
LIB_OBJ := $(patsubst %.c,$(BUILD)/obj/%.o,$(LIB_C)) $(patsubst %.cpp,$(BUILD)/obj/%.o,$(LIB_CXX)) \
           $(BUILD)/obj/gen/embedded.o
# examples/lua_host.c embeds Lua: bindings/lua/lua.mk builds it (with liblua5.4 and the SWIG module).
PROGS   := $(patsubst examples/%.c,$(BUILD)/bin/%,$(filter-out examples/lua_host.c,$(sort $(wildcard examples/*.c))))
TEST_SRC := $(sort $(wildcard tests/test_*.c))
TESTS   := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
TEST_SUPPORT := $(sort $(wildcard tests/support/*.c))
# Tests link the static library and wrap the allocator, so a test can count allocations in hot paths.
WRAP := -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free

STATIC := $(BUILD)/lib/libneatbiped.a
SHARED := $(BUILD)/lib/libneatbiped.so.$(VERSION)

# Debian packages the build and the tests need (run as root, or with sudo available). clang and its
# runtime (libFuzzer, the sanitizers) build the fuzz targets: libclang-rt-14-dev on Debian 12, whose
# clang is 14; set CLANG_RT to the package matching another release's clang (Debian 13: libclang-rt-19-dev).
# python3-pytest, -numpy, -matplotlib: the Python suite's venv uses them instead of PyPI's.
# default-jdk-headless and junit5: the Java bindings and their suite; liblua5.4-dev, lua5.4 and
# lua-busted: the Lua module, examples/lua_host.c and their suite.
CLANG_RT ?= libclang-rt-14-dev
DEB_PACKAGES := build-essential pkg-config libbullet-dev libcjson-dev check libsubunit-dev swig python3-dev python3-venv locales \
                clang $(CLANG_RT) python3-pytest python3-numpy python3-matplotlib python3-setuptools python3-wheel chromium \
                default-jdk-headless junit5 liblua5.4-dev lua5.4 lua-busted \
                libopenmpi-dev openmpi-bin

.PHONY: deps all lib programs test check-test py-test python java-test java lua-test lua asan-test bench demo install uninstall clean FORCE \
        fuzz fuzz-smoke fuzz-bins fuzz-replay fuzz-build-all
.DELETE_ON_ERROR:

all: lib programs

deps:
	@SUDO=; [ "$$(id -u)" -eq 0 ] || SUDO=sudo; \
	 $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $(DEB_PACKAGES) && \
	 { locale -a 2>/dev/null | grep -qi '^de_DE.utf-\?8$$' || $$SUDO localedef -i de_DE -f UTF-8 de_DE.UTF-8; }

lib: $(STATIC) $(SHARED)

programs: $(PROGS)

$(BUILD)/obj/%.o: %.c | $(BUILD)/gen/embedded.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/obj/%.o: %.cpp | $(BUILD)/gen/embedded.c
	@mkdir -p $(dir $@)
	$(CXX) $(ALL_CXXFLAGS) -MMD -MP -c $< -o $@

# Data files (data/morphology/*.json) and the viewer's page (lib/viewer/viewer.html) are compiled into
# the library as strings, so a host needs no data directory at run time; the files stay the source of truth.
$(BUILD)/tools/embed: tools/embed.c
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 $< -o $@

$(BUILD)/gen/embedded.c: $(BUILD)/tools/embed $(EMBED_FILES)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/embed $@ $(EMBED_FILES)

# The source's git commit, compiled into the library (nb_build_id) so that what a run records can
# be traced to its code; the header is rewritten only when the id changes ("unknown" outside git).
BUILD_ID := $(shell git describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)
$(BUILD)/gen/nb_build_id.h: FORCE
	@mkdir -p $(dir $@)
	@printf '#define NB_BUILD_ID "%s"\n' '$(BUILD_ID)' > $@.tmp; cmp -s $@.tmp $@ || mv $@.tmp $@; rm -f $@.tmp
$(BUILD)/obj/lib/common/status.o: $(BUILD)/gen/nb_build_id.h
FORCE:

$(BUILD)/obj/gen/embedded.o: $(BUILD)/gen/embedded.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -c $< -o $@

$(STATIC): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

$(SHARED): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	$(CXX) -shared -Wl,-soname,libneatbiped.so.$(SOVERSION) $(SANFLAGS) -o $@ $^ $(DEP_LIBS) $(LDFLAGS)
	ln -sf libneatbiped.so.$(VERSION) $(BUILD)/lib/libneatbiped.so.$(SOVERSION)
	ln -sf libneatbiped.so.$(SOVERSION) $(BUILD)/lib/libneatbiped.so

$(BUILD)/bin/%: examples/%.c examples/cli.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) $< -o $@ $(STATIC) $(DEP_LIBS) $(LDFLAGS)

# The programs with an MPI mode (evolve --mpi, sweep --mpi), linked with OpenMPI when it is there.
MPI_PROG_BINS := $(BUILD)/bin/evolve $(BUILD)/bin/sweep
$(MPI_PROG_BINS): $(BUILD)/bin/%: examples/%.c examples/cli.h examples/evolve_mpi.h $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) $(MPI_CFLAGS) $< -o $@ $(STATIC) $(DEP_LIBS) $(MPI_LIBS) $(LDFLAGS)

$(BUILD)/tests/%: tests/%.c $(TEST_SUPPORT) $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) -Itests $(CHECK_CFLAGS) $< $(TEST_SUPPORT) -o $@ $(WRAP) $(STATIC) $(CHECK_LIBS) $(DEP_LIBS) $(LDFLAGS)

# All tests: every Check suite, then the Python, Java and Lua suites, then a few seconds of each
# fuzz target (skipped, saying so, where clang is absent).
test: check-test py-test java-test lua-test fuzz-smoke

# Under the sanitizers (SAN=1) leak detection is asked for explicitly, and every report is fatal.
SAN_ENV := $(if $(filter 1,$(SAN)),ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1)

check-test: all $(TESTS) fuzz-replay
	@fail=0; for t in $(TESTS); do \
	  echo "== $$t"; $(SAN_ENV) NB_BIN=$(BUILD)/bin NB_FUZZ=$(BUILD)/fuzz-replay NB_DATA=data CK_DEFAULT_TIMEOUT=600 $$t || fail=1; \
	done; \
	if [ $$fail -ne 0 ]; then echo "check-test: some suites FAILED"; exit 1; fi; echo "check-test: all suites passed"

py-test:
	@if [ -f bindings/python/pyproject.toml ]; then $(MAKE) --no-print-directory -f bindings/python/python.mk py-test BUILD=$(BUILD); \
	 else echo "py-test: no Python bindings yet"; fi

# Java (bindings/java/java.mk): the jar with the JNI library inside, and its JUnit 5 suite.
java:
	@$(MAKE) --no-print-directory -f bindings/java/java.mk java BUILD=$(BUILD)
java-test:
	@$(MAKE) --no-print-directory -f bindings/java/java.mk java-test BUILD=$(BUILD)

# Lua 5.4 (bindings/lua/lua.mk): the module neatbiped.so, examples/lua_host.c, the busted suite.
lua:
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk lua BUILD=$(BUILD)
lua-test:
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk lua-test BUILD=$(BUILD)

# Python bindings: build and pip-install the package into the current Python environment.
python:
	@$(MAKE) --no-print-directory -f bindings/python/python.mk python BUILD=$(BUILD)

# The whole C suite under AddressSanitizer and UBSan, in its own build folder, then the Python,
# Java and Lua suites with the extension / JNI library / module and the library built the same way
# (libasan preloaded into the interpreter or the JVM; leak detection off there, on for lua_host).
asan-test:
	$(MAKE) --no-print-directory BUILD=build-asan SAN=1 check-test
	@if [ -f bindings/python/pyproject.toml ]; then $(MAKE) --no-print-directory -f bindings/python/python.mk py-asan-test BUILD=$(BUILD) ASAN_BUILD=build-asan; fi
	$(MAKE) --no-print-directory -f bindings/java/java.mk java-asan-test BUILD=$(BUILD) ASAN_BUILD=build-asan
	$(MAKE) --no-print-directory -f bindings/lua/lua.mk lua-asan-test BUILD=$(BUILD) ASAN_BUILD=build-asan

bench: all bench-progs
	bash bench/run.sh $(BUILD)

demo: all
	bash examples/demo.sh $(BUILD)

# neatbiped.pc: the shared library, with a run-time search path to it (except in /usr, where the
# loader looks anyway); neatbiped-static.pc: the static one (see the README, "Build, test, install").
PC_RPATH := $(if $(filter /usr,$(PREFIX)),,-Wl,-rpath,$${libdir})
install: lib
	install -d $(DESTDIR)$(PREFIX)/include/neatbiped $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 include/neatbiped/*.h $(DESTDIR)$(PREFIX)/include/neatbiped/
	install -m 644 $(STATIC) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(SHARED) $(DESTDIR)$(PREFIX)/lib/
	ln -sf libneatbiped.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/libneatbiped.so.$(SOVERSION)
	ln -sf libneatbiped.so.$(SOVERSION) $(DESTDIR)$(PREFIX)/lib/libneatbiped.so
	for pc in neatbiped neatbiped-static; do \
	  sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@VERSION@|$(VERSION)|g' -e 's|@LIBS_PRIVATE@|$(strip $(DEP_LIBS))|g' \
	      -e 's|@RPATH@|$(PC_RPATH)|g' $$pc.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/$$pc.pc || exit 1; \
	done

uninstall:
	rm -rf $(DESTDIR)$(PREFIX)/include/neatbiped
	rm -f $(DESTDIR)$(PREFIX)/lib/libneatbiped.a $(DESTDIR)$(PREFIX)/lib/libneatbiped.so*
	rm -f $(DESTDIR)$(PREFIX)/lib/pkgconfig/neatbiped.pc $(DESTDIR)$(PREFIX)/lib/pkgconfig/neatbiped-static.pc

clean:
	rm -rf build build-asan build-fuzz

# ---------------------------------------------------------------- fuzzing (tests/fuzz, README "Reliability")
# One libFuzzer target per document parser: tests/fuzz/fuzz_<target>.c. `make fuzz [SECONDS=N]` runs
# each for N seconds (default 60) under ASan + UBSan (with float-cast-overflow) + leak detection,
# from seeds made from the shipped files (tests/fuzz/seeds.sh) and the committed corpus
# (tests/fuzz/corpus/<target>); findings go to $(FUZZ_BUILD)/work. fuzz-smoke: a few seconds each
# (part of `make test`). The same targets are also built with $(CC) as drivers that replay the
# committed corpus: the check-test suite test_fuzz_corpus runs them.
FUZZ_TARGETS := $(patsubst tests/fuzz/fuzz_%.c,%,$(sort $(wildcard tests/fuzz/fuzz_*.c)))
FUZZ_CC ?= clang
FUZZ_CXX ?= clang++
FUZZ_BUILD ?= build-fuzz
SECONDS ?= 60
SMOKE_SECONDS ?= 3
FUZZ_SRC_DEPS := tests/fuzz/fuzz.h examples/cli.h examples/evolve.c examples/motifs.c
FUZZ_MISSING := clang with libFuzzer (the fuzzer runtime) was not found; make deps installs clang and $(CLANG_RT)

# Prints nothing if $(FUZZ_CC) can build a libFuzzer target, else why not.
define fuzz_probe
	d=$$(mktemp -d) && printf '%s\n' '#include <stddef.h>' '#include <stdint.h>' \
	  'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }' > $$d/p.c && \
	  $(FUZZ_CC) -fsanitize=fuzzer,address,undefined $$d/p.c -o $$d/p >/dev/null 2>&1; ok=$$?; rm -rf $$d; \
	  [ $$ok -eq 0 ] || echo "$(FUZZ_MISSING)"
endef

# linked by the C++ driver: the library's C++ part needs UBSan's C++ runtime
$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_SRC_DEPS) $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) -Wno-unused-function -c $< -o $@.o
	$(CXX) $(SANFLAGS) -fsanitize=fuzzer $@.o -o $@ $(STATIC) $(DEP_LIBS) $(LDFLAGS)
	rm -f $@.o

$(BUILD)/fuzz-replay/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/replay_main.c $(FUZZ_SRC_DEPS) $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) -Wno-unused-function $< tests/fuzz/replay_main.c -o $@ $(STATIC) $(DEP_LIBS) $(LDFLAGS)

fuzz-replay: $(patsubst %,$(BUILD)/fuzz-replay/fuzz_%,$(FUZZ_TARGETS))
fuzz-bins: $(patsubst %,$(BUILD)/fuzz/fuzz_%,$(FUZZ_TARGETS))

# The library and the targets built by clang in $(FUZZ_BUILD), the seeds made with this build's evolve.
fuzz-build-all: programs
	@why=$$($(fuzz_probe)); if [ -n "$$why" ]; then echo "fuzz: $$why" >&2; exit 1; fi
	$(MAKE) --no-print-directory BUILD=$(FUZZ_BUILD) SAN=fuzz CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) fuzz-bins
	sh tests/fuzz/seeds.sh $(FUZZ_BUILD)/seeds $(BUILD)/bin

fuzz: fuzz-build-all
	sh tests/fuzz/run.sh $(FUZZ_BUILD)/fuzz $(FUZZ_BUILD)/seeds $(FUZZ_BUILD)/work $(SECONDS)

fuzz-smoke:
	@why=$$($(fuzz_probe)); if [ -n "$$why" ]; then echo "fuzz-smoke: SKIPPED: $$why"; exit 0; fi; \
	 $(MAKE) --no-print-directory fuzz-build-all && \
	 sh tests/fuzz/run.sh $(FUZZ_BUILD)/fuzz $(FUZZ_BUILD)/seeds $(FUZZ_BUILD)/smoke $(SMOKE_SECONDS)

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)

# Benchmark programs: bench/*.c -> $(BUILD)/bench/<name>, run by bench/run.sh.
BENCH_PROGS := $(patsubst bench/%.c,$(BUILD)/bench/%,$(sort $(wildcard bench/*.c)))
$(BUILD)/bench/%: bench/%.c $(STATIC)
	@mkdir -p $(dir $@)
	$(CC) $(PROG_CFLAGS) -O3 -Ilib/common $< -o $@ $(STATIC) $(DEP_LIBS) $(LDFLAGS)
bench-progs: $(BENCH_PROGS)
