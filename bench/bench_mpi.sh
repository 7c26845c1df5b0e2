#!/usr/bin/env bash
# Bench: evolve --mpi (issue 16). Evaluations/s with 1 and 2 worker ranks (female-p50, population
# 64, full-length 15 s trials: the harness held at ~1 by --harness-gens 100000, so trials rarely
# fall), beside --threads 2 on the same run; rank 0's own cost per generation at population 512
# (all its time but the waits for results: sending jobs and fitnesses, receiving results, advance,
# stats, champion and checkpoint files), with the part spent sending; scheduling over 16-256
# workers simulated on a real run's trials; and from those the scaling model of bench/README.md
# ("evolve --mpi: scaling model"): generation time and parallel efficiency at 64 and 512 ranks.
# Medians over generations. Skipped, saying so, without mpirun or an MPI build.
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
RUN=(--pop "$POP" --gens "$GENS" --harness-gens 100000 --seed 1)
# median of stats.csv column $1 (11: evals/s, 12: s/generation) over the folders that follow
median() { c=$1; shift; for d in "$@"; do awk -F, -v c="$c" 'NR > 1 { print $c }' "$d/stats.csv"; done | sort -g |
  awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "# load before measuring: $(cut -d' ' -f1-3 /proc/loadavg) (1/5/15 min), $(nproc) cores"
for rep in 1 2; do   # interleaved, so that a change of load falls on both
  mpirun --oversubscribe -n 2 "$EV" --mpi "${RUN[@]}" --out "$tmp/w1-$rep" > "$tmp/w1-$rep.out"
  mpirun --oversubscribe -n 3 "$EV" --mpi "${RUN[@]}" --out "$tmp/w2-$rep" > "$tmp/w2-$rep.out"
  "$EV" --threads 2 "${RUN[@]}" --out "$tmp/t2-$rep" > /dev/null
done
e1=$(median 11 "$tmp"/w1-?); e2=$(median 11 "$tmp"/w2-?); et=$(median 11 "$tmp"/t2-?)
echo "bench mpi_evals_per_s_1worker $e1 evals/s"
echo "bench mpi_evals_per_s_2workers $e2 evals/s"
awk -v a="$e2" -v b="$e1" 'BEGIN { printf "vs 1_worker %.2fx\n", a / b }'
awk -v a="$e2" -v b="$et" 'BEGIN { printf "vs threads_2 %.2fx\n", a / b }'
# the workers' own account (their clocks): the share of their time in trials, the rest waiting for
# work (the generation's tail, the unassisted re-run, rank 0's serial part) or advancing replicas.
# On a loaded machine the wall-clock ratio above is the cores' availability; this is the design's:
# 2 x busy(2) / busy(1) is the ratio that 2 free cores would give.
busy() { sed -n 's/.*workers spent \([0-9.]*\) % of their time in trials.*/\1/p' "$@" | sort -g |
  awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
b1=$(busy "$tmp"/w1-*.out); b2=$(busy "$tmp"/w2-*.out)
echo "bench mpi_worker_busy_1worker $b1 %"
echo "bench mpi_worker_busy_2workers $b2 %"
awk -v a="$b2" -v b="$b1" 'BEGIN { printf "bench mpi_free_core_ratio_2workers %.2f x\n", 2 * a / b }'

# rank 0's cost at population 512: short trials (0.2 s) so that the run is quick, since the cost
# is per genome and per generation, not per simulated second (no genome is serialised per trial:
# the workers' replicas advance in parallel with rank 0). With a checkpoint every generation (the
# default; 2.3 MB of JSON at population 512) and every 10th.
for ce in 1 10; do
  mpirun --oversubscribe -n 3 "$EV" --mpi --pop 512 --gens 10 --trial-seconds 0.2 --harness-gens 100000 --seed 1 \
    --checkpoint-every "$ce" --out "$tmp/m512-$ce" > "$tmp/m512-$ce.out"
done
field() { sed -n "s/.*rank 0 busy \([0-9.]*\) ms per generation (\([0-9.]*\) ms of it.*/\\$1/p" "$2"; }
busy=$(field 1 "$tmp/m512-1.out"); busy10=$(field 1 "$tmp/m512-10.out"); pack=$(field 2 "$tmp/m512-10.out")
echo "bench mpi_master_ms_per_gen_512 $busy ms"
echo "bench mpi_master_ms_per_gen_512_ckpt10 $busy10 ms"
echo "bench mpi_master_send_ms_per_gen_512 $pack ms"

# scheduling over many workers, simulated on the trials of a real run (bench/sched_sim.py): 16
# generations of 512, the harness gone after 4; generations 6-15 dealt to 16-256 workers in index
# order, longest-expected-first, evolve's auto choice and the oracle (true lengths)
NB_EVOLVE_TRIAL_LOG="$tmp/trials.txt" mpirun --oversubscribe -n 3 "$EV" --mpi --pop 512 --gens 16 --harness-gens 4 \
  --seed 1 --quiet --checkpoint-every 100 --out "$tmp/sched"
"${NB_PY:-python3}" bench/sched_sim.py "$tmp/trials.txt" 6 16 64 128 256

# the model: T(P) = M + max(n t / (P - 1), t) + t, with t = 1 / e1 the time of one full-length trial
# on one worker, n = 512 trials, M rank 0's cost per generation; the second t is the unassisted
# re-run of the generation's best, which waits for the generation's last result. Efficiency =
# (n t / (P - 1)) / T(P): the share of P - 1 workers' time spent on trials.
for P in 64 512; do
  for m in "$busy:" "$busy10:_ckpt10"; do
    awk -v e="$e1" -v m="${m%%:*}" -v tag="${m#*:}" -v P="$P" 'BEGIN {
      t = 1 / e; n = 512; w = n * t / (P - 1); if (w < t) w = t; T = m / 1000 + w + t
      printf "bench mpi_model_gen_seconds_%dranks%s %.3f s\n", P, tag, T
      printf "bench mpi_model_efficiency_%dranks%s %.0f %%\n", P, tag, 100 * (n * t / (P - 1)) / T }'
  done
done
echo "# load after measuring: $(cut -d' ' -f1-3 /proc/loadavg)"
