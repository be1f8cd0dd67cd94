#!/bin/bash
# Issue #12's performance figures, measured (not a test): a 17 km three-lane
# motorway that holds about 1000 vehicles from the first step on (1000 placed
# along it at t = 0, a 6000/h flow keeping it full), run for SECONDS (default
# 600) of 0.1 s steps, alternately by plain `sumo` with ccpilot's fcd output and
# by `ccpilot run --ego-share 1 --ego-type truck` (ccpilot drives every vehicle),
# ROUNDS times (default 2). Prints each run's wall time, real-time factor and
# peak RSS, and the best of each side with their ratio.
#   scripts/fleet-scale.sh [SECONDS] [ROUNDS]     (run from the source tree, after a build)
set -euo pipefail
seconds=${1:-600}
rounds=${2:-2}
here=$(cd "$(dirname "$0")/.." && pwd)
ccpilot=$here/build/ccpilot
[ -x "$ccpilot" ] || { echo "fleet-scale.sh: build first ($ccpilot missing)" >&2; exit 2; }
dir=$(mktemp -d /tmp/ccpilot_fleet_scale.XXXXXX)
trap 'rm -rf "$dir"' EXIT
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cat > "$dir/scale.nod.xml" <<'XML'
<nodes>
    <node id="west" x="0" y="0"/>
    <node id="middle" x="8500" y="0"/>
    <node id="east" x="17000" y="0"/>
</nodes>
XML
cat > "$dir/scale.edg.xml" <<'XML'
<edges>
    <edge id="a" from="west" to="middle" numLanes="3" speed="33.33" width="3.5"/>
    <edge id="b" from="middle" to="east" numLanes="3" speed="33.33" width="3.5"/>
</edges>
XML
cat > "$dir/scale.rou.xml" <<'XML'
<routes>
    <vType id="car" vClass="passenger" length="4.6" width="1.8" maxSpeed="45" accel="2.6" decel="4.5" sigma="0.2" speedFactor="normc(1,0.1,0.8,1.2)"/>
    <vType id="truck" vClass="truck" length="12" width="2.5" maxSpeed="25" accel="1.0" decel="4.0" sigma="0.2" speedFactor="normc(1,0.05,0.9,1.1)"/>
    <route id="through" edges="a b"/>
    <flow id="start" type="car" route="through" begin="0" end="0.1" number="950" departLane="random" departPos="random_free" departSpeed="random"/>
    <flow id="start_trucks" type="truck" route="through" begin="0" end="0.1" number="50" departLane="0" departPos="random_free" departSpeed="random"/>
    <flow id="cars" type="car" route="through" begin="0" end="100000" vehsPerHour="5600" departLane="free" departPos="base" departSpeed="max"/>
    <flow id="trucks" type="truck" route="through" begin="1" end="100000" vehsPerHour="400" departLane="0" departPos="base" departSpeed="max"/>
</routes>
XML
cat > "$dir/scale.sumocfg" <<XML
<configuration>
    <input><net-file value="scale.net.xml"/><route-files value="scale.rou.xml"/></input>
    <time><begin value="0"/><end value="$seconds"/><step-length value="0.1"/></time>
    <report><xml-validation value="never"/><xml-validation.net value="never"/><xml-validation.routes value="never"/></report>
    <random_number><seed value="42"/></random_number>
</configuration>
XML
(cd "$dir" && netconvert -n scale.nod.xml -e scale.edg.xml -o scale.net.xml --no-turnarounds true >/dev/null)
fcd_options=(--fcd-output.attributes x,y,angle,speed,pos,lane,posLat,acceleration --precision 6 --collision.action warn
             --seed 42 --no-step-log true --no-warnings true)
best_plain=inf best_ccpilot=inf
min() { python3 -c "import sys; print(min(float(a) for a in sys.argv[1:]))" "$@"; }
for round in $(seq "$rounds"); do
  /usr/bin/time -f "%e %M" -o "$dir/time" sumo -c "$dir/scale.sumocfg" --fcd-output "$dir/plain_fcd.xml" \
    --collision-output "$dir/plain_collisions.xml" "${fcd_options[@]}"
  read -r wall rss < "$dir/time"
  echo "round $round: plain sumo     wall ${wall} s, real-time factor $(python3 -c "print(round($seconds/$wall, 1))"), peak RSS $((rss / 1024)) MiB"
  best_plain=$(min "$best_plain" "$wall")
  /usr/bin/time -f "%e %M" -o "$dir/time" "$ccpilot" run "$dir" --ego-share 1 --ego-type truck --out "$dir/out" \
    --quiet --no-plots > "$dir/run.txt"
  read -r wall rss < "$dir/time"
  echo "round $round: ccpilot (all)  wall ${wall} s, real-time factor $(python3 -c "print(round($seconds/$wall, 1))"), peak RSS $((rss / 1024)) MiB"
  sed -n 2,5p "$dir/run.txt" | sed 's/^/    /'
  best_ccpilot=$(min "$best_ccpilot" "$wall")
done
python3 - "$dir/out/summary.json" "$best_plain" "$best_ccpilot" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
f = s["fleet"]
plain, ours = float(sys.argv[2]), float(sys.argv[3])
print(f"best of each: plain sumo {plain:.2f} s, ccpilot {ours:.2f} s, ratio {ours / plain:.2f}; "
      f"{len(f['controlled'])} vehicles driven, at most {f['max_controlled_at_once']} at once; "
      f"controller median {f['controller_us_per_step_median']:.2f} us per vehicle and step")
PY
