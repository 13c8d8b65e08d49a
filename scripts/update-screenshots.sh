#!/usr/bin/env bash
# Takes the screenshots of every main screen under Xvfb (tests/gui/test_gui_screenshots.cpp,
# through CTest) in the Release build and copies them to docs/screenshots, where the README
# shows them, with the pages of the fast demo's certificate (pdftoppm). Run it after a change to
# what a screen or the certificate shows, and commit the pictures.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
source scripts/install-deps.sh
install_deps
cmake --preset release
cmake --build --preset release -j "${TRIAXCAL_JOBS:-$(nproc)}" --target test_gui_screenshots \
    triaxcal-cli
rm -rf build/release/screenshots
ctest --preset release -R '^test_gui_screenshots$'
mkdir -p docs/screenshots
cp build/release/screenshots/*.png docs/screenshots/
demo=build/release/certificate-demo
rm -rf "$demo" && mkdir -p "$demo"
build/release/app/cli/triaxcal-cli --db "$demo/lab.sqlite" demo --fast --out "$demo"
rm -f docs/screenshots/certificate-page-*.png
pdftoppm -r 70 -png "$demo/certificate.pdf" docs/screenshots/certificate-page
ls docs/screenshots
