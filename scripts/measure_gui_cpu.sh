#!/bin/bash
# The GUI's CPU cost while a simulated rig runs live (docs/gui.md "CPU use"): starts posicast under a
# private Xvfb at 1366x768 with the arm on the step program, adaptive ZV, all four plots, a 10 s window,
# waits for the run to settle, and reads user + system time of the process and of its GUI thread from
# /proc over the given seconds, in % of one core.
# Usage: scripts/measure_gui_cpu.sh [BUILD_DIR] [SECONDS] [DISPLAY_NUMBER] [extra posicast arguments]
set -euo pipefail
build=${1:-build/release}
seconds=${2:-20}
display=${3:-93}
shift $(( $# < 3 ? $# : 3 ))
config=$(mktemp -d)
mkdir -p "$config/Posicast"
printf '[plots]\nwindowS=10\n[run]\nmethod=zv\nadaptive=true\nshaperOn=true\nprogram=1\n' > "$config/Posicast/Posicast.conf"
Xvfb ":$display" -screen 0 1366x768x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$config"' EXIT
sleep 1
DISPLAY=":$display" XDG_CONFIG_HOME="$config" "$build/bin/posicast" "$@" >/dev/null 2>&1 &
app=$!
sleep 6
hz=$(getconf CLK_TCK)
cpu() { awk '{print $14 + $15}' "$1"; }
p0=$(cpu /proc/$app/stat); g0=$(cpu /proc/$app/task/$app/stat)
sleep "$seconds"
p1=$(cpu /proc/$app/stat); g1=$(cpu /proc/$app/task/$app/stat)
kill $app
awk -v p=$((p1 - p0)) -v g=$((g1 - g0)) -v hz="$hz" -v s="$seconds" -v load="$(cut -d' ' -f1 /proc/loadavg)" \
    'BEGIN { printf "process %.1f %% of a core, GUI thread %.1f %%, load average %s\n", 100 * p / hz / s, 100 * g / hz / s, load }'
