#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the main job: the default
# highway overtaking scenario, headless, with the DCC controller.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
build/ccpilot run sumo_scenarios/highway_overtake "$@"
