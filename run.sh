#!/usr/bin/env bash
# Installs what is missing, builds TriaxCal (Release) and runs it. Until the desktop
# application exists, it runs the correction example of tests/data/EXAMPLES.md through
# triaxcal-cli, with both correction models.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
source scripts/install-deps.sh
install_deps

cmake --preset release
cmake --build --preset release -j "${TRIAXCAL_JOBS:-$(nproc)}"

cli=build/release/app/cli/triaxcal-cli
echo "== triaxcal-cli correct --tilt 35 --rotation 30 --x 0.1,20 --y 0.1,20 --z 1.01,0"
"$cli" correct --tilt 35 --rotation 30 --x 0.1,20 --y 0.1,20 --z 1.01,0
echo
echo "== the same with the paper's eq. 8-10 as printed (--model imeko2020)"
"$cli" correct --tilt 35 --rotation 30 --x 0.1,20 --y 0.1,20 --z 1.01,0 --model imeko2020
