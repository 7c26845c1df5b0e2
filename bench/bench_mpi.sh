#!/usr/bin/env bash
# Bench: evolve --mpi (issue 16). Evaluations/s with 1 and 2 worker ranks (female-p50, population 64,
# full-length 15 s trials: the harness held at ~1 by --harness-gens 100000, so trials rarely fall),
# beside --threads 2 on the same run; rank 0's own cost per generation at population 512 (all its
# time but the waits for results: packing and sending genomes, receiving results, advance, stats,
# champion and checkpoint files), with the part spent packing and sending; longest-expected-first
# against index order; and from those the scaling model of bench/README.md ("evolve --mpi: scaling
# model"): generation time and parallel efficiency at 64 and 512 ranks. Medians over generations.
# Skipped, saying so, without mpirun or an MPI build.
set -euo pipefail
BUILD=${NB_BUILD:-build}
EV="$BUILD/bin/evolve"
if ! command -v mpirun >/dev/null 2>&1 || "$EV" --help | grep -q 'built without OpenMPI'; then
  echo "bench mpi SKIPPED: no mpirun, or evolve built without OpenMPI (make deps installs it)"
  exit 0
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
GENS=${NB_MPI_GENS:-5}
POP=${NB_MPI_POP:-64}
RUN=(--pop "$POP" --gens "$GENS" --harness-gens 100000 --seed 1 --quiet)
# median of stats.csv column $2 (11: evals/s, 12: s/generation) of folder $1
median() { awk -F, -v c="$2" 'NR > 1 { print $c }' "$1/stats.csv" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "# load while measuring: $(cut -d' ' -f1-3 /proc/loadavg) (1/5/15 min), $(nproc) cores"
mpirun --oversubscribe -n 2 "$EV" --mpi "${RUN[@]}" --out "$tmp/w1"
mpirun --oversubscribe -n 3 "$EV" --mpi "${RUN[@]}" --out "$tmp/w2"
"$EV" --threads 2 "${RUN[@]}" --out "$tmp/t2"
e1=$(median "$tmp/w1" 11); e2=$(median "$tmp/w2" 11); et=$(median "$tmp/t2" 11)
echo "bench mpi_evals_per_s_1worker $e1 evals/s"
echo "bench mpi_evals_per_s_2workers $e2 evals/s"
awk -v a="$e2" -v b="$e1" 'BEGIN { printf "vs 1_worker %.2fx\n", a / b }'
awk -v a="$e2" -v b="$et" 'BEGIN { printf "vs threads_2 %.2fx\n", a / b }'

# rank 0's cost at population 512: short trials (0.2 s) so that the run is quick; the cost is per
# genome and per generation, not per simulated second
mpirun --oversubscribe -n 3 "$EV" --mpi --pop 512 --gens 4 --trial-seconds 0.2 --harness-gens 100000 --seed 1 \
  --out "$tmp/m512" > "$tmp/m512.out"
busy=$(sed -n 's/.*rank 0 busy \([0-9.]*\) ms per generation (\([0-9.]*\) ms of it.*/\1/p' "$tmp/m512.out")
pack=$(sed -n 's/.*rank 0 busy \([0-9.]*\) ms per generation (\([0-9.]*\) ms of it.*/\2/p' "$tmp/m512.out")
echo "bench mpi_master_ms_per_gen_512 $busy ms"
echo "bench mpi_master_send_ms_per_gen_512 $pack ms"

# scheduling: longest-expected-first against index order, 2 workers, a fading harness (trials of
# every length once it has gone)
SCH=(--pop "$POP" --gens 8 --harness-gens 2 --seed 1 --quiet)
mpirun --oversubscribe -n 3 "$EV" --mpi --mpi-schedule longest "${SCH[@]}" --out "$tmp/sl"
mpirun --oversubscribe -n 3 "$EV" --mpi --mpi-schedule index "${SCH[@]}" --out "$tmp/si"
sl=$(median "$tmp/sl" 12); si=$(median "$tmp/si" 12)
echo "bench mpi_gen_seconds_longest_first $sl s"
awk -v a="$si" -v b="$sl" 'BEGIN { printf "vs index_order %.2fx\n", a / b }'

# the model: T(P) = M + max(n t / (P - 1), t) + t, with t = 1 / e1 the time of one full-length trial
# on one worker, n = 512 trials, M rank 0's cost per generation; the second t is the unassisted
# re-run of the generation's best, which waits for the generation's last result. Efficiency =
# (n t / (P - 1)) / T(P): the share of P - 1 workers' time spent on trials.
for P in 64 512; do
  awk -v e="$e1" -v m="$busy" -v P="$P" 'BEGIN {
    t = 1 / e; n = 512; w = n * t / (P - 1); if (w < t) w = t; T = m / 1000 + w + t
    printf "bench mpi_model_gen_seconds_%dranks %.3f s\n", P, T
    printf "bench mpi_model_efficiency_%dranks %.0f %%\n", P, 100 * (n * t / (P - 1)) / T }'
done
