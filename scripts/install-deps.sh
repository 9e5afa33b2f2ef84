#!/usr/bin/env bash
# Installs the Debian 12 packages Posicast builds and tests with; a no-op when they are all there.
# Uses sudo when not run as root.
set -euo pipefail

packages=(
    cmake ninja-build g++ ccache pkg-config
    qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-serialport-dev qt6-svg-dev
    qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6sql6-sqlite
    libeigen3-dev libfftw3-dev libsqlite3-dev libmuparser-dev libnlopt-dev libglpk-dev libbenchmark-dev
    libpq-dev postgresql
    xvfb xauth
    clang libclang-rt-14-dev
    gcc-avr avr-libc arduino-core-avr
    simavr libsimavr-dev libsimavrparts1 libelf-dev
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
    as_root=(sudo)
fi
echo "Installing: ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
