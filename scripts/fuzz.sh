#!/usr/bin/env bash
# Builds the libFuzzer harnesses (preset "fuzz": clang, ASan + UBSan) and runs each for SECONDS (default 5)
# on a scratch copy of its seed corpus in fuzz/corpus/NAME (the checked-in seeds are never changed).
# Long runs: bash scripts/fuzz.sh 1800 (docs/reliability.md). JOBS harnesses run at the same time.
# Exits non-zero if a harness finds a crash; its reproducer is left in build/fuzz/findings/NAME/.
# FUZZ_SEED fixes libFuzzer's random seed (the suite uses 1, so that its short run is repeatable).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-5}"
parallel="${JOBS:-1}"
seed_option=()
if [ -n "${FUZZ_SEED:-}" ]; then
    seed_option=(-seed="$FUZZ_SEED")
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

harnesses=(serial_decoder experiment_reader rig_reader qft_design_reader session_reader)
harnesses+=(cli_options)   # posicast-cli's option parsing, under --check
harnesses+=(session_structure)
run_one() {
    local name="$1"
    local work="build/fuzz/findings/$name"
    rm -rf "$work" && mkdir -p "$work/corpus"
    # New inputs go to the scratch corpus (first directory); the seeds are read from the second.
    if ! nice -n 19 "build/fuzz/fuzz/fuzz_$name" -max_total_time="$seconds" "${seed_option[@]}" -timeout=120 -rss_limit_mb=2048 \
            -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "fuzz/corpus/$name" \
            >"$work/log.txt" 2>&1; then
        echo "fuzz_$name: FAILED (see $work/log.txt)"
        tail -n 40 "$work/log.txt"
        return 1
    fi
    echo "fuzz_$name: $(grep -E '^stat::number_of_executed_units' "$work/log.txt" | awk '{print $2}') runs in $seconds s, \
coverage $(grep -oE 'cov: [0-9]+' "$work/log.txt" | tail -n 1), corpus $(ls "$work/corpus" | wc -l) new inputs"
}

status=0
pids=()
for name in "${harnesses[@]}"; do
    if [ "$parallel" -gt 1 ]; then
        run_one "$name" & pids+=($!)
    else
        run_one "$name" || status=1
    fi
done
for pid in "${pids[@]}"; do
    wait "$pid" || status=1
done
exit "$status"
