"""neat-python 2.0.0 side of bench/bench_neat.sh (run with $NB_PY).

  neat_bench.py advance          median ms of one generation of bookkeeping (reproduce + speciate)
                                 at population 512, genomes grown to ~40 neurons / ~150 connections,
                                 ~10 species (threshold tuned once before timing)
  neat_bench.py step NET.json    median ns of RecurrentNetwork.activate on the 30-neuron /
                                 100-connection network that `neat_bench step NET.json` wrote
Prints the figure alone on stdout; details on stderr.
"""
import json
import os
import random
import statistics
import sys
import tempfile
import time

import neat
from neat.nn.recurrent import RecurrentNetwork

CONFIG = """
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e9
pop_size              = 512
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
conn_add_prob           = 0.3
conn_delete_prob        = 0.0
enabled_default         = True
enabled_mutate_rate     = 0.01
feed_forward            = False
initial_connection      = full_direct
node_add_prob           = 0.3
node_delete_prob        = 0.0
num_hidden              = 0
num_inputs              = 14
num_outputs             = 7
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
compatibility_threshold = THRESHOLD

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = 20
species_elitism      = 2

[DefaultReproduction]
elitism            = 1
survival_threshold = 0.2
"""


def make_config(threshold):
    fd, path = tempfile.mkstemp(suffix=".cfg")
    with os.fdopen(fd, "w") as f:
        f.write(CONFIG.replace("THRESHOLD", str(threshold)))
    cfg = neat.Config(neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet,
                      neat.DefaultStagnation, path)
    os.unlink(path)
    return cfg


def fitness(g):
    return 1.0 + sum(1.0 / (1.0 + 2.718281828459045 ** -c.weight) for c in g.connections.values() if c.enabled)


def sizes(pop):
    gs = list(pop.population.values())
    # neurons counted like libneatbiped: inputs + outputs + hidden (+ the 2 bias neurons there)
    nodes = statistics.mean(len(g.nodes) + 14 for g in gs)
    conns = statistics.mean(sum(1 for c in g.connections.values() if c.enabled) for g in gs)
    return nodes, conns


def advance(pop, cfg):
    for g in pop.population.values():
        g.fitness = fitness(g)
    t0 = time.thread_time()
    pop.population = pop.reproduction.reproduce(cfg, pop.species, cfg.pop_size, pop.generation)
    pop.generation += 1
    pop.species.speciate(cfg, pop.population, pop.generation)
    return time.thread_time() - t0


def bench_advance():
    random.seed(1)
    cfg = make_config(3.0)
    pop = neat.Population(cfg)
    gc = cfg.genome_config
    # grow every genome directly to ~40 neurons / ~150 connections (14 inputs + 7 outputs, fully
    # connected = 98 connections; each split adds a neuron and a connection)
    for g in pop.population.values():
        while len(g.nodes) + 14 < 40:
            g.mutate_add_node(gc)
        for _ in range(40):
            g.mutate_add_connection(gc)
        for c in g.connections.values():
            c.weight = random.gauss(0.0, 1.0)
    # tune the (fixed) threshold on fresh species sets until ~10 species, as neat-python cannot
    lo, hi, threshold = 0.0, 0.0, 3.0
    for _ in range(14):
        cfg.species_set_config.compatibility_threshold = threshold
        pop.species = neat.DefaultSpeciesSet(cfg.species_set_config, pop.reporters)
        pop.species.speciate(cfg, pop.population, pop.generation)
        n = len(pop.species.species)
        if 8 <= n <= 12:
            break
        if n > 10:
            lo = threshold
        else:
            hi = threshold
        threshold = (lo + hi) / 2 if lo and hi else threshold * (2.0 if n > 10 else 0.5)
    times = []
    for i in range(3):
        times.append(advance(pop, cfg))
        print("neat-python advance %d: %.1f ms, species %d" % (i, times[-1] * 1e3, len(pop.species.species)),
              file=sys.stderr)
    n, c = sizes(pop)
    print("neat-python genomes: %.1f neurons, %.1f connections, threshold %.3f" % (n, c, threshold), file=sys.stderr)
    print("%.3f" % (statistics.median(times) * 1e3))


def bench_step(path):
    with open(path) as f:
        g = json.load(f)
    ni, no = g["num_inputs"], g["num_outputs"]
    nodes = [n["marker"] for n in g["nodes"]]
    inputs = nodes[: 2 + ni]  # both bias neurons are fed as inputs, like libneatbiped
    outputs = nodes[2 + ni: 2 + ni + no]
    links = {n: [] for n in nodes[2 + ni:]}
    for c in g["conns"]:
        links[c["to"]].append((c["from"], c["weight"]))
    sig = neat.activations.sigmoid_activation
    evals = [(n, sig, sum, 0.0, 1.0, links[n]) for n in nodes[2 + ni:]]
    net = RecurrentNetwork(inputs, outputs, evals)
    x = [1.0, 1.0] + [0.1 * i for i in range(ni)]
    times = []
    for _ in range(5):
        steps = 20000
        t0 = time.thread_time()
        for i in range(steps):
            x[2] = float(i & 1)
            net.activate(x)
        times.append((time.thread_time() - t0) / steps)
    print("neat-python step: min %.1f ns" % (min(times) * 1e9), file=sys.stderr)
    print("%.1f" % (statistics.median(times) * 1e9))


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "advance":
        bench_advance()
    elif len(sys.argv) >= 3 and sys.argv[1] == "step":
        bench_step(sys.argv[2])
    else:
        sys.exit("usage: neat_bench.py advance | step NET.json")
