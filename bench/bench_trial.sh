#!/usr/bin/env bash
# Bench: walking trials (the cost of one generation of evolve), full harness, female-p50, 15 s trials.
set -euo pipefail
BUILD=${NB_BUILD:-build}
"$BUILD/bench/trial_bench" "${NB_TRIAL_N:-32}" "${NB_TRIAL_SECS:-15}" "${NB_TRIAL_REPS:-3}"
