#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cd build && ctest --output-on-failure -j"$(nproc)"
