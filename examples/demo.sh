#!/usr/bin/env bash
# make demo: a short evolution of the default morphology (13 s on 2 cores here, once built),
# then a replay of its champion and of the shipped walkers under data/champions/, and the viewer
# pages (replay --html) of the demo's champion and of one shipped walker.
set -euo pipefail
BUILD=${1:-build}
OUT=$BUILD/demo-run
rm -rf "$OUT"
echo "== evolve: female-p50, population 96, 12 generations, 8 s trials, harness fading over 10 generations"
"$BUILD/bin/evolve" --morph female-p50 --pop 96 --gens 12 --trial-seconds 8 --harness-gens 10 --seed 1 --out "$OUT"
echo "== replay of the demo's champion (harness off)"
"$BUILD/bin/replay" "$OUT/champion.json" --morph female-p50 --seconds 8 --html "$OUT/demo.html"
WALKER=data/champions/female-p50.json
[ -f "$WALKER" ] || WALKER=data/champions/v6/female-p50.json   # no walker shipped yet: the v6 shuffler
shopt -s nullglob
for c in data/champions/*.json data/champions/v6/*.json; do
  # a champion file carries its morphology and trial settings; replay uses them
  echo "== replay of the shipped walker $c (harness off)"
  if [ "$c" = "$WALKER" ]; then "$BUILD/bin/replay" "$c" --html "$OUT/walker.html"; else "$BUILD/bin/replay" "$c"; fi
done
if [ -f "$OUT/walker.html" ]; then
  echo "== to watch the walks, open $OUT/walker.html (the shipped $WALKER) in a web browser; the demo's champion: $OUT/demo.html"
else
  echo "== to watch the demo's champion walk, open $OUT/demo.html in a web browser"
fi
