#!/usr/bin/env python3
"""Network motifs of evolved controllers (Allen & Faloutsos section V-B), from Python.

    python3 examples/python/motif_analysis.py GENOME.json... [--size 3|4] [--random 1000] [--seed 1]
                                              [--switches 100] [--null mutual|degree] [--induced]
                                              [--draw DIR]

The same analysis as build/bin/motifs (network i uses seed + i; two or more genomes are also
pooled): non-induced counts (MAVisto F1, the paper's) unless --induced, against degree-preserving
random networks; prints the motifs with p < 0.05 and, with --draw, writes each as an SVG labelled
with its p-value like the paper's Fig. 7."""
import argparse
import os

import neatbiped as nb


def caption(p, num_random):
    return "p < %g" % (1.0 / num_random) if p == 0.0 else "p = %.3g" % p


def report(title, result, draw_dir, tag):
    print(title)
    sig = result.significant(0.05)
    if not sig:
        print("  no motif with p < 0.05")
    else:
        print("  size class  code igraph        real        mean          sd        z       p")
    for s in sig:
        print("  %4d %5d %5d %6d %11.0f %11.2f %11.2f %8.2f %7.4f" % (s.size, s.class_id, s.code, s.igraph_isoclass,
                                                                    s.real, s.mean, s.sd, s.z, s.p))
        if draw_dir:
            path = os.path.join(draw_dir, "%s_s%d_c%d.svg" % (tag, s.size, s.class_id))
            with open(path, "w") as f:
                f.write(s.svg(caption(s.p, result.num_random)))
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genomes", nargs="+")
    ap.add_argument("--size", type=int, choices=(3, 4), default=0, help="one motif size (default: both)")
    ap.add_argument("--random", type=int, default=1000, help="random networks")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--switches", type=float, default=100.0, help="switch attempts per edge")
    ap.add_argument("--null", choices=("mutual", "degree"), default="mutual")
    ap.add_argument("--induced", action="store_true", help="induced counts (mfinder, igraph) instead of MAVisto F1")
    ap.add_argument("--draw", metavar="DIR", help="write the significant motifs as SVG files here")
    a = ap.parse_args()

    cfg = nb.MotifConfig(size=a.size, num_random=a.random, switches_per_edge=a.switches, null_model=a.null,
                         induced=a.induced)
    if a.draw:
        os.makedirs(a.draw, exist_ok=True)
    results = []
    for i, path in enumerate(a.genomes):
        graph = nb.Genome.load(path).digraph()
        r = nb.motif_analyze(graph, cfg, seed=a.seed + i)  # the GIL is released meanwhile
        results.append(r)
        report("%s (%d nodes, %d edges, %d mutual pairs)" % (path, graph.num_nodes, graph.num_edges,
                                                             graph.num_mutual), r, a.draw, "net%d" % i)
    if len(results) > 1:
        report("pooled over %d networks (summed counts)" % len(results), nb.motif_pool(results), a.draw, "pooled")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
