#!/usr/bin/env python3
"""Generates tests/vectors/motif_igraph.json: random directed graphs with their motif counts from
igraph (an implementation independent of lib/analysis):
  induced3/induced4       Graph.motifs_randesu(size=k), indexed by igraph isoclass (null = disconnected)
  noninduced3/noninduced4 count_subisomorphisms_vf2(pattern) / automorphisms(pattern) (VF2 matches
                          non-induced subgraphs), indexed by igraph isoclass; only for the smaller graphs
Edge lists include a few self-loops and repeated edges, which the census must drop; igraph sees the
simplified graph. Run: python3 -m venv /tmp/mv && /tmp/mv/bin/pip install igraph && /tmp/mv/bin/python tests/vectors/motif_gen.py
"""
import json, math, random
import igraph

def graph(rng, n, m, mutual_frac):
    edges = set()
    while len(edges) < m:
        a, b = rng.randrange(n), rng.randrange(n)
        if a == b: continue
        edges.add((a, b))
        if rng.random() < mutual_frac and len(edges) < m: edges.add((b, a))
    return sorted(edges)

def iso_counts(g, k):
    return [None if math.isnan(c) else int(c) for c in g.motifs_randesu(size=k)]

def noninduced(g, k):
    res = []
    for cls in range(16 if k == 3 else 218):
        p = igraph.Graph.Isoclass(k, cls, directed=True)
        if not p.is_connected(mode="weak"):
            res.append(None); continue
        res.append(g.count_subisomorphisms_vf2(p) // p.count_isomorphisms_vf2())
    return res

rng = random.Random(20240606)
specs = [("r12_30", 12, 30, 0.3, True), ("r30_110", 30, 110, 0.2, True), ("r60_250", 60, 250, 0.15, False),
         ("r100_330", 100, 330, 0.15, True), ("r150_500", 150, 500, 0.1, False)]
out = {"generator": "tests/vectors/motif_gen.py, igraph %s" % igraph.__version__, "graphs": []}
for name, n, m, mf, do_non in specs:
    edges = graph(rng, n, m, mf)
    g = igraph.Graph(n, edges, directed=True)
    listed = [list(e) for e in edges]
    # noise the census must ignore: self-loops and repeats
    for _ in range(3):
        v = rng.randrange(n); listed.insert(rng.randrange(len(listed)), [v, v])
        listed.insert(rng.randrange(len(listed)), list(edges[rng.randrange(len(edges))]))
    rec = {"name": name, "num_nodes": n, "num_edges": len(edges),
           "num_mutual": sum(1 for (a, b) in edges if a < b and (b, a) in set(edges)),
           "edges": listed, "induced3": iso_counts(g, 3), "induced4": iso_counts(g, 4)}
    if do_non:
        rec["noninduced3"] = noninduced(g, 3)
        rec["noninduced4"] = noninduced(g, 4)
    out["graphs"].append(rec)

classes = {}
for k in (3, 4):
    lst = []
    for cls in range(16 if k == 3 else 218):
        p = igraph.Graph.Isoclass(k, cls, directed=True)
        code = min(sum(1 << (perm[a] * k + perm[b]) for a, b in p.get_edgelist())
                   for perm in __import__("itertools").permutations(range(k)))
        lst.append({"isoclass": cls, "connected": p.is_connected(mode="weak"), "code": code})
    classes[str(k)] = lst
out["classes"] = classes

with open("tests/vectors/motif_igraph.json", "w") as f:
    json.dump(out, f, separators=(",", ":"))
    f.write("\n")
