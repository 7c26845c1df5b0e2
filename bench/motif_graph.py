#!/usr/bin/env python3
"""Writes a seeded random simple digraph as an edge list: motif_graph.py NODES EDGES SEED OUT."""
import random, sys
n, m, seed, out = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
rng = random.Random(seed)
edges = set()
while len(edges) < m:
    a, b = rng.randrange(n), rng.randrange(n)
    if a != b:
        edges.add((a, b))
with open(out, "w") as f:
    f.write("%d\n" % n)
    for a, b in sorted(edges):
        f.write("%d %d\n" % (a, b))
