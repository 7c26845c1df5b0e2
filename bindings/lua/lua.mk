# bindings/lua/lua.mk — the Lua 5.4 module: SWIG (bindings/lua/neatbiped_lua.i over the
# language-neutral bindings/swig/neatbiped.i), $(BUILD)/lua/neatbiped.so (require "neatbiped"),
# examples/lua_host.c (a C host embedding Lua with the module linked in) and the busted suite.
# Run from the repository root:
#   make -f bindings/lua/lua.mk lua            # $(BUILD)/lua/neatbiped.so and lua_host
#   make -f bindings/lua/lua.mk lua-test       # and busted (Debian lua-busted) + the host
#   make -f bindings/lua/lua.mk lua-asan-test  # the same under ASan + UBSan (library in $(ASAN_BUILD))
BUILD   ?= build
CC      ?= cc
LUA     ?= lua5.4
BUSTED  ?= /usr/bin/busted
LDIR    := $(BUILD)/lua
LUA_CFLAGS := $(shell pkg-config --cflags lua5.4)
LUA_LIBS := $(shell pkg-config --libs lua5.4)
SWIG_SRC := bindings/lua/neatbiped_lua.i $(wildcard bindings/swig/*.i) $(wildcard include/neatbiped/*.h)
SAN_FLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer
LSAN := $(if $(filter 1,$(SAN)),$(SAN_FLAGS))
LCFLAGS := -std=c11 -D_POSIX_C_SOURCE=200809L -O2 -g -fPIC -Wall -Wno-unused-function -Wno-discarded-qualifiers \
           -Wno-maybe-uninitialized -ffp-contract=off -Iinclude $(LUA_CFLAGS) $(LSAN)
LIBS := $(BUILD)/lib/libneatbiped.a $(shell pkg-config --libs bullet-float64 libcjson) -lstdc++ -lm -pthread
NBREF_SAN := $(LSAN)

.PHONY: lua lua-test lua-lib lua-bench lua-asan-test
include tests/bindings/nbref.mk

lua-lib:
	@$(MAKE) --no-print-directory -f Makefile BUILD=$(BUILD) $(if $(SAN),SAN=$(SAN)) lib programs

$(LDIR)/neatbiped_wrap.c: $(SWIG_SRC)
	@mkdir -p $(LDIR)
	swig -lua -Ibindings/swig -Iinclude -o $@ bindings/lua/neatbiped_lua.i

$(LDIR)/neatbiped_wrap.o: $(LDIR)/neatbiped_wrap.c
	$(CC) $(LCFLAGS) -c $< -o $@

$(LDIR)/neatbiped.so: $(LDIR)/neatbiped_wrap.o $(BUILD)/lib/libneatbiped.a
	$(CC) -shared $(LSAN) -o $@ $< $(LIBS)

$(LDIR)/lua_host: examples/lua_host.c $(LDIR)/neatbiped_wrap.o $(BUILD)/lib/libneatbiped.a
	$(CC) -std=c99 -Wall -Wextra -O2 -g $(LUA_CFLAGS) $(LSAN) $< $(LDIR)/neatbiped_wrap.o -o $@ $(LIBS) $(LUA_LIBS)

lua: lua-lib
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk BUILD=$(BUILD) $(LDIR)/neatbiped.so $(LDIR)/lua_host

LUA_ENV = NB_ROOT=$(abspath .) NB_BUILD=$(abspath $(BUILD)) NB_REF=$(abspath $(NBREF)) \
          LUA_CPATH="$(abspath $(LDIR))/?.so;;" LUA_PATH="$(abspath bindings/lua/spec)/?.lua;;"
lua-test: lua-lib
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk BUILD=$(BUILD) $(if $(SAN),SAN=$(SAN)) $(LDIR)/neatbiped.so $(LDIR)/lua_host $(NBREF)
	$(LUA_ENV) $(LUA_PRELOAD) $(LUA) $(BUSTED) -o utfTerminal bindings/lua/spec
	@echo "lua-test: examples/lua_host.c, 3 simulated seconds of data/champions/v6/male-p50.json:"
	@out=$$($(LUA_HOST_ENV) $(LDIR)/lua_host --seconds 3 data/champions/v6/male-p50.json) || { echo "$$out"; echo "lua-test: lua_host FAILED"; exit 1; }; \
	 echo "$$out"; n=$$(echo "$$out" | grep -c '^\[host\] t '); \
	 if [ "$$n" -ne 3 ]; then echo "lua-test: lua_host printed $$n lines for 3 s, not 3"; exit 1; fi
	@out=$$($(LUA_HOST_ENV) $(LDIR)/lua_host --seconds 1 data/no-such.json 2>&1); rc=$$?; \
	 if [ $$rc -ne 1 ] || ! echo "$$out" | grep -q 'NB_ERR_IO: data/no-such.json'; then \
	   echo "$$out"; echo "lua-test: lua_host did not report the missing file"; exit 1; fi; echo "lua-test: lua_host passed"

# ASan + UBSan: the module, the host and nbref built with the sanitizers against $(ASAN_BUILD)'s
# SAN=1 library; busted runs in the (uninstrumented) lua5.4 with libasan preloaded (leak checks
# off there: the interpreter's own libraries are not ours), the host with leak detection on.
ASAN_BUILD ?= $(BUILD)-asan
ASAN_RT = $(shell $(CC) -print-file-name=libasan.so) $(shell $(CC) -print-file-name=libubsan.so)
lua-asan-test:
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk BUILD=$(ASAN_BUILD) SAN=1 lua-test \
	  LUA_PRELOAD='NB_SANITIZED=1 LD_PRELOAD="$(ASAN_RT)" ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1' \
	  LUA_HOST_ENV='ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1'

lua-bench: lua
	@$(MAKE) --no-print-directory -f bindings/lua/lua.mk BUILD=$(BUILD) $(LDIR)/neatbiped.so
	@LUA_CPATH="$(abspath $(LDIR))/?.so;;" $(LUA) bindings/lua/step_bench.lua data/champions/v6/female-p50.json
