#!/usr/bin/env bash
# N runs of `posicast-cli run --rig serial:PATH` over posicast-rigd beside two niced busy loops; counts the
# runs that end without a fault (a false silence fault is what this looks for). Prints "K of N clean".
# Usage: scripts/serial_runs_under_load.sh [N, default 20] [seconds per run, default 3] [build dir]
set -euo pipefail
runs=${1:-20}
seconds=${2:-3}
bin=${3:-build/release}/bin
dir=$(mktemp -d)
loads=()
cleanup() {
    for p in "${loads[@]}"; do kill "$p" 2>/dev/null || true; done
    [[ -n ${rigd:-} ]] && kill "$rigd" 2>/dev/null || true
    rm -rf "$dir"
}
trap cleanup EXIT
for _ in 1 2; do nice -n 19 sh -c 'while :; do :; done' & loads+=($!); done
"$bin/posicast-rigd" --rig arm --link "$dir/arm" > "$dir/rigd.log" & rigd=$!
for _ in $(seq 50); do [[ -e $dir/arm ]] && break; sleep 0.1; done
clean=0
for k in $(seq "$runs"); do
    logged=$(wc -l < "$dir/rigd.log")
    if "$bin/posicast-cli" run --rig "serial:$dir/arm" --duration "$seconds" --json > "$dir/run.json" 2> "$dir/run.err"; then
        clean=$((clean + 1))
    else
        echo "run $k: $(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("fault"))' "$dir/run.json" 2>/dev/null || cat "$dir/run.err")"
        # What rigd saw meanwhile: its own faults and the waits the kernel held the line (docs/protocol.md §11).
        tail -n +"$((logged + 1))" "$dir/rigd.log" | grep -E 'fault|wait for the line' | sed 's/^/    /' || true
    fi
done
echo "$clean of $runs clean"
