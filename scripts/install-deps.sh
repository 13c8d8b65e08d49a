#!/usr/bin/env bash
# Installs the Debian 12 packages TriaxCal needs to build, run and test, if any is missing.
# Sourced by run.sh and test.sh; safe to run again (does nothing when all are present).
set -euo pipefail

TRIAXCAL_PACKAGES=(
    cmake ninja-build g++ pkg-config git
    qt6-base-dev qt6-base-dev-tools libqt6sql6-sqlite qt6-serialport-dev qt6-charts-dev
    qt6-svg-dev qt6-pdf-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev
    libqcustomplot-dev libxkbcommon-dev
    libeigen3-dev libfftw3-dev libboost-dev libmuparser-dev nlohmann-json3-dev libsndfile1-dev libsqlite3-dev
    libsodium-dev
    libgtest-dev libbenchmark-dev
    clang libclang-rt-14-dev
    libxml2-dev libxmlsec1-dev libssl-dev libqrencode-dev
    fonts-dejavu-core xvfb xauth socat libxml2-utils xmlsec1 poppler-utils zbar-tools
    dpkg-dev desktop-file-utils appstream groff-base qt6-translations-l10n
)

missing_packages() {
    local p
    for p in "${TRIAXCAL_PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
            printf '%s\n' "$p"
        fi
    done
}

install_deps() {
    local missing
    missing=$(missing_packages)
    if [ -z "$missing" ]; then
        return 0
    fi
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo="sudo"
        else
            echo "These Debian packages are missing and I am not root (no sudo):" $missing >&2
            return 1
        fi
    fi
    echo "Installing missing Debian packages:" $missing
    $sudo apt-get update
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $missing
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    install_deps
fi
