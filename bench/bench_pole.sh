#!/usr/bin/env bash
# NEAT on its own benchmarks (issue 19), run by bench/run.sh with $NB_BUILD and $NB_PY. Stanley &
# Miikkulainen 2002's settings (data/configs/stanley2002-*.json); the Markovian pole tasks with
# velocities (examples/pole.c: Wieland's equations, RK4 at 0.01 s, 0.02 s control steps, +-10 N,
# poles 1 m / 0.1 m, failure |x| > 2.4 m or a pole beyond 36 degrees, success at 100,000 steps).
#   bench pole_double_evals <mean> evals    ours: build/bin/pole --task double, seeds 1-50
#   vs neat-python <ratio>x                 bench/pole_neat_python.py (the same physics), seeds 1-$NB_PEER_DOUBLE
#   vs S&M2002-NEAT <ratio>x                published means (S&M 2002, Table 1, double pole with
#   vs S&M2002-ESP <ratio>x                 velocities): NEAT 3,600, ESP 3,800, SANE 12,600
#   vs S&M2002-SANE <ratio>x                evaluations
#   bench pole_double_solved <pct> %        seeds solved within 500 generations
#   bench pole_single_evals <mean> evals    --task single, seeds 1-50; vs neat-python (seeds 1-$NB_PEER_SINGLE)
#   bench pole_single_solved <pct> %
#   bench xor_stanley_evals <mean> evals    build/bin/xor --config stanley2002-xor.json, seeds 1-100;
#   vs neat-python <ratio>x                 bench/xor_neat_python.py (its example XOR config), seeds 1-$NB_PEER_XOR
#   vs S&M2002-NEAT <ratio>x                published mean 4,755 evaluations (32 generations)
#   bench xor_stanley_solved <pct> %        seeds solved within 300 generations
# A ratio is the other side's mean evaluations over ours (above 1: ours needs fewer). Evaluations
# are the networks evaluated up to and including the first solver, on both sides (NEAT C++,
# behind the published figures, counts pop_size * (gen - 1) + the winner's index among its
# species' children: a little lower); the JSON lines on stderr also give the whole generations'
# count ("generation_evals", or "evaluations" for xor). The peers are slow (pure Python, 100,000
# steps for each solver), so they run fewer seeds (defaults 10 / 20 / 10; set NB_PEER_DOUBLE,
# NB_PEER_SINGLE, NB_PEER_XOR) and at most 100 / 100 / 300 generations; their unsolved seeds count
# with the evaluations they used. Medians, worst cases and the per-seed lines go to stderr. About
# 4 minutes on 2 cores.
set -euo pipefail
B=${NB_BUILD:-build}
PY=${NB_PY:-}
PD=${NB_PEER_DOUBLE:-10}
PS=${NB_PEER_SINGLE:-20}
PX=${NB_PEER_XOR:-10}
make --no-print-directory -s BUILD="$B" "$B/bin/pole" "$B/bin/xor" >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
summ() { python3 bench/neat_seeds.py "$1" "$KEY" < "$2"; }

# ours: prog, task args, seeds -> file
ours() { local out=$1 n=$2; shift 2; seq 1 "$n" | xargs -P 2 -I{} "$@" --seed {} --json > "$out" || true; }  # exit 3 = unsolved

report() { # name ours-file peer-file published...
  local name=$1 of=$2 pf=$3; shift 3
  read -r k n mean med worst < <(summ "ours $name" "$of")
  echo "bench ${name}_evals $mean evals"
  if [ -n "$pf" ] && [ -s "$pf" ]; then
    read -r pk pn pmean pmed pworst < <(summ "neat-python $name" "$pf")
    awk -v a="$pmean" -v b="$mean" 'BEGIN { printf "vs neat-python %.2fx\n", a / b }'
  fi
  while [ $# -gt 0 ]; do
    awk -v who="$1" -v a="$2" -v b="$mean" 'BEGIN { printf "vs %s %.2fx\n", who, a / b }'
    shift 2
  done
  echo "bench ${name}_solved $(awk -v k="$k" -v n="$n" 'BEGIN { printf "%.0f", 100 * k / n }') %"
}

ours "$tmp/double.json" 50 "$B/bin/pole" --task double --config data/configs/stanley2002-pole.json
ours "$tmp/single.json" 50 "$B/bin/pole" --task single --config data/configs/stanley2002-pole.json
ours "$tmp/xor.json" 100 "$B/bin/xor" --config data/configs/stanley2002-xor.json
: > "$tmp/double_py.json"; : > "$tmp/single_py.json"; : > "$tmp/xor_py.json"
if [ -n "$PY" ]; then
  seq 1 "$PD" | xargs -P 2 -I{} "$PY" bench/pole_neat_python.py double {} {} 100 | grep '^{' > "$tmp/double_py.json" || true
  seq 1 "$PS" | xargs -P 2 -I{} "$PY" bench/pole_neat_python.py single {} {} 100 | grep '^{' > "$tmp/single_py.json" || true
  seq 1 "$PX" | xargs -P 2 -I{} "$PY" bench/xor_neat_python.py {} {} | grep '^{' > "$tmp/xor_py.json" || true
fi
KEY=evaluations report pole_double "$tmp/double.json" "$tmp/double_py.json" S\&M2002-NEAT 3600 S\&M2002-ESP 3800 S\&M2002-SANE 12600
KEY=evaluations report pole_single "$tmp/single.json" "$tmp/single_py.json"
KEY=to_solver report xor_stanley "$tmp/xor.json" "$tmp/xor_py.json" S\&M2002-NEAT 4755
cat "$tmp"/*.json >&2
