#!/usr/bin/env bash
# Builds the core layers and their tests with AddressSanitizer and UndefinedBehaviorSanitizer (preset
# "sanitize") and runs them. Any finding fails its test (docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize
export QT_QPA_PLATFORM=offscreen
ctest --preset sanitize --output-on-failure "$@"
