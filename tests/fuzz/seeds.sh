#!/bin/sh
# Seed corpora for the fuzz targets, made from the shipped files: tests/fuzz/seeds.sh OUT BIN
#   genome, champion, trial_config  data/champions/v6/*.json (and each champion's genome alone)
#   neat_config, trial_config       data/configs/*.json
#   checkpoint                      checkpoints evolve (BIN/evolve) writes from data/configs/paper.json
#                                   with populations of 2 and 4, and their populations alone (the
#                                   shipped runs' checkpoints, megabytes each, are larger than an
#                                   input may be)
#   edges                           each champion's network as an edge list
#   morph_name                      the morphologies the champions record, and a few more
set -e
out=$1
bin=$2
rm -rf "$out"
for t in genome champion neat_config trial_config checkpoint edges morph_name; do mkdir -p "$out/$t"; done
for f in data/champions/v6/*.json; do
    n=$(basename "$f" .json)
    cp "$f" "$out/champion/$n.json"
    cp "$f" "$out/genome/$n.json"
    cp "$f" "$out/trial_config/$n.json"
done
for f in data/configs/*.json; do
    n=$(basename "$f" .json)
    cp "$f" "$out/neat_config/$n.json"
    cp "$f" "$out/trial_config/config-$n.json"
done
python3 - "$out" data/champions/v6/*.json <<'PY'
import json, sys
out = sys.argv[1]
names = {"female-p50", "male-p50", "female-p5", "male-p95", "male-h50-w50-b50", "female-h5-w95-b50", "male-p12.5"}
for path in sys.argv[2:]:
    doc = json.load(open(path))
    name = path.rsplit("/", 1)[-1][:-5]
    g = doc["genome"]
    json.dump(g, open("%s/genome/%s-genome.json" % (out, name), "w"))
    markers = [n["marker"] for n in g["nodes"]]
    index = {m: i for i, m in enumerate(markers)}
    with open("%s/edges/%s.edges" % (out, name), "w") as f:
        f.write("%d\n" % len(markers))
        for c in g["conns"]:
            f.write("%d %d\n" % (index[c["from"]], index[c["to"]]))
    names.add(doc.get("provenance", {}).get("morph", "female-p50"))
for k, n in enumerate(sorted(names)):
    open("%s/morph_name/%d" % (out, k), "w").write(n)
open("%s/edges/small.edges" % out, "w").write("4\n0 1\n1 2\n2 0\n2 3\n3 3\n")
PY
tmp=$(mktemp -d)
for pop in 2 4; do   # small populations: an input may be 64 KiB (tests/fuzz/run.sh), a population of 8 is 77 KB
    "$bin/evolve" --config data/configs/paper.json --pop $pop --gens 2 --trial-seconds 0.2 --harness-gens 1 --threads 1 \
        --quiet --out "$tmp/run$pop"
    cp "$tmp/run$pop/checkpoint.json" "$out/checkpoint/evolve-pop$pop.json"
    python3 - "$tmp/run$pop/checkpoint.json" "$out/checkpoint/population-pop$pop.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))   # floats read and written by repr: the same doubles
open(sys.argv[2], "w").write(json.dumps(doc["population"], separators=(",", ":")))
PY
done
rm -rf "$tmp"
