#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake -S . -B build
cmake --build build -j"$(nproc)"
cd build && ctest --output-on-failure -j"$(nproc)"
