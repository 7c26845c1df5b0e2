#!/usr/bin/env python3
"""Evolution with the trials farmed out to worker processes: the pattern of an MPI engine.

    python3 examples/python/farm_evolve.py [--workers 2] [--pop 32] [--gens 4] [--seconds 2]
                                           [--morph female-p50] [--seed 1] [--check] [--out DIR]

The master holds the Population. Each generation it sends every genome as JSON text
(Genome.to_json) with its index, in a shuffled order; a worker rebuilds it (Genome.from_json), runs the trial and sends
back (index, fitness); the master reports each fitness as it arrives, in whatever order
(Population.set_fitness), then advances. Nothing but text and numbers crosses the process
boundary, and no callback: the same loop runs over MPI, e.g. with mpi4py on rank 0

    jobs = [(i, pop[i].to_json()) for i in range(len(pop))]
    for r in range(1, size): comm.send(jobs[r - 1::size - 1], dest=r)
    for r in range(1, size):
        for i, f in comm.recv(source=r): pop.set_fitness(i, f)
    pop.advance()

A run is bit-identical to a one-process run with the same seed whatever order the fitnesses
arrive in; --check runs the same evolution in this process too and compares the two populations'
checkpoints (Population.to_json) byte for byte. --out DIR saves the checkpoint and the champion."""
import argparse
import multiprocessing
import os
import random
import sys
import time

import neatbiped as nb

_worker = {}


def _init(morph_name, trial_json):
    """Once per worker process: the body and the trial settings (rebuilt from their names and JSON)."""
    _worker["morph"] = nb.Morphology.from_name(morph_name)
    _worker["trial"] = nb.TrialConfig.from_json('{"trial": %s}' % trial_json)


def _evaluate(job):
    i, genome_json, harness = job
    g = nb.Genome.from_json(genome_json)
    return i, nb.run_trial(g, _worker["morph"], _worker["trial"], harness).fitness


def evolve(a, pool=None):
    """The evolution: trials in the pool's processes, or in this process when pool is None."""
    cfg = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
    cfg.pop_size = a.pop
    tc = nb.TrialConfig()
    tc.duration_s = a.seconds
    tc.harness_gens = max(1, a.gens - 1)
    if pool is None:
        _init(a.morph, tc.to_json())
    pop = nb.Population(cfg, a.seed)
    for gen in range(a.gens):
        hs = nb.harness_strength(gen, tc.harness_gens)
        # (a config with trial.push_reseed would give each generation its own pushes: tc.for_generation(gen),
        #  sent to the workers with the jobs; this one has no pushes)
        jobs = [(i, pop[i].to_json(), hs) for i in range(len(pop))]
        if pool is not None:
            random.Random(gen).shuffle(jobs)  # any order: the fitnesses land by index
        results = pool.imap_unordered(_evaluate, jobs, chunksize=2) if pool else map(_evaluate, jobs)
        for i, f in results:
            pop.set_fitness(i, f)
        if gen > 0 and hs != nb.harness_strength(gen - 1, tc.harness_gens):
            pop.reset_stagnation()  # a new fitness function: old records must not count as stagnation
        pop.advance()
        s = pop.stats()
        if pool is not None:
            print("gen %2d  harness %.2f  best %.3f  mean %.3f  species %d" % (
                s.generation, hs, s.best_fitness, s.mean_fitness, s.num_species), flush=True)
    return pop


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--pop", type=int, default=32)
    ap.add_argument("--gens", type=int, default=4)
    ap.add_argument("--seconds", type=float, default=2.0, help="trial length")
    ap.add_argument("--morph", default="female-p50")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--check", action="store_true", help="compare with a one-process run")
    ap.add_argument("--out", default=None, help="folder for checkpoint.json and champion.json")
    a = ap.parse_args()
    if a.workers < 1 or a.pop < 2 or a.gens < 1 or not a.seconds > 0:
        ap.error("--workers >= 1, --pop >= 2, --gens >= 1 and --seconds > 0")
    nb.Morphology.from_name(a.morph)  # a bad name fails here, not in every worker

    t0 = time.time()
    tc = nb.TrialConfig()
    tc.duration_s = a.seconds
    tc.harness_gens = max(1, a.gens - 1)
    ctx = multiprocessing.get_context("spawn")  # fresh interpreters, as separate machines would be
    with ctx.Pool(a.workers, initializer=_init, initargs=(a.morph, tc.to_json())) as pool:
        pop = evolve(a, pool)
    print("%d generations of %d on %d worker processes in %.1f s" % (a.gens, a.pop, a.workers, time.time() - t0))
    if a.out:
        os.makedirs(a.out, exist_ok=True)
        pop.save(os.path.join(a.out, "checkpoint.json"))
        champion, fit = pop.best()
        champion.save(os.path.join(a.out, "champion.json"))
        print("saved %s/checkpoint.json and champion.json (fitness %.3f)" % (a.out, fit))
    if a.check:
        same = evolve(a).to_json() == pop.to_json()
        print("one-process run: %s" % ("bit-identical checkpoint" if same else "DIFFERENT checkpoint"))
        return 0 if same else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
