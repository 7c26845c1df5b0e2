#!/usr/bin/env python3
"""Scheduling over many workers, simulated on measured trials (bench_mpi.sh, issue 16).

    sched_sim.py TRIAL_LOG FROM_GEN P...

TRIAL_LOG: lines "generation individual expected_s worker_s simulated_s" that evolve --mpi writes
with NB_EVOLVE_TRIAL_LOG set (expected_s: the simulated length longest-expected-first predicted;
worker_s: the trial's measured time on its worker). A trial's cost is taken as its simulated
length (simulated_s: physics steps are most of a trial's time, and, unlike worker_s on a shared
machine, it does not carry other processes' preemptions). For each worker count P, each generation's
trials are dealt greedily (the next job to the first free worker, as evolve --mpi does) in index
order, in longest-expected-first order, and in the order of the true times (the oracle), and the
generation ends with its last trial; "auto" is evolve --mpi's default (longest-expected-first when
a worker gets fewer than 16 trials, else index order). Generations before FROM_GEN are left out
(while the harness fades, durations change too fast to predict). Prints `bench` lines: the
makespans summed over generations relative to the lower bound max(total / P, longest trial)
(1.00 = perfect)."""
import heapq
import sys
from collections import defaultdict


def makespan(times, p):
    free = [0.0] * p
    for t in times:
        heapq.heappush(free, heapq.heappop(free) + t)
    return max(free)


def main():
    gens = defaultdict(list)
    with open(sys.argv[1]) as f:
        for line in f:
            g, i, exp, _w, sim = line.split()[:5]
            if int(g) < int(sys.argv[2]):
                continue
            gens[int(g)].append((int(i), float(exp), float(sim) + 0.07))   # + one tick: a trial costs at least that
    for p in [int(a) for a in sys.argv[3:]]:
        tot = {"index": 0.0, "longest": 0.0, "auto": 0.0, "oracle": 0.0}
        bound = 0.0
        for jobs in gens.values():
            w = {i: t for i, _, t in jobs}
            bound += max(sum(w.values()) / p, max(w.values()))
            tot["index"] += makespan([w[i] for i in sorted(w)], p)
            tot["longest"] += makespan([t for _, _, t in sorted(jobs, key=lambda j: (-j[1], j[0]))], p)
            tot["oracle"] += makespan(sorted(w.values(), reverse=True), p)
            tot["auto"] += makespan([t for _, _, t in sorted(jobs, key=lambda j: (-j[1], j[0]))], p) \
                if len(jobs) < 16 * p else makespan([w[i] for i in sorted(w)], p)
        for k in ("index", "longest", "auto", "oracle"):
            print("bench mpi_sched_%dworkers_%s %.3f x_bound" % (p, k, tot[k] / bound))
        print("vs index_order %.2fx" % (tot["index"] / tot["auto"]))


if __name__ == "__main__":
    main()
