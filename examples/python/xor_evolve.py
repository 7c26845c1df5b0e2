#!/usr/bin/env python3
"""Evolve a recurrent network for a task of your own with the fitness computed in Python: XOR.

    python3 examples/python/xor_evolve.py [--seed 3] [--max-gens 300] [--out winner.json]

Each pattern is evaluated from a reset state, holding the inputs for 6 synchronous cycles (the
net is recurrent); fitness (4 - sum |error|)^2. Same seed -> same run as build/bin/xor."""
import argparse
import os

import neatbiped as nb

X = ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0))
Y = (0.0, 1.0, 1.0, 0.0)


def fitness(genome):
    state = nb.Network(genome).new_state()
    err, solved = 0.0, True
    for x, y in zip(X, Y):
        state.reset()
        out = state.run(x, 6)[0]
        err += abs(out - y)
        solved &= (out > 0.5) == (y > 0.5)
    return (4.0 - err) ** 2, solved


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--max-gens", type=int, default=300)
    ap.add_argument("--out", default=None, help="save the winning genome here (JSON)")
    a = ap.parse_args()

    # the same settings as build/bin/xor: data/configs/xor.json
    cfg = nb.NeatConfig.load(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                                          "configs", "xor.json"))
    pop = nb.Population(cfg, a.seed)
    for gen in range(a.max_gens):
        winner = None
        for i, g in enumerate(pop):
            f, ok = fitness(g)
            pop.set_fitness(i, f)
            if ok and winner is None:
                winner = g.clone()  # a view would go stale at the next advance
        if winner is not None:
            print("solved in generation %d: %d nodes, %d connections" % (gen + 1, winner.num_nodes,
                                                                         winner.num_conns))
            st = nb.Network(winner).new_state()
            for x, y in zip(X, Y):
                st.reset()
                print("  %s -> %.3f (want %g)" % (x, st.run(x, 6)[0], y))
            if a.out:
                winner.save(a.out)
            return 0
        pop.advance()
        s = pop.stats()
        if gen % 10 == 0:
            print("gen %3d  best %.3f  mean %.3f  species %d" % (s.generation, s.best_fitness, s.mean_fitness,
                                                                 s.num_species))
    print("not solved in %d generations" % a.max_gens)
    return 1


if __name__ == "__main__":
    raise SystemExit(main())
