#!/bin/sh
# Runs every fuzz target for SECONDS each: tests/fuzz/run.sh BIN SEEDS WORK SECONDS [TARGET...]
# Each target reads its seeds (SEEDS/<t>, from the shipped files) and the committed corpus
# (tests/fuzz/corpus/<t>: every crash found so far, and inputs worth keeping) and adds what it
# finds to WORK/corpus/<t>; a crash, a leak or a failed check is written to WORK/crashes/<t>/ (copy
# it into tests/fuzz/corpus/<t>/ and fix it: `make test` replays that folder). Prints one line per
# target: seconds run, executions, executions per second, coverage (libFuzzer's cov: edges and ft:
# features), corpus size, crashes. Exit status 1 if any target crashed.
bin=$1 seeds=$2 work=$3 secs=$4
shift 4
targets=${*:-"genome champion neat_config trial_config checkpoint edges morph_name"}
status=0
mkdir -p "$work/logs"
printf '%-13s %7s %10s %8s %6s %7s %6s %s\n' target seconds execs exec/s cov ft corpus crashes | tee "$work/summary.txt"
for t in $targets; do
    mkdir -p "$work/corpus/$t" "$work/crashes/$t" "tests/fuzz/corpus/$t"
    dict=tests/fuzz/json.dict
    [ "$t" = edges ] && dict=
    [ "$t" = morph_name ] && dict=tests/fuzz/morph.dict
    log="$work/logs/$t.log"
    start=$(date +%s)
    "$bin/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        ${dict:+-dict=$dict} -artifact_prefix="$work/crashes/$t/" "$work/corpus/$t" "$seeds/$t" "tests/fuzz/corpus/$t" \
        > "$log" 2>&1
    rc=$?
    ran=$(( $(date +%s) - start ))
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    corp=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)   # libFuzzer's corpus (the folder also keeps replaced inputs)
    crashes=$(ls "$work/crashes/$t" | wc -l)
    printf '%-13s %7s %10s %8s %6s %7s %6s %s\n' "$t" "$ran" "${execs:-?}" "${eps:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" \
        "$crashes$( [ $rc -ne 0 ] && echo " (exit $rc: see $log)")" | tee -a "$work/summary.txt"
    if [ $rc -ne 0 ] || [ "$crashes" -ne 0 ]; then status=1; fi
done
exit $status
