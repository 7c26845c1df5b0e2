#!/usr/bin/env python3
"""Pole balancing with velocities with neat-python 2.0.0: the peer of build/bin/pole (bench/bench_pole.sh).

    python3 pole_neat_python.py single|double FIRST_SEED LAST_SEED [MAX_GENS]   (default 300)
    python3 pole_neat_python.py physics single|double STEPS   the state after STEPS control steps at
                                                              output 0.55, as `pole --physics STEPS`

The same physics as examples/pole.c, line for line: Wieland's cart with one or two poles (cart 1 kg,
poles 1 m / 0.1 m long (half-lengths 0.5 / 0.05 m), 0.1 / 0.01 kg, hinge friction 2e-6,
g = 9.8 m/s^2), RK4 with 0.01 s steps, two per 0.02 s control step, force 10 N * (2y - 1),
the long pole starting at 0.07 rad, failure at |x| > 2.4 m or a pole beyond 36 degrees, success at
100,000 steps; inputs x/4.8, x'/2, theta/0.52, theta'/2 per pole; fitness = steps balanced.
"evaluations" = the genomes evaluated up to and including the first solver (as
build/bin/pole's "evaluations"); "generation_evals" = every genome of the generations up to and
including the solver's.

neat-python's settings: Stanley & Miikkulainen's appendix values wherever neat-python has the
setting (population 150, weight mutation 0.8 with 0.1 replacement, add node 0.03, add connection
0.05, no deletions, stagnation 15, the best 20 % reproduce, one elite per species, weights within
+-8, feed-forward networks with all inputs connected to the output), neat-python's own
distance (compatibility_disjoint_coefficient 1.0, compatibility_weight_coefficient 0.4, threshold
3.0), its Gaussian perturbation (weight_mutate_power 0.5, its example value) and its sigmoid
1/(1+e^(-5z)) (Stanley 4.9); node biases evolve as neat-python does.

Prints one JSON line per seed ({"task":..,"seed":S,"solved":..,"generations":G,"evaluations":E}),
then "neat-python pole TASK: solved K of N, mean evaluations M, median D" (unsolved seeds count
with the evaluations they used)."""
import json
import math
import os
import random
import statistics
import sys
import tempfile

import neat

CONFIG = """
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e12
pop_size              = 150
reset_on_extinction   = True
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
bias_max_value          = 8.0
bias_min_value          = -8.0
bias_mutate_power       = 0.5
bias_mutate_rate        = 0.7
bias_replace_rate       = 0.1
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient   = 0.4
conn_add_prob           = 0.05
conn_delete_prob        = 0.0
enabled_default         = True
enabled_mutate_rate     = 0.0
feed_forward            = True
initial_connection      = full_direct
node_add_prob           = 0.03
node_delete_prob        = 0.0
num_hidden              = 0
num_inputs              = NUM_INPUTS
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
weight_max_value        = 8
weight_min_value        = -8
weight_mutate_power     = 0.5
weight_mutate_rate      = 0.8
weight_replace_rate     = 0.1

[DefaultSpeciesSet]
compatibility_threshold = 3.0

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = 15
species_elitism      = 1

[DefaultReproduction]
elitism            = 1
survival_threshold = 0.2
"""

MUP = 0.000002
GRAVITY = -9.8
MASSCART = 1.0
MASSPOLE_1 = 0.1
MASSPOLE_2 = 0.01
LENGTH_1 = 0.5
LENGTH_2 = 0.05
FORCE_MAG = 10.0
TAU = 0.01
FAIL_ANGLE = 0.628329
MAX_STEPS = 100000


def derivs(poles, action, st):
    force = (action - 0.5) * FORCE_MAG * 2.0
    ct1, st1 = math.cos(st[2]), math.sin(st[2])
    gst1 = GRAVITY * st1
    ml1 = LENGTH_1 * MASSPOLE_1
    t1 = MUP * st[3] / ml1
    fi1 = ml1 * st[3] * st[3] * st1 + 0.75 * MASSPOLE_1 * ct1 * (t1 + gst1)
    mi1 = MASSPOLE_1 * (1.0 - 0.75 * ct1 * ct1)
    if poles == 2:
        ct2, st2 = math.cos(st[4]), math.sin(st[4])
        gst2 = GRAVITY * st2
        ml2 = LENGTH_2 * MASSPOLE_2
        t2 = MUP * st[5] / ml2
        fi2 = ml2 * st[5] * st[5] * st2 + 0.75 * MASSPOLE_2 * ct2 * (t2 + gst2)
        mi2 = MASSPOLE_2 * (1.0 - 0.75 * ct2 * ct2)
        xacc = (force + fi1 + fi2) / (mi1 + mi2 + MASSCART)
        return (st[1], xacc, st[3], -0.75 * (xacc * ct1 + gst1 + t1) / LENGTH_1,
                st[5], -0.75 * (xacc * ct2 + gst2 + t2) / LENGTH_2)
    xacc = (force + fi1) / (mi1 + MASSCART)
    return (st[1], xacc, st[3], -0.75 * (xacc * ct1 + gst1 + t1) / LENGTH_1, st[5], 0.0)


