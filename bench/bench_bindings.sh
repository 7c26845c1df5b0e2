#!/usr/bin/env bash
# The cost of one controller step through each binding beside C's (run by bench/run.sh with $NB_BUILD):
#   bench controller_step_c <ns> ns        nb_controller_step on a shipped champion (female-p50, its
#                                          filter), sensors fixed; best of 5 runs of 200,000 (tests/bindings/nbref)
#   bench controller_step_python <ns> ns   ControllerState.step(numpy array) -> a new numpy array
#   vs c <ratio>x                          the binding's speed relative to C's (C's time / the binding's)
#   bench controller_step_java <ns> ns     ControllerState.step(double[], double[]) into the caller's array (JIT warm)
#   vs c <ratio>x
#   bench controller_step_lua <ns> ns      ControllerState:step(sensors, out) into the caller's table (lua5.4)
#   vs c <ratio>x
# Wall time per call on both sides; a binding whose toolchain is missing prints why and is skipped.
set -euo pipefail
B=${NB_BUILD:-build}
CH=data/champions/v6/female-p50.json
make --no-print-directory -s -f bindings/lua/lua.mk BUILD="$B" "$B/tests/bindings/nbref" >/dev/null
c=$("$B/tests/bindings/nbref" step "$CH" 200000)
echo "bench controller_step_c $c ns"
ratio() { awk -v a="$c" -v b="$1" 'BEGIN { printf "vs c %.2fx\n", a / b }'; }

if make --no-print-directory -s -f bindings/python/python.mk BUILD="$B" py-lib "$B/py-venv/.neatbiped-installed" >/dev/null 2>&1; then
  py=$("$B/py-venv/bin/python" - "$CH" <<'PY'
import sys, time
import numpy as np
import neatbiped as nb
c = nb.load_champion(sys.argv[1])
st = nb.Controller(c.genome).new_state(nb.ControllerScales.for_morph(c.morph))
st.set_filter(c.trial.output_tau_s, c.trial.control_period_s)
st.set_clock(c.trial.clock_hz, c.trial.control_period_s)
st.set_clock_reset(c.trial.clock_reset)
s = np.linspace(-0.9, 0.9, 16); s[7] = s[8] = -1.0
n, best = 50000, float("inf")
for _ in range(n): st.step(s)
for _ in range(5):
    t0 = time.perf_counter()
    for _ in range(n): st.step(s)
    best = min(best, (time.perf_counter() - t0) / n * 1e9)
print("%.1f" % best)
PY
)
  echo "bench controller_step_python $py ns"; ratio "$py"
else
  echo "bench controller_step_python SKIPPED (the Python package did not build: make py-test says why)" >&2
fi

if command -v javac >/dev/null && [ -f /usr/share/java/junit-platform-console-standalone.jar ]; then
  j=$(make --no-print-directory -s -f bindings/java/java.mk BUILD="$B" java-bench 2>/dev/null | tail -1)
  echo "bench controller_step_java $j ns"; ratio "$j"
else
  echo "bench controller_step_java SKIPPED (no JDK or junit5: make deps)" >&2
fi

if command -v lua5.4 >/dev/null; then
  l=$(NB_ROOT=. make --no-print-directory -s -f bindings/lua/lua.mk BUILD="$B" lua-bench 2>/dev/null | tail -1)
  echo "bench controller_step_lua $l ns"; ratio "$l"
else
  echo "bench controller_step_lua SKIPPED (no lua5.4: make deps)" >&2
fi
