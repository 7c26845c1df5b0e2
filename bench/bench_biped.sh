#!/usr/bin/env bash
# Bench: the standing biped, one core, the library's dt: physics steps/s and simulated s per wall s,
# then the same body exported as MJCF and stepped by MuJoCo (pip `mujoco` in $NB_PY's venv).
set -euo pipefail
BUILD=${NB_BUILD:-build}
PY=${NB_PY:-python3}
BIN=$BUILD/bench/biped_steps
MORPH=${NB_BIPED_MORPH:-male-p50}
SECS=${NB_BIPED_SECS:-10}
RUNS=${NB_BIPED_RUNS:-5}
[ -x "$BIN" ] || { echo "bench_biped: $BIN not built (make bench-progs)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }

taskset -c 0 "$BIN" "$MORPH" "$SECS" "$RUNS" > "$tmp/ours" 2>/dev/null || "$BIN" "$MORPH" "$SECS" "$RUNS" > "$tmp/ours"
ours=$(field steps_per_s "$tmp/ours")
echo "bench biped_steps_per_s $ours steps/s"
echo "bench biped_sim_rate $(field sim_rate "$tmp/ours") sim-s/s"
[ "$(field stood "$tmp/ours")" = 1 ] || echo "bench biped_stood 0 (the biped did not stand)"

"$BIN" --export-mjcf "$tmp/biped.xml" "$MORPH"
if "$PY" -c "import mujoco" 2>/dev/null; then
  taskset -c 0 "$PY" bench/biped_mujoco.py "$tmp/biped.xml" "$SECS" "$RUNS" > "$tmp/theirs" 2>/dev/null \
    || "$PY" bench/biped_mujoco.py "$tmp/biped.xml" "$SECS" "$RUNS" > "$tmp/theirs"
  theirs=$(field steps_per_s "$tmp/theirs")
  echo "bench mujoco_steps_per_s $theirs steps/s"
  echo "bench mujoco_sim_rate $(field sim_rate "$tmp/theirs") sim-s/s"
  [ "$(field stood "$tmp/theirs")" = 1 ] || echo "bench mujoco_stood 0 (the MJCF body did not stand in MuJoCo)"
  awk -v a="$ours" -v b="$theirs" 'BEGIN { printf "vs mujoco %.2fx\n", a / b }'
else
  echo "bench mujoco_steps_per_s skipped (no mujoco in $PY)"
fi
