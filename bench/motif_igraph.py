#!/usr/bin/env python3
"""igraph's full motif test on an edge-list file: N times (copy, rewire(n = K * edges), motifs_randesu
for sizes 3 and 4). Usage: motif_igraph.py EDGES [N] [K]; prints "seconds <s>"."""
import sys, time
import igraph

path = sys.argv[1]
N = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
K = float(sys.argv[3]) if len(sys.argv) > 3 else 10
with open(path) as f:
    n = int(f.readline())
    edges = [tuple(map(int, line.split())) for line in f if line.strip()]
g = igraph.Graph(n, edges, directed=True)
t0 = time.perf_counter()
real3, real4 = g.motifs_randesu(size=3), g.motifs_randesu(size=4)
for _ in range(N):
    r = g.copy()
    r.rewire(n=int(round(K * g.ecount())))
    r.motifs_randesu(size=3)
    r.motifs_randesu(size=4)
print("seconds %.4f" % (time.perf_counter() - t0))
