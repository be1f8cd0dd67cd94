#!/usr/bin/env bash
# Regenerates the fcd fixture read by tests/sumo/fcd_reader_test.cpp with real SUMO
# (checked with Debian's sumo 1.15.0). The test's expected figures come from this run:
# re-check them after regenerating.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
# A 400 m straight road, two 3.5 m lanes each way, 30 m/s limit.
netgenerate --grid --grid.x-number 2 --grid.y-number 1 --grid.x-length 400 \
  --default.lanenumber 2 --default.lanewidth 3.5 --default.speed 30 --no-turnarounds true \
  --output-file straight_two_lane.net.xml
# ego (25 m/s) catches up with leader (15 m/s) and overtakes with a 3 s
# constant-lateral-speed lane change; oncoming drives the other way (heading π).
sumo -c overtake.sumocfg
