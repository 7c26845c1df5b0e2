#!/usr/bin/env python3
"""XOR with neat-python 2.0.0 (the peer of README's XOR figure): its own example XOR config
(population 150, feed-forward, sigmoid), solved when all four outputs round to their targets, the
same criterion as build/bin/xor; at most 300 generations per seed.

    python3 xor_neat_python.py [FIRST_SEED LAST_SEED]   (default 1 10)

Prints one JSON line per seed ({"seed":S,"solved":..,"generations":G,"evaluations":E,"to_solver":T}),
then a summary
line "neat-python xor: solved K of N, median generations M, mean evaluations E" (unsolved seeds
count as 300 generations and the genomes they evaluated). "evaluations" counts every genome of
every generation up to and including the solving one, "to_solver" those up to and including the
first solver, as build/bin/xor's fields."""
import json
import os
import random
import statistics
import sys
import tempfile

import neat

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from neat_bench import CONFIG as BASE_CONFIG  # noqa: E402

# neat_bench.py's neat-python settings, with neat-python's example XOR values where they differ
XOR_VALUES = {
    "pop_size": "150", "conn_add_prob": "0.5", "conn_delete_prob": "0.5", "feed_forward": "True",
    "node_add_prob": "0.2", "node_delete_prob": "0.2", "num_inputs": "2", "num_outputs": "1",
    "compatibility_threshold": "3.0", "elitism": "2",
}


def config_text():
    out = []
    for line in BASE_CONFIG.splitlines():
        key = line.split("=")[0].strip()
        out.append("%s = %s" % (key, XOR_VALUES[key]) if "=" in line and key in XOR_VALUES else line)
    return "\n".join(out) + "\n"


CASES = [((0.0, 0.0), 0.0), ((0.0, 1.0), 1.0), ((1.0, 0.0), 1.0), ((1.0, 1.0), 0.0)]
MAX_GENS = 300


class Solved(Exception):
    pass


def run(seed, cfg):
    random.seed(seed)
    pop = neat.Population(cfg)
    gen = [0, 0, 0]

    def eval_genomes(genomes, config):
        gen[0] += 1
        gen[1] += len(genomes)
        solved = False
        for _, g in genomes:
            if not solved:
                gen[2] += 1
            net = neat.nn.FeedForwardNetwork.create(g, config)
            err, ok = 0.0, True
            for x, y in CASES:
                o = net.activate(x)[0]
                err += abs(o - y)
                ok = ok and (o >= 0.5) == (y >= 0.5)
            g.fitness = (4.0 - err) ** 2
            solved = solved or ok
        if solved:
            raise Solved()

    try:
        pop.run(eval_genomes, MAX_GENS)
    except Solved:
        return True, gen[0], gen[1], gen[2]
    return False, MAX_GENS, gen[1], gen[1]


def make_config():
    # a fresh Config per run: neat-python keeps its node and innovation counters in it, so a
    # shared one would make each seed's run depend on the seeds before it
    fd, path = tempfile.mkstemp(suffix=".cfg")
    with os.fdopen(fd, "w") as f:
        f.write(config_text())
    cfg = neat.Config(neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet,
                      neat.DefaultStagnation, path)
    os.unlink(path)
    return cfg


def main():
    first, last = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) >= 3 else (1, 10)
    gens, evals, solved = [], [], 0
    for s in range(first, last + 1):
        ok, g, e, t = run(s, make_config())
        solved += ok
        gens.append(g)
        evals.append(e)
        print(json.dumps({"seed": s, "solved": ok, "generations": g, "evaluations": e, "to_solver": t}), flush=True)
    print("neat-python xor: solved %d of %d, median generations %g, mean evaluations %.0f" %
          (solved, len(gens), statistics.median(gens), statistics.mean(evals)))


if __name__ == "__main__":
    main()
