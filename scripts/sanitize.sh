#!/usr/bin/env bash
# Builds the core layers and their tests with AddressSanitizer and UndefinedBehaviorSanitizer (preset
# "sanitize") and runs them. Any finding fails its test (docs/reliability.md). Prints how long the build
# and the run took.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake --preset sanitize >/dev/null
start=$SECONDS
cmake --build --preset sanitize
built=$SECONDS
echo "sanitize: build took $(( (built - start) / 60 )) min $(( (built - start) % 60 )) s"
export QT_QPA_PLATFORM=offscreen
status=0
ctest --preset sanitize --output-on-failure "$@" || status=$?
echo "sanitize: tests took $(( (SECONDS - built) / 60 )) min $(( (SECONDS - built) % 60 )) s"
exit $status
