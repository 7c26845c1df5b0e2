#!/usr/bin/env bash
# Bench: full-length walking trials (the cost of one generation of evolve): generation-0 genomes under
# the full harness, female-p50, 15 s trials, on 1 core and on all cores; the default physics (v2)
# beside the old one (v1) measured in the same run.
set -euo pipefail
BUILD=${NB_BUILD:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }
args=("${NB_TRIAL_N:-32}" "${NB_TRIAL_SECS:-15}" "${NB_TRIAL_REPS:-3}")
"$BUILD/bench/trial_bench" "${args[@]}" v2 > "$tmp/v2"
"$BUILD/bench/trial_bench" "${args[@]}" v1 > "$tmp/v1"
cores=$(nproc)
list=1; [ "$cores" -gt 1 ] && list="1 $cores"
for c in $list; do
  for what in "trial_evals_per_s_${c}core evals/s" "trial_sim_rate_${c}core sim-s/s" "trial_gen512_seconds_${c}core s"; do
    set -- $what
    new=$(field "$1" "$tmp/v2"); old=$(field "$1" "$tmp/v1")
    echo "bench $1 $new $2"
    if [ "$2" = s ]; then awk -v a="$old" -v b="$new" 'BEGIN { printf "vs physics_v1 %.2fx\n", a / b }'
    else awk -v a="$new" -v b="$old" 'BEGIN { printf "vs physics_v1 %.2fx\n", a / b }'; fi
  done
done
