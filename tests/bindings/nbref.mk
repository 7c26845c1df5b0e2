# The C reference program of the Java and Lua suites (tests/bindings/nbref.c), included by
# bindings/java/java.mk and bindings/lua/lua.mk.
NBREF := $(BUILD)/tests/bindings/nbref
$(NBREF): tests/bindings/nbref.c $(BUILD)/lib/libneatbiped.a
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -pedantic -Wall -Wextra -ffp-contract=off -O2 -g $(NBREF_SAN) -Iinclude $< -o $@ $(BUILD)/lib/libneatbiped.a \
	  $$(pkg-config --libs bullet-float64 libcjson) -lstdc++ -lm -pthread
