# The C reference program of the Java and Lua suites (tests/bindings/nbref.c), included by
# bindings/java/java.mk and bindings/lua/lua.mk. NB_TICK_MSG: whether nb_trial_tick takes a
# message buffer (the headers are probed, so nbref builds on either side of that API change).
NBREF := $(BUILD)/tests/bindings/nbref
NBREF_HASH := \#
NBREF_PROBE = $(shell printf '%s\n' '$(NBREF_HASH)include <neatbiped/neatbiped.h>' 'int f(nb_trial *t) { int d; return nb_trial_tick(t, &d, 0, 0); }' | \
                $(CC) -std=c99 -Iinclude -x c -fsyntax-only - 2>/dev/null && echo -DNB_TICK_MSG)
$(NBREF): tests/bindings/nbref.c $(BUILD)/lib/libneatbiped.a
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -pedantic -Wall -Wextra -ffp-contract=off -O2 -g $(NBREF_SAN) $(NBREF_PROBE) -Iinclude $< -o $@ $(BUILD)/lib/libneatbiped.a \
	  $$(pkg-config --libs bullet-float64 libcjson) -lstdc++ -lm -pthread
