#!/usr/bin/env bash
# NEAT figures (run by bench/run.sh with $NB_BUILD and $NB_PY):
#   bench neat_advance_512 <ms> ms      one nb_pop_advance (reproduce + speciate), population 512,
#   vs neat-python <ratio>x             genomes ~40 neurons / ~150 connections, ~10 species; median
#   bench net_step_30n100c <ns> ns      one nb_net_step, 30 neurons / 100 connections; median
#   vs neat-python <ratio>x             neat-python 2.0.0 RecurrentNetwork.activate on the same net
# Times are the CPU time of the running thread on both sides (time.thread_time in Python), so
# other jobs on a shared host do not inflate either figure. Details (per-run times, genome sizes,
# species counts) go to stderr.
set -euo pipefail
B=${NB_BUILD:-build}
PY=${NB_PY:-}
make --no-print-directory -s BUILD="$B" "$B/bench/neat_bench" >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

ours=$("$B/bench/neat_bench" advance 2>"$tmp/adv.err")
echo "bench neat_advance_512 $ours ms"
if [ -n "$PY" ]; then
  peer=$("$PY" bench/neat_bench.py advance 2>"$tmp/adv_py.err")
  awk -v a="$peer" -v b="$ours" 'BEGIN { printf "vs neat-python %.0fx\n", a / b }'
fi
cat "$tmp/adv.err" "$tmp/adv_py.err" 2>/dev/null >&2 || true

ours=$("$B/bench/neat_bench" step "$tmp/net30.json" 2>"$tmp/step.err")
echo "bench net_step_30n100c $ours ns"
if [ -n "$PY" ]; then
  peer=$("$PY" bench/neat_bench.py step "$tmp/net30.json" 2>"$tmp/step_py.err")
  awk -v a="$peer" -v b="$ours" 'BEGIN { printf "vs neat-python %.0fx\n", a / b }'
fi
cat "$tmp/step.err" "$tmp/step_py.err" 2>/dev/null >&2 || true
