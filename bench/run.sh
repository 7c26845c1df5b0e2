#!/usr/bin/env bash
# make bench: runs every bench/bench_*.sh. Each prints lines `bench <name> <value> <unit>`, followed by
# `vs <peer> <ratio>x` where a peer was measured in the same run. Peers (neat-python 2.0.0, mujoco,
# igraph) are installed into a throw-away venv under the build folder.
set -euo pipefail
BUILD=${1:-build}
export NB_BUILD=$BUILD
VENV=$BUILD/bench-venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q --disable-pip-version-check 'neat-python==2.0.0' mujoco igraph numpy >/dev/null
fi
export NB_PY=$VENV/bin/python
status=0
for b in bench/bench_*.sh; do
  [ -e "$b" ] || continue
  bash "$b" || { echo "bench $(basename "$b" .sh) FAILED"; status=1; }
done
exit $status
