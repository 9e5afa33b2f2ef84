#!/usr/bin/env bash
# posicast-cli latency beside cyclictest (Debian package rt-tests) at 1 kHz, SCHED_FIFO and SCHED_OTHER,
# idle and under two niced busy loops, one after the other; prints one table row per run and, per pair,
# posicast's p99 over cyclictest's (docs/engine.md "Checking a PC").
# Usage: scripts/measure_latency.sh [SECONDS per run, default 60] [path to posicast-cli]
#        [loads, default "idle busy"] [policies, default "fifo other"]
# e.g. `scripts/measure_latency.sh 600 build/release/bin/posicast-cli busy fifo`: the 10-minute pair alone.
set -euo pipefail
seconds=${1:-60}
cli=${2:-build/release/bin/posicast-cli}
loads_to_run=${3:-idle busy}
policies_to_run=${4:-fifo other}
command -v cyclictest >/dev/null || { echo "cyclictest not found: apt-get install rt-tests" >&2; exit 1; }

# p50/p99/p99.9/max [us] and wake-ups later than one period from cyclictest's 1-us histogram.
cyclic_row() {
    python3 -c '
import sys
counts = {}; overflow = 0; maximum = 0
for line in sys.stdin:
    if line.startswith("# Histogram Overflows:"):
        overflow = int(line.split()[-1])
    elif line.startswith("# Max Latencies:"):
        maximum = int(line.split()[-1])
    elif line[:1].isdigit():
        us, n = line.split()[:2]
        counts[int(us)] = int(n)
n = sum(counts.values()) + overflow
def q(p):
    rank, seen = -(-int(p * n * 1000) // 1000), 0
    for us in sorted(counts):
        seen += counts[us]
        if seen >= rank: return us
    return maximum
late = sum(c for us, c in counts.items() if us >= 1000) + overflow
print(f"{q(0.5)} | {q(0.99)} | {q(0.999)} | {maximum} | {late}")'
}

posicast_row() {
    python3 -c '
import json, sys
d = json.load(sys.stdin)
values = [str(round(d["lateness"][k] * 1e6)) for k in ("p50S", "p99S", "p999S", "maxS")]
print(" | ".join(values + [str(int(d["missedDeadlines"]))]))'
}

loads=()
start_load() { for _ in 1 2; do nice -n 19 sh -c 'while :; do :; done' & loads+=($!); done; }
stop_load() { for p in "${loads[@]}"; do kill "$p"; done; loads=(); }
trap 'stop_load 2>/dev/null || true' EXIT

echo "| load | policy | tool | p50 [us] | p99 [us] | p99.9 [us] | max [us] | later than 1 period | p99 / cyclictest's |"
echo "|---|---|---|---|---|---|---|---|---|"
for load in $loads_to_run; do
    [[ $load == busy ]] && start_load
    for policy in $policies_to_run; do
        if [[ $policy == fifo ]]; then
            c=$(cyclictest -m -t1 -p80 --policy=fifo -i1000 -D"$seconds" -q -h20000 | cyclic_row)
        else
            c=$(nice -n -20 cyclictest -m -t1 -p0 --policy=other -i1000 -D"$seconds" -q -h20000 | cyclic_row)
        fi
        echo "| $load | $policy | cyclictest | $c | |"
        p=$("$cli" latency --rate 1000 --duration "$seconds" --policy "$policy" --json | posicast_row)
        ratio=$(python3 -c 'import sys; a, b = (float(x.split("|")[1]) for x in sys.argv[1:]); print(f"{a / b:.2f}" if b else "-")' "$p" "$c")
        echo "| $load | $policy | posicast-cli latency | $p | $ratio |"
    done
    [[ $load == busy ]] && stop_load
done
