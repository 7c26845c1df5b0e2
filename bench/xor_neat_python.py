#!/usr/bin/env python3
"""XOR with neat-python 2.0.0 (the peer of README's XOR figure): its own example XOR config
(population 150, feed-forward, sigmoid), solved when all four outputs round to their targets, the
same criterion as build/bin/xor; at most 300 generations per seed.

    python3 xor_neat_python.py [FIRST_SEED LAST_SEED]   (default 1 10)

Prints one JSON line per seed ({"seed":S,"solved":..,"generations":G}), then a summary line
"neat-python xor: solved K of N, median generations M" (unsolved seeds count as 300)."""
import json
import os
import random
import statistics
import sys
import tempfile

import neat

CONFIG = """
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e9
pop_size              = 150
reset_on_extinction   = False
no_fitness_termination = True

[DefaultGenome]
activation_default      = sigmoid
activation_mutate_rate  = 0.0
activation_options      = sigmoid
aggregation_default     = sum
aggregation_mutate_rate = 0.0
aggregation_options     = sum
bias_init_mean          = 0.0
bias_init_stdev         = 1.0
bias_max_value          = 30.0
bias_min_value          = -30.0
bias_mutate_power       = 0.5
bias_mutate_rate        = 0.7
bias_replace_rate       = 0.1
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient   = 0.5
conn_add_prob           = 0.5
conn_delete_prob        = 0.5
enabled_default         = True
enabled_mutate_rate     = 0.01
feed_forward            = True
initial_connection      = full_direct
node_add_prob           = 0.2
node_delete_prob        = 0.2
num_hidden              = 0
num_inputs              = 2
num_outputs             = 1
response_init_mean      = 1.0
response_init_stdev     = 0.0
response_max_value      = 30.0
response_min_value      = -30.0
response_mutate_power   = 0.0
response_mutate_rate    = 0.0
response_replace_rate   = 0.0
weight_init_mean        = 0.0
weight_init_stdev       = 1.0
weight_max_value        = 30
weight_min_value        = -30
weight_mutate_power     = 0.5
weight_mutate_rate      = 0.8
weight_replace_rate     = 0.1

[DefaultSpeciesSet]
compatibility_threshold = 3.0

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = 20
species_elitism      = 2

[DefaultReproduction]
elitism            = 2
survival_threshold = 0.2
"""

CASES = [((0.0, 0.0), 0.0), ((0.0, 1.0), 1.0), ((1.0, 0.0), 1.0), ((1.0, 1.0), 0.0)]
MAX_GENS = 300


class Solved(Exception):
    pass


def run(seed, cfg):
    random.seed(seed)
    pop = neat.Population(cfg)
    gen = [0]

    def eval_genomes(genomes, config):
        gen[0] += 1
        solved = False
        for _, g in genomes:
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
        return True, gen[0]
    return False, MAX_GENS


def main():
    first, last = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) >= 3 else (1, 10)
    fd, path = tempfile.mkstemp(suffix=".cfg")
    with os.fdopen(fd, "w") as f:
        f.write(CONFIG)
    cfg = neat.Config(neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet,
                      neat.DefaultStagnation, path)
    os.unlink(path)
    gens, solved = [], 0
    for s in range(first, last + 1):
        ok, g = run(s, cfg)
        solved += ok
        gens.append(g)
        print(json.dumps({"seed": s, "solved": ok, "generations": g}), flush=True)
    print("neat-python xor: solved %d of %d, median generations %g" % (solved, len(gens), statistics.median(gens)))


if __name__ == "__main__":
    main()
