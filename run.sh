#!/usr/bin/env bash
# Installs what is missing, builds TriaxCal (Release) and starts the desktop application on the
# simulated rig with the local database (triaxcal.sqlite in the user's application data folder,
# or the file given as TRIAXCAL_DB). The first start asks for the laboratory and its
# administrator. Without a display (no DISPLAY or WAYLAND_DISPLAY) it runs the short headless
# demo of the same calibration instead and says where its result is.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
source scripts/install-deps.sh
install_deps

cmake --preset release
cmake --build --preset release -j "${TRIAXCAL_JOBS:-$(nproc)}" --target triaxcal triaxcal-cli

db_args=()
if [ -n "${TRIAXCAL_DB:-}" ]; then
    db_args=(--db "$TRIAXCAL_DB")
fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec build/release/app/gui/triaxcal "${db_args[@]}" "$@"
fi
echo "No display: running the headless demo (triaxcal-cli demo --fast) instead of the desktop application."
out=${TRIAXCAL_DEMO_OUT:-build/release/demo}
build/release/app/cli/triaxcal-cli "${db_args[@]}" demo --fast --out "$out"
echo "The result is in $out/result.json"
