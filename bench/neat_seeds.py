#!/usr/bin/env python3
"""Summary of per-seed JSON lines ({"solved":..,"evaluations":E,...}; other lines ignored) read from stdin:

    neat_seeds.py NAME [KEY]  (KEY: the field counted, default "evaluations") prints "NAME: solved K of N, mean evaluations M, median D, worst W" on stderr
                            and "K N M D W" on stdout (unsolved seeds count with the evaluations they used)
Used by bench/bench_pole.sh for both sides."""
import json
import statistics
import sys

rows = [json.loads(line) for line in sys.stdin if line.lstrip().startswith("{")]
if not rows:
    sys.exit("neat_seeds.py: no result lines")
key = sys.argv[2] if len(sys.argv) > 2 else "evaluations"
ev = [r[key] for r in rows]
k = sum(1 for r in rows if r["solved"])
m, d, w = statistics.mean(ev), statistics.median(ev), max(ev)
print("%s: solved %d of %d, mean evaluations %.0f, median %g, worst %d" % (sys.argv[1], k, len(rows), m, d, w), file=sys.stderr)
print("%d %d %.0f %g %d" % (k, len(rows), m, d, w))
