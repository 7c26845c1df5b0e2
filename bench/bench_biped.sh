#!/usr/bin/env bash
# Bench: the physics' speed on one core, the default physics (v2) beside the old one (v1) and beside
# MuJoCo on the same body exported as MJCF with the same time step, all in this run:
#  - standing: the biped holding its standing pose (every servo at 0);
#  - walking: a shipped champion's controller walking for 15 s under a light harness (h_s 0.3, which
#    keeps it walking the whole trial on either physics; unassisted it falls within 3 s on v2, having
#    been evolved on v1) on v2 and on v1, and MuJoCo driven open loop by the v2 walk's servo targets.
set -euo pipefail
BUILD=${NB_BUILD:-build}
PY=${NB_PY:-python3}
BIN=$BUILD/bench/biped_steps
WALK=$BUILD/bench/walk_bench
MORPH=${NB_BIPED_MORPH:-male-p50}
SECS=${NB_BIPED_SECS:-10}
RUNS=${NB_BIPED_RUNS:-5}
WALKER=${NB_WALKER:-data/champions/v6/female-p50.json}
WALK_H=${NB_WALK_HARNESS:-0.3}
[ -x "$BIN" ] && [ -x "$WALK" ] || { echo "bench_biped: $BIN / $WALK not built (make bench-progs)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }
one() { taskset -c 0 "$@" 2>/dev/null || "$@"; }
ratio() { awk -v a="$2" -v b="$3" -v n="$1" 'BEGIN { printf "vs %s %.2fx\n", n, a / b }'; }
have_mujoco=0
"$PY" -c "import mujoco" 2>/dev/null && have_mujoco=1

for p in v2 v1; do
  one "$BIN" --physics $p "$MORPH" "$SECS" "$RUNS" > "$tmp/stand_$p"
  "$BIN" --physics $p --export-mjcf "$tmp/biped_$p.xml" "$MORPH"
  [ "$(field stood "$tmp/stand_$p")" = 1 ] || echo "bench biped_stood_$p 0 (the biped did not stand)"
  if [ $have_mujoco = 1 ]; then
    one "$PY" bench/biped_mujoco.py "$tmp/biped_$p.xml" "$SECS" "$RUNS" > "$tmp/mj_stand_$p"
    [ "$(field stood "$tmp/mj_stand_$p")" = 1 ] || echo "bench mujoco_stood_$p 0 (the MJCF body did not stand in MuJoCo)"
  fi
done
for p in v2 v1; do
  echo "bench biped_stand_sim_rate_$p $(field sim_rate "$tmp/stand_$p") sim-s/s"
  [ $have_mujoco = 1 ] && ratio mujoco "$(field sim_rate "$tmp/stand_$p")" "$(field sim_rate "$tmp/mj_stand_$p")"
  [ $p = v2 ] && ratio physics_v1 "$(field sim_rate "$tmp/stand_v2")" "$(field sim_rate "$tmp/stand_v1")"
done
[ $have_mujoco = 1 ] && for p in v2 v1; do
  echo "bench mujoco_stand_sim_rate_$p $(field sim_rate "$tmp/mj_stand_$p") sim-s/s"
done

if [ -f "$WALKER" ]; then
  one "$WALK" "$WALKER" --physics v2 --harness "$WALK_H" --runs "$RUNS" --targets "$tmp/targets_v2" > "$tmp/walk_v2"
  one "$WALK" "$WALKER" --physics v1 --harness "$WALK_H" --runs "$RUNS" > "$tmp/walk_v1"
  wm=$(sed -n 's/^# [^ ]* on \([^,]*\),.*/\1/p' "$tmp/walk_v2")
  "$BIN" --physics v2 --export-mjcf "$tmp/walk_v2.xml" "$wm"
  for p in v2 v1; do
    echo "bench walk_sim_rate_$p $(field sim_rate "$tmp/walk_$p") sim-s/s ($(field sim_seconds "$tmp/walk_$p") s simulated, walked $(field walked "$tmp/walk_$p") m, ended $(field ended "$tmp/walk_$p"))"
    if [ $p = v2 ]; then
      if [ $have_mujoco = 1 ]; then
        one "$PY" bench/biped_mujoco.py "$tmp/walk_v2.xml" 0 "$RUNS" --targets "$tmp/targets_v2" --period 0.07 > "$tmp/mj_walk"
        ratio mujoco "$(field sim_rate "$tmp/walk_v2")" "$(field sim_rate "$tmp/mj_walk")"
      fi
      ratio physics_v1 "$(field sim_rate "$tmp/walk_v2")" "$(field sim_rate "$tmp/walk_v1")"
    fi
  done
  [ $have_mujoco = 1 ] && echo "bench mujoco_walk_sim_rate_v2 $(field sim_rate "$tmp/mj_walk") sim-s/s (the v2 walk's targets, open loop)"
else
  echo "bench walk_sim_rate skipped (no $WALKER)"
fi
