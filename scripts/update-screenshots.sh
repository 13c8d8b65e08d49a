#!/usr/bin/env bash
# Takes the screenshots of every main screen under Xvfb (tests/gui/test_gui_screenshots.cpp,
# through CTest) in the Release build and copies them to docs/screenshots, where the README
# shows them. Run it after a change to what a screen shows, and commit the pictures.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
source scripts/install-deps.sh
install_deps
cmake --preset release
cmake --build --preset release -j "${TRIAXCAL_JOBS:-$(nproc)}" --target test_gui_screenshots
rm -rf build/release/screenshots
ctest --preset release -R '^test_gui_screenshots$'
mkdir -p docs/screenshots
cp build/release/screenshots/*.png docs/screenshots/
ls docs/screenshots