def rk4(poles, action, y):
    k1 = derivs(poles, action, y)
    k2 = derivs(poles, action, [y[i] + 0.5 * TAU * k1[i] for i in range(6)])
    k3 = derivs(poles, action, [y[i] + 0.5 * TAU * k2[i] for i in range(6)])
    k4 = derivs(poles, action, [y[i] + TAU * k3[i] for i in range(6)])
    return [y[i] + TAU / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) for i in range(6)]


def balance(net, poles):
    s = [0.0, 0.0, 0.07, 0.0, 0.0, 0.0]
    steps = 0
    while steps < MAX_STEPS:
        inp = [s[0] / 4.8, s[1] / 2.0, s[2] / 0.52, s[3] / 2.0]
        if poles == 2:
            inp += [s[4] / 0.52, s[5] / 2.0]
        y = net.activate(inp)[0]
        s = rk4(poles, y, s)
        s = rk4(poles, y, s)
        if (s[0] < -2.4 or s[0] > 2.4 or s[2] < -FAIL_ANGLE or s[2] > FAIL_ANGLE or
                (poles == 2 and (s[4] < -FAIL_ANGLE or s[4] > FAIL_ANGLE))):
            break
        steps += 1
    return steps


class Solved(Exception):
    pass


def make_config(poles):
    # a fresh Config per run: neat-python keeps its node and innovation counters in it
    fd, path = tempfile.mkstemp(suffix=".cfg")
    with os.fdopen(fd, "w") as f:
        f.write(CONFIG.replace("NUM_INPUTS", str(2 * poles + 2)))
    cfg = neat.Config(neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet,
                      neat.DefaultStagnation, path)
    os.unlink(path)
    return cfg


def run(seed, poles, max_gens):
    random.seed(seed)
    cfg = make_config(poles)
    pop = neat.Population(cfg)
    state = {"gens": 0, "evals": 0, "to_solver": 0}

    def eval_genomes(genomes, config):
        state["gens"] += 1
        solved = False
        for _, g in genomes:
            state["evals"] += 1
            if solved:          # counted in generation_evals, as build/bin/pole counts the rest of the generation
                g.fitness = 0.0
                continue
            state["to_solver"] += 1
            g.fitness = float(balance(neat.nn.FeedForwardNetwork.create(g, config), poles))
            solved = g.fitness >= MAX_STEPS
        if solved:
            raise Solved()

    try:
        pop.run(eval_genomes, max_gens)
    except Solved:
        return True, state["gens"], state["to_solver"], state["evals"]
    return False, state["gens"], state["to_solver"], state["evals"]


def main():
    if sys.argv[1] == "physics":
        poles = {"single": 1, "double": 2}[sys.argv[2]]
        s = [0.0, 0.0, 0.07, 0.0, 0.0, 0.0]
        for _ in range(int(sys.argv[3])):
            s = rk4(poles, 0.55, s)
            s = rk4(poles, 0.55, s)
        print(" ".join("%.17g" % v for v in s))
        return
    task = sys.argv[1]
    poles = {"single": 1, "double": 2}[task]
    first, last = int(sys.argv[2]), int(sys.argv[3])
    max_gens = int(sys.argv[4]) if len(sys.argv) > 4 else 300
    evals, solved = [], 0
    for s in range(first, last + 1):
        ok, g, e, full = run(s, poles, max_gens)
        solved += ok
        evals.append(e)
        print(json.dumps({"task": task, "seed": s, "solved": ok, "generations": g, "evaluations": e,
                          "generation_evals": full}), flush=True)
    print("neat-python pole %s: solved %d of %d, mean evaluations %.0f, median %g" %
          (task, solved, len(evals), statistics.mean(evals), statistics.median(evals)))


if __name__ == "__main__":
    main()
