#!/usr/bin/env bash
# Full motif test (sizes 3 and 4, induced counts, 1,000 random networks) on a seeded 60-node /
# 250-edge random digraph, ours against igraph (motifs_randesu + rewire) on the same graph in the same run.
#   motif_full_60n250e         ours with igraph's null: in/out degree kept, mutual edges not,
#                              10 switch attempts per edge (igraph rewire's default), one thread
#                              (igraph's loop is single-threaded, so the ratio compares like with like)
#   motif_full_60n250e_degree100  the same at 100 switch attempts per edge (mfinder's amount of
#                              switching), one thread, against igraph rewire at 100 trials per edge
#   motif_full_60n250e_allcores   the first figure on all cores (no peer: igraph has no parallel loop)
#   motif_full_60n250e_mutual100  ours with the mfinder-like null (mutual edges kept too, 100 per
#                              edge); igraph has no such null, so no peer line
set -euo pipefail
B=${NB_BUILD:-build}
PY=${NB_PY:-python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 bench/motif_graph.py 60 250 6 "$tmp/g.txt"
secs() { awk '/^seconds/ {print $2}'; }
ours=$("$B/bench/motif_bench" "$tmp/g.txt" --null degree --switches 10 --random 1000 --reps 3 --threads 1 | secs)
allc=$("$B/bench/motif_bench" "$tmp/g.txt" --null degree --switches 10 --random 1000 --reps 3 | secs)
mutual=$("$B/bench/motif_bench" "$tmp/g.txt" --null mutual --switches 100 --random 1000 --reps 3 | secs)
ig=$("$PY" bench/motif_igraph.py "$tmp/g.txt" 1000 10 | secs)
echo "bench motif_full_60n250e $ours s"
echo "vs igraph $(awk -v a="$ig" -v b="$ours" 'BEGIN {printf "%.1f", a / b}')x"
ig100=$("$PY" bench/motif_igraph.py "$tmp/g.txt" 1000 100 | secs)
ours100=$("$B/bench/motif_bench" "$tmp/g.txt" --null degree --switches 100 --random 1000 --reps 3 --threads 1 | secs)
echo "bench motif_full_60n250e_degree100 $ours100 s"
echo "vs igraph $(awk -v a="$ig100" -v b="$ours100" 'BEGIN {printf "%.1f", a / b}')x"
echo "bench motif_full_60n250e_allcores $allc s"
echo "bench motif_full_60n250e_mutual100 $mutual s"
