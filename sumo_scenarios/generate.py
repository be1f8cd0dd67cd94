#!/usr/bin/python3
"""Regenerates the generated scenario files and every *.net.xml.

The four one-edge scenarios: written by hand are the straight scenarios' *.nod.xml and
*.edg.xml, the small *.rou.xml, *.sumocfg, ccpilot.json and expect.json; written here are
the curve's nodes and edge shape (too many points to type) and the dense traffic routes.
The route scenarios (issue #11: several edges, junctions, ramps, lane drops) are written
here whole: nodes, edges, connections (*.con.xml), the ramp meter's signal (*.tll.xml),
routes, *.sumocfg (with its <end>), ccpilot.json and expect.json:
  motorway_merge  on-ramp into a two-lane motorway through an acceleration lane that ends
  motorway_exit   overtake a truck, then leave by an off-ramp 2.3 km on
  lane_drop       3 -> 2 lanes, the ego on the lane that ends, traffic beside it
  long_route      9 edges, priority junctions, R 1000/400/700 m curves, lanes 3 -> 2 -> 3
  ramp_meter      a signal on the ego's on-ramp (red 30 s, green 7 s, yellow 3 s)
  single_lane     one lane, a slow leader, nothing to change to
  osm_kinks       an OSM-like kinked motorway (seeded) with a ramp running beside it
  minor_junction  a side road joining a main road at a priority junction: the ego yields
  motorway_fleet  5 km of three straight lanes, car and truck flows: about 300 vehicles at once
                  (issue #12, fleet runs; its ego is the first car of the flow, "cars.0")
Every net is built by netconvert; a net that differs from the one on disk only in
netconvert's timestamp is left untouched, so regenerating changes no file unless its
inputs changed. Run from anywhere: /usr/bin/python3 sumo_scenarios/generate.py
"""
import json
import math
import os
import pathlib
import random
import re
import subprocess

HERE = pathlib.Path(__file__).resolve().parent

CURVE_RADIUS_M = 600.0
CURVE_SWEEP_RAD = math.pi / 2
STRAIGHT_M = 300.0
# Highway design joins straights to arcs by clothoid transitions (RAA, AASHTO:
# parameter A = sqrt(R L) >= R/3). With A = 300 m (L = 150 m) a car driving the
# lane exactly at 24 m/s meets lateral jerk v^3/A^2 = 0.15 m/s^3 there; a
# straight joined directly to the arc would step the curvature instead.
TRANSITION_M = 150.0
# Shape points at most this far apart, so the lane polylines stay within
# r(1 - cos(step / 2r)) ≈ 5 mm of the design curve.
POINT_SPACING_M = 5.0
# Integration steps per shape point (Simpson's rule on the heading).
SUBSTEPS = 8


class Alignment:
    """A line from a start pose through pieces (length, curvature at start, at end) of
    linearly varying curvature: straights, arcs and clothoids. Heading is exact."""

    def __init__(self, pieces, x=0.0, y=0.0, heading=0.0):
        self.pieces, self.x, self.y, self.heading = pieces, x, y, heading

    def length(self):
        return sum(length for length, _, _ in self.pieces)

    def turn(self):
        return sum(0.5 * (k0 + k1) * length for length, k0, k1 in self.pieces)

    def heading_at(self, s):
        theta = self.heading
        for length, k0, k1 in self.pieces:
            t = min(s, length)
            theta += k0 * t + (k1 - k0) * t * t / (2.0 * length)
            s -= length
            if s <= 0.0:
                break
        return theta

    def polylines(self, breaks):
        """Shape points between consecutive arc lengths in breaks (each list holds both ends),
        at most POINT_SPACING_M apart, by Simpson's rule on the heading."""
        lines, x, y = [], self.x, self.y
        for s_start, s_end in zip(breaks, breaks[1:]):
            count = max(1, math.ceil((s_end - s_start) / POINT_SPACING_M - 1e-9))
            points = [(x, y)]
            for i in range(count):
                s0 = s_start + (s_end - s_start) * i / count
                s1 = s_start + (s_end - s_start) * (i + 1) / count
                h = (s1 - s0) / SUBSTEPS
                for j in range(SUBSTEPS):
                    a, b = s0 + j * h, s0 + (j + 1) * h
                    # Simpson's rule on (cos, sin) of the heading: error ~1e-12 m per step.
                    ta, tm, tb = self.heading_at(a), self.heading_at(0.5 * (a + b)), self.heading_at(b)
                    x += h / 6.0 * (math.cos(ta) + 4.0 * math.cos(tm) + math.cos(tb))
                    y += h / 6.0 * (math.sin(ta) + 4.0 * math.sin(tm) + math.sin(tb))
                points.append((x, y))
            lines.append(points)
        return lines

    def points(self):
        return self.polylines([0.0, self.length()])[0]


def shape_text(points):
    return " ".join(f"{x:.6f},{y:.6f}" for x, y in points)


def curved_edge_shape():
    """Edge centre line: east along y = 0, clothoid, left arc, clothoid, north."""
    k = 1.0 / CURVE_RADIUS_M
    return Alignment([(STRAIGHT_M, 0.0, 0.0), (TRANSITION_M, 0.0, k),
                      (CURVE_RADIUS_M * CURVE_SWEEP_RAD - TRANSITION_M, k, k), (TRANSITION_M, k, 0.0),
                      (STRAIGHT_M, 0.0, 0.0)]).points()


def write_curved_edges():
    points = curved_edge_shape()
    shape = shape_text(points)
    end_x, end_y = points[-1]
    nodes = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by sumo_scenarios/generate.py: {STRAIGHT_M:g} m east, a {TRANSITION_M:g} m clothoid,
     a left arc of radius {CURVE_RADIUS_M:g} m, a {TRANSITION_M:g} m clothoid (90 degrees in all), {STRAIGHT_M:g} m north. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="south_west" x="0.0" y="0.0" type="priority"/>
    <node id="north_east" x="{end_x:.6f}" y="{end_y:.6f}" type="priority"/>
</nodes>
"""
    (HERE / "curved_highway" / "curved_highway.nod.xml").write_text(nodes)
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by sumo_scenarios/generate.py. Three 3.5 m lanes; spreadType center
     puts the middle lane (1) on the shape: radius {CURVE_RADIUS_M:g} m with {TRANSITION_M:g} m clothoid
     transitions (A = {math.sqrt(CURVE_RADIUS_M * TRANSITION_M):g} m), lane 0 (outer) {CURVE_RADIUS_M + 3.5:g} m,
     lane 2 (inner) {CURVE_RADIUS_M - 3.5:g} m. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="curve" from="south_west" to="north_east" numLanes="3" speed="33.33" width="3.5" spreadType="center"
          shape="{shape}"/>
</edges>
"""
    (HERE / "curved_highway" / "curved_highway.edg.xml").write_text(text)


# Gaps (front bumper to front bumper) between neighbouring cars on the left
# lanes: a fixed cycle mixing gaps the ego cannot take with a few it can.
DENSE_GAPS_M = [36.0, 41.0, 38.0, 64.0, 37.0, 45.0, 39.0, 72.0, 40.0, 36.0, 52.0]
DENSE_LANE_SPEEDS_MPS = {1: 25.0, 2: 28.0}
EGO_DEPART_POS_M = 500.0
LEADER_GAP_M = 40.0
# One gap on lane 1 long enough to merge into from 15 m/s (about 100 m front
# to front by the ego's own gap acceptance): its lag car starts this far up the
# road, so the gap reaches the ego after some 15 s of gaps it must let pass.
LONG_GAP_M = 140.0
LONG_GAP_LAG_CAR_AT_M = 250.0
DENSE_FILLED_LENGTH_M = 2000.0
DENSE_FLOW_PERIOD_S = 2.5
DENSE_FLOW_END_S = 120.0


def write_dense_routes():
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<!-- Generated by sumo_scenarios/generate.py. The ego follows a 15 m/s leader on",
        "     lane 0 while lanes 1 and 2 are full of faster cars: it must wait for the one",
        "     long gap on lane 1. -->",
        '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">',
        '    <vType id="ego_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="36.0" speedFactor="1" speedDev="0" sigma="0"/>',
        '    <vType id="slow_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="15.0" speedFactor="1" speedDev="0" sigma="0"/>',
    ]
    for lane, speed in DENSE_LANE_SPEEDS_MPS.items():
        # They keep their lanes (no keep-right or speed-gain changes), so the
        # gaps stay as generated and lane 0 stays the slow leader's alone.
        lines.append(f'    <vType id="car_lane{lane}" vClass="passenger" length="5.0" width="1.8" '
                     f'maxSpeed="{speed:g}" speedFactor="1" speedDev="0" sigma="0" lcKeepRight="0" lcSpeedGain="0"/>')
    lines.append('    <route id="through" edges="highway"/>')
    lines.append(f'    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" '
                 f'departPos="{EGO_DEPART_POS_M:g}" departSpeed="15"/>')
    lines.append(f'    <vehicle id="slow_leader" type="slow_car" route="through" depart="0" departLane="0" '
                 f'departPos="{EGO_DEPART_POS_M + LEADER_GAP_M:g}" departSpeed="15"/>')
    for lane, speed in DENSE_LANE_SPEEDS_MPS.items():
        pos = 10.0 + 7.0 * lane  # stagger the lanes
        i = 0
        while pos <= DENSE_FILLED_LENGTH_M:
            lines.append(f'    <vehicle id="lane{lane}_{i:03d}" type="car_lane{lane}" route="through" depart="0" '
                         f'departLane="{lane}" departPos="{pos:g}" departSpeed="{speed:g}"/>')
            gap = DENSE_GAPS_M[(i + 3 * lane) % len(DENSE_GAPS_M)]
            if lane == 1 and pos <= LONG_GAP_LAG_CAR_AT_M < pos + gap:
                gap = LONG_GAP_M
            pos += gap
            i += 1
    for lane, speed in DENSE_LANE_SPEEDS_MPS.items():
        lines.append(f'    <flow id="entry_lane{lane}" type="car_lane{lane}" route="through" begin="{DENSE_FLOW_PERIOD_S:g}" '
                     f'end="{DENSE_FLOW_END_S:g}" period="{DENSE_FLOW_PERIOD_S:g}" departLane="{lane}" departPos="0" '
                     f'departSpeed="{speed:g}"/>')
    lines.append("</routes>")
    (HERE / "dense_traffic" / "dense_traffic.rou.xml").write_text("\n".join(lines) + "\n")


# ---------------------------------------------------------------------------
# Route scenarios (issue #11): several edges, junctions, ramps, lane drops.
# Every file of these scenarios is written here, .sumocfg and json included.
# Edges use netconvert's default spreadType "right": the shape is the left
# border of the carriageway (the median side) and lanes lie to its right, so
# edges with different lane counts line up at the median and the lane that
# appears or ends is always lane 0 (the rightmost).

LANE_WIDTH_M = 3.5
MOTORWAY_MPS = 33.33
RURAL_MPS = 27.78
RAMP_MPS = 22.22
EGO_VTYPE = ('    <vType id="ego_car" vClass="passenger" length="5.0" width="1.8" maxSpeed="36.0" '
             'speedFactor="1" speedDev="0" sigma="0"/>')


def vtype(type_id, max_speed, vclass="passenger", length=5.0, width=1.8, keeps_lane=False):
    """A deterministic vehicle type; keeps_lane: no keep-right or speed-gain changes (gaps stay as generated)."""
    lane = ' lcKeepRight="0" lcSpeedGain="0"' if keeps_lane else ""
    return (f'    <vType id="{type_id}" vClass="{vclass}" length="{length:g}" width="{width:g}" '
            f'maxSpeed="{max_speed:g}" speedFactor="1" speedDev="0" sigma="0"{lane}/>')


def ending_at(pieces, x, y, heading):
    """The alignment through pieces that ends at (x, y) with the given heading."""
    probe = Alignment(pieces, 0.0, 0.0, heading - Alignment(pieces).turn())
    end_x, end_y = probe.points()[-1]
    return Alignment(pieces, x - end_x, y - end_y, probe.heading)


def write_scenario_file(scenario, suffix, text):
    directory = HERE / scenario
    directory.mkdir(exist_ok=True)
    (directory / f"{scenario}{suffix}").write_text(text)


def write_xml(scenario, suffix, root, schema, comment, body):
    """A SUMO input file: its root element (with schema) around the body lines."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- Generated by sumo_scenarios/generate.py. {comment} -->",
             f'<{root} xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             f'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{schema}.xsd">']
    write_scenario_file(scenario, suffix, "\n".join(lines + body + [f"</{root}>"]) + "\n")


def write_nodes(scenario, comment, nodes):
    """nodes: (id, x, y, type)."""
    write_xml(scenario, ".nod.xml", "nodes", "nodes_file", comment,
              [f'    <node id="{n}" x="{x:.6f}" y="{y:.6f}" type="{t}"/>' for n, x, y, t in nodes])


def write_edges(scenario, comment, edges):
    """edges: (id, from, to, lanes, speed, shape points or None, extra attributes)."""
    lines = []
    for edge_id, start, end, lanes, speed, shape, extra in edges:
        shape_attr = f'\n          shape="{shape_text(shape)}"' if shape else ""
        lines.append(f'    <edge id="{edge_id}" from="{start}" to="{end}" numLanes="{lanes}" speed="{speed:g}" '
                     f'width="{LANE_WIDTH_M:g}"{extra}{shape_attr}/>')
    write_xml(scenario, ".edg.xml", "edges", "edges_file", comment, lines)


def write_connections(scenario, comment, connections):
    """connections: (from edge, to edge, from lane, to lane); an edge listed here gets only these."""
    write_xml(scenario, ".con.xml", "connections", "connections_file", comment,
              [f'    <connection from="{a}" to="{b}" fromLane="{i}" toLane="{j}"/>' for a, b, i, j in connections])


def write_routes(scenario, comment, body):
    write_xml(scenario, ".rou.xml", "routes", "routes_file", comment, body)


def write_run_files(scenario, end_s, description, expect, ego="ego"):
    """The .sumocfg (as the hand-written ones, plus its end), ccpilot.json and expect.json."""
    config = f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="{scenario}.net.xml"/>
        <route-files value="{scenario}.rou.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end_s:g}"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <!-- Deterministic: same seed, no random speed deviation. -->
        <default.speeddev value="0"/>
    </processing>
    <report>
        <!-- Validating against the schemas needs SUMO_HOME or the web; the inputs are
             netconvert output and checked by the tests, so skip it and run anywhere. -->
        <xml-validation value="never"/>
        <xml-validation.net value="never"/>
        <xml-validation.routes value="never"/>
    </report>
    <random_number>
        <seed value="42"/>
    </random_number>
</configuration>
"""
    write_scenario_file(scenario, ".sumocfg", config)
    run = {"ego": ego, "sumocfg": f"{scenario}.sumocfg", "description": description}
    (HERE / scenario / "ccpilot.json").write_text(json.dumps(run, indent=2, ensure_ascii=False) + "\n")
    (HERE / scenario / "expect.json").write_text(json.dumps(expect, indent=2, ensure_ascii=False) + "\n")


# Checks every route scenario makes (issue #11 targets): no collision or
# overlap, the route driven to its end, never mapped to a lane off it.
ROUTE_CHECKS = {"route_completed": True, "stays_on_route": True, "collisions": 0, "footprint_overlaps": 0,
                "enters_forbidden_lane": False}
SMOOTH_COMFORT = {"max_a_lat": 1.0, "max_avg_j_lat": 0.5}


def on_ramp_alignment(end_x, end_y, lanes_right_of_shape):
    """A one-lane on-ramp's shape (its left border) ending heading east beside a
    carriageway whose left border is y = end_y: 200 m straight at 15 degrees, a
    right curve of R = 400 m between 80 m clothoids, 30 m straight alongside, so its
    lane ends in line with lane 0 of an edge with lanes_right_of_shape + 1 lanes."""
    k = -1.0 / 400.0
    arc_m = (math.radians(15.0) + 80.0 * k) / -k
    pieces = [(200.0, 0.0, 0.0), (80.0, 0.0, k), (arc_m, k, k), (80.0, k, 0.0), (30.0, 0.0, 0.0)]
    return ending_at(pieces, end_x, end_y - LANE_WIDTH_M * lanes_right_of_shape, 0.0)


def main_road_flow(lane, speed, period_s, last_pos_m, route, type_id, end_s):
    """Cars every period_s on one lane: those already on the route's first edge at
    t = 0 (from last_pos_m back to its start) and a flow entering after them.
    Returns (vehicles, flow): a routes file lists departures in time order."""
    lines, pos, i = [], last_pos_m, 0
    while pos >= 0.0:
        lines.append(f'    <vehicle id="{type_id}_{i:03d}" type="{type_id}" route="{route}" depart="0" '
                     f'departLane="{lane}" departPos="{pos:g}" departSpeed="{speed:g}"/>')
        pos -= speed * period_s
        i += 1
    entry = -pos / speed  # when the next car of the pattern reaches the start
    flow = (f'    <flow id="{type_id}_entry" type="{type_id}" route="{route}" begin="{entry:g}" end="{end_s:g}" '
            f'period="{period_s:g}" departLane="{lane}" departPos="0" departSpeed="{speed:g}"/>')
    return lines, [(entry, flow)]


def traffic(parts):
    """The vehicles of every part at t = 0, then their flows by begin time."""
    flows = sorted(flow for _, part in parts for flow in part)
    return [line for vehicles, _ in parts for line in vehicles] + [text for _, text in flows]


MERGE_X_M = 600.0
ACCEL_LANE_M = 250.0


def merge_motorway_nodes():
    accel_end = MERGE_X_M + ACCEL_LANE_M
    return [("west", 0.0, 0.0, "priority"), ("merge", MERGE_X_M, 0.0, "priority"),
            ("accel_end", accel_end, 0.0, "priority"), ("east", 1700.0, 0.0, "priority")]


def merge_motorway_edges():
    return [("motorway_in", "west", "merge", 2, RURAL_MPS, None, ""),
            ("accel", "merge", "accel_end", 3, RURAL_MPS, None, ""),
            ("motorway_out", "accel_end", "east", 2, RURAL_MPS, None, "")]


def merge_connections(ramp_edge):
    """The ramp's lane becomes the acceleration lane (accel lane 0), which ends."""
    return [(ramp_edge, "accel", 0, 0), ("motorway_in", "accel", 0, 1), ("motorway_in", "accel", 1, 2),
            ("accel", "motorway_out", 1, 0), ("accel", "motorway_out", 2, 1)]


# Motorway traffic at the merges. Lane 0: 25 m/s cars every 4 s (100 m front to
# front; the ego's 5 m + 1 s either side need about 70 m, so a 30 m window in
# every gap, and the ego, up to 2.78 m/s faster, can reach one ahead or drop
# back to one). Lane 1: 27.5 m/s every 2 s (55 m), too dense to change into, so
# after its merge the ego stays on lane 0.
MERGE_LANE0 = (25.0, 4.0)
MERGE_LANE1 = (27.5, 2.0)


def merge_routes(end_s, ego_edges, ego_speed):
    """The ego from the ramp's start and the motorway's traffic."""
    (speed0, period0), (speed1, period1) = MERGE_LANE0, MERGE_LANE1
    return [EGO_VTYPE, vtype("car_lane0", speed0, keeps_lane=True), vtype("car_lane1", speed1, keeps_lane=True),
            f'    <route id="ego_route" edges="{ego_edges}"/>',
            '    <route id="through" edges="motorway_in accel motorway_out"/>',
            '    <vehicle id="ego" type="ego_car" route="ego_route" depart="0" departLane="0" departPos="5" '
            f'departSpeed="{ego_speed:g}"/>'] + \
        traffic([main_road_flow(0, speed0, period0, 560.0, "through", "car_lane0", end_s),
                 main_road_flow(1, speed1, period1, 590.0, "through", "car_lane1", end_s)])


def write_motorway_merge():
    name = "motorway_merge"
    ramp = on_ramp_alignment(MERGE_X_M, 0.0, 2)
    ramp_points = ramp.points()
    write_nodes(name, "A two-lane motorway east along y = 0 (its left border), an on-ramp from the south-west.",
                merge_motorway_nodes() + [("ramp_start", *ramp_points[0], "priority")])
    write_edges(name, f"The ramp ({ramp.length():.0f} m, R = 400 m with 80 m clothoids) joins as lane 0 of "
                f"'accel', a {ACCEL_LANE_M:g} m acceleration lane beside the motorway's two.",
                merge_motorway_edges() + [("ramp", "ramp_start", "merge", 1, RAMP_MPS, ramp_points, "")])
    write_connections(name, "The acceleration lane (accel lane 0) ends: it has no connection onward.",
                      merge_connections("ramp"))
    end_s = 100.0
    body = merge_routes(end_s, "ramp accel motorway_out", 20.0)
    write_routes(name, "The ego departs on the ramp at 20 m/s; motorway lane 0 carries 25 m/s cars every 4 s "
                 "(100 m: gaps a 1 s time gap accepts), lane 1 27.5 m/s cars every 2 s.", body)
    write_run_files(name, end_s,
        f"On-ramp merge: the ego departs on a one-lane {ramp.length():.0f} m on-ramp, enters the {ACCEL_LANE_M:g} m "
        "acceleration lane (lane 0 of 'accel', which ends) and merges into the right lane of a two-lane "
        "motorway (lane 0: 25 m/s cars 100 m apart; lane 1: 27.5 m/s cars 55 m apart), then drives on to the route's "
        "end (1.5 km in all).",
        {"description": "Target: one mandatory lane change (the merge, into a gap of the 25 m/s lane-0 "
                        "traffic, matching its speed) before the acceleration lane ends, ending on motorway lane 0 "
                        "(lane 1 is too dense to overtake into); smooth geometry, so the comfort bounds of the "
                        "straight scenarios.",
         **ROUTE_CHECKS, "lane_changes": 1, "end_lane": 0, **SMOOTH_COMFORT, "min_ttc_s": 3})


def main_road_cars(lane, speed, gaps_m, first_pos_m, last_pos_m, route, type_id):
    """Cars on one lane at t = 0 from first_pos_m to last_pos_m, front to front
    gaps cycling through gaps_m."""
    lines, pos, i = [], first_pos_m, 0
    while pos <= last_pos_m:
        lines.append(f'    <vehicle id="{type_id}_{i:03d}" type="{type_id}" route="{route}" depart="0" '
                     f'departLane="{lane}" departPos="{pos:g}" departSpeed="{speed:g}"/>')
        pos += gaps_m[i % len(gaps_m)]
        i += 1
    return lines, []


DIVERGE_X_M = 2300.0


def write_motorway_exit():
    name = "motorway_exit"
    k = -1.0 / 400.0
    turn = math.radians(15.0)
    exit_pieces = [(30.0, 0.0, 0.0), (80.0, 0.0, k), ((turn + 80.0 * k) / -k, k, k), (80.0, k, 0.0), (150.0, 0.0, 0.0)]
    # The exit's left border starts two lanes right of the motorway's, so its
    # lane leaves in line with motorway lane 0.
    exit_road = Alignment(exit_pieces, DIVERGE_X_M, -2 * LANE_WIDTH_M, 0.0)
    exit_points = exit_road.points()
    write_nodes(name, "A three-lane motorway east along y = 0 (its left border), an off-ramp to the south-east.", [
        ("west", 0.0, 0.0, "priority"), ("diverge", DIVERGE_X_M, 0.0, "priority"),
        ("east", 3000.0, 0.0, "priority"), ("exit_end", *exit_points[-1], "priority")])
    write_edges(name, f"The exit ({exit_road.length():.0f} m, R = 400 m between 80 m clothoids) leaves from "
                "motorway lane 0 at 'diverge'.", [
        ("motorway", "west", "diverge", 3, MOTORWAY_MPS, None, ""),
        ("motorway_on", "diverge", "east", 3, MOTORWAY_MPS, None, ""),
        ("exit", "diverge", "exit_end", 1, RAMP_MPS, exit_points, "")])
    write_connections(name, "Lane 0 leads both on and off; lanes 1 and 2 only on.", [
        ("motorway", "exit", 0, 0), ("motorway", "motorway_on", 0, 0), ("motorway", "motorway_on", 1, 1),
        ("motorway", "motorway_on", 2, 2)])
    end_s = 130.0
    body = [EGO_VTYPE, vtype("car", 30.0), vtype("truck", 20.0, vclass="truck", length=12.0, width=2.5),
            '    <route id="exit_route" edges="motorway exit"/>',
            '    <route id="through" edges="motorway motorway_on"/>',
            '    <vehicle id="ego" type="ego_car" route="exit_route" depart="0" departLane="0" departPos="20" '
            'departSpeed="30"/>',
            '    <vehicle id="truck" type="truck" route="through" depart="0" departLane="0" departPos="132" '
            'departSpeed="20"/>',
            '    <vehicle id="car_middle" type="car" route="through" depart="0" departLane="1" departPos="900" '
            'departSpeed="30"/>',
            '    <vehicle id="car_left" type="car" route="through" depart="0" departLane="2" departPos="1500" '
            'departSpeed="30"/>']
    write_routes(name, "The ego at 30 m/s starts 100 m behind a 20 m/s truck on lane 0; its route leaves by "
                 f"the exit {DIVERGE_X_M - 20:g} m on.", body)
    write_run_files(name, end_s,
        "Overtake, then exit: on a three-lane motorway the ego overtakes a 20 m/s truck through lane 1, returns "
        f"to lane 0 and leaves by the one-lane off-ramp {DIVERGE_X_M - 20:g} m from its start "
        f"(R = 400 m with 80 m clothoids, {RAMP_MPS:g} m/s), where its route ends.",
        {"description": "Target: one overtake (out and back, 2 lane changes), on lane 0 in time for the exit, "
                        "the exit taken and its speed limit met on a braking curve; smooth geometry.",
         **ROUTE_CHECKS, "overtakes": 1, "lane_changes": 2, "end_lane": 0, **SMOOTH_COMFORT,
         "min_lane_change_s": 4, "max_lane_change_s": 9, "min_ttc_s": 4})


DROP_X_M = 1000.0
EGO_DROP_POS_M = 150.0
# Lane 1 beside the ego: 25 m/s cars, front to front gaps mostly too short to
# merge into (the ego's 5 m + 1 s either side need about 73 m), one in four
# long enough. The first long gap opens right beside the ego (its lag car at
# the ego's front): the ego, faster by up to 2.78 m/s, reaches its window
# (27 m long, 35 m ahead in the traffic's frame) after some 15 s, 450 m before
# the lane ends; the next one is 200 m further on.
DROP_GAPS_M = [36.0, 42.0, 38.0, 100.0, 40.0, 37.0, 44.0, 95.0]
DROP_LANE1_FIRST_M = 34.0  # so that the fourth car (the long gap's lag car) is at EGO_DROP_POS_M
DROP_LANE1_MPS = 25.0
# Lane 2: 27.5 m/s every 2 s (55 m), too dense to overtake into, so the ego
# stays behind lane 1's traffic after its merge.
DROP_LANE2_MPS = 27.5
DROP_LANE2_PERIOD_S = 2.0


def write_lane_drop():
    name = "lane_drop"
    write_nodes(name, "A road east along y = 0 (its left border): three lanes, then two.", [
        ("west", 0.0, 0.0, "priority"), ("drop", DROP_X_M, 0.0, "priority"), ("east", 2000.0, 0.0, "priority")])
    write_edges(name, "Three lanes for 1 km, then two: lane 0 of 'three_lanes' ends at 'drop'.", [
        ("three_lanes", "west", "drop", 3, RURAL_MPS, None, ""),
        ("two_lanes", "drop", "east", 2, RURAL_MPS, None, "")])
    write_connections(name, "Lane 0 ends: no connection onward; lanes 1 and 2 go on as 0 and 1.", [
        ("three_lanes", "two_lanes", 1, 0), ("three_lanes", "two_lanes", 2, 1)])
    end_s = 120.0
    lane2_spacing = DROP_LANE2_MPS * DROP_LANE2_PERIOD_S
    body = [EGO_VTYPE, vtype("car_lane1", DROP_LANE1_MPS, keeps_lane=True),
            vtype("car_lane2", DROP_LANE2_MPS, keeps_lane=True),
            '    <route id="through" edges="three_lanes two_lanes"/>',
            '    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" '
            f'departPos="{EGO_DROP_POS_M:g}" departSpeed="24"/>']
    body += traffic([main_road_cars(1, DROP_LANE1_MPS, DROP_GAPS_M, DROP_LANE1_FIRST_M, 990.0, "through",
                                    "car_lane1"),
                     # behind them a flow every 3.5 s, its first car that far behind the first
                     main_road_flow(1, DROP_LANE1_MPS, 3.5, DROP_LANE1_FIRST_M - DROP_LANE1_MPS * 3.5, "through",
                                    "car_lane1", end_s),
                     main_road_flow(2, DROP_LANE2_MPS, DROP_LANE2_PERIOD_S, 990.0, "through", "car_lane2", end_s)])
    write_routes(name, f"The ego (24 m/s, lane 0, which ends {DROP_X_M - EGO_DROP_POS_M:g} m ahead) beside "
                 f"{DROP_LANE1_MPS:g} m/s cars on lane 1 whose gaps cycle through "
                 f"{', '.join(f'{g:g}' for g in DROP_GAPS_M)} m, and {DROP_LANE2_MPS:g} m/s cars every "
                 f"{lane2_spacing:g} m on lane 2.", body)
    write_run_files(name, end_s,
        "Lane drop: three lanes become two after 1 km; the ego starts on lane 0, the lane that ends, beside "
        f"{DROP_LANE1_MPS:g} m/s traffic on lane 1 whose gaps are mostly too short (one in four long enough, the "
        f"first reached after some 15 s) and dense {DROP_LANE2_MPS:g} m/s traffic on lane 2: it must pick a gap on "
        "lane 1 before its lane runs out.",
        {"description": "Target: exactly one (mandatory) lane change, into an acceptable gap of lane 1, before "
                        "lane 0 ends, ending on lane 0 of the two-lane edge; no overtake (lane 2 is too dense "
                        "to change into); smooth geometry.",
         **ROUTE_CHECKS, "lane_changes": 1, "overtakes": 0, "end_lane": 0, **SMOOTH_COMFORT,
         "min_lane_change_s": 4, "max_lane_change_s": 9, "min_ttc_s": 3})


def write_single_lane():
    name = "single_lane"
    k = 1.0 / 800.0
    road = Alignment([(800.0, 0.0, 0.0), (100.0, 0.0, k), (200.0, k, k), (100.0, k, 0.0), (900.0, 0.0, 0.0)])
    breaks = [0.0, 850.0, 1500.0, road.length()]
    shapes = road.polylines(breaks)
    ends = [shapes[0][0]] + [shape[-1] for shape in shapes]
    write_nodes(name, "A one-lane road: 800 m east, a left curve of R = 800 m between 100 m clothoids, 900 m on.",
                [(f"n{i}", x, y, "priority") for i, (x, y) in enumerate(ends)])
    write_edges(name, "Three one-lane edges; the first junction lies in the entry clothoid.", [
        (f"road_{i}", f"n{i}", f"n{i + 1}", 1, RURAL_MPS, shape, "") for i, shape in enumerate(shapes)])
    end_s = 140.0
    body = [EGO_VTYPE, vtype("slow_car", 20.0),
            '    <route id="through" edges="road_0 road_1 road_2"/>',
            '    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" departPos="10" '
            'departSpeed="25"/>',
            '    <vehicle id="slow_leader" type="slow_car" route="through" depart="0" departLane="0" '
            'departPos="100" departSpeed="20"/>']
    write_routes(name, "The ego at 25 m/s 85 m behind a 20 m/s leader, on the one lane there is.", body)
    write_run_files(name, end_s,
        f"One-lane road ({road.length():.0f} m over three edges, a R = 800 m curve with 100 m clothoids): the ego "
        "closes on a 20 m/s leader and follows it to the route's end; there is no lane to change to.",
        {"description": "Target: lane keeping and car following only: no lane change, no error, the route "
                        "completed behind the leader; smooth geometry.",
         **ROUTE_CHECKS, "lane_changes": 0, "overtakes": 0, "end_lane": 0, **SMOOTH_COMFORT, "min_ttc_s": 4})


RAMP_METER_S_M = 150.0  # along the ramp, where its signal stands
# Ramp meter cycle: red 30 s, then 10 s of green (the last 3 s yellow).
RAMP_METER_PHASES = [(30, "r"), (7, "G"), (3, "y")]


def write_ramp_meter():
    name = "ramp_meter"
    ramp = on_ramp_alignment(MERGE_X_M, 0.0, 2)
    ramp_in, ramp_out = ramp.polylines([0.0, RAMP_METER_S_M, ramp.length()])
    write_nodes(name, "A two-lane motorway east along y = 0 (its left border), an on-ramp from the south-west "
                "with a signal on it.", merge_motorway_nodes() + [
                    ("ramp_start", *ramp_in[0], "priority"), ("meter", *ramp_in[-1], "traffic_light")])
    write_edges(name, f"The ramp: {RAMP_METER_S_M:g} m to the signal 'meter', then {ramp.length() - RAMP_METER_S_M:.0f} m "
                f"(R = 400 m with 80 m clothoids) into lane 0 of 'accel', a {ACCEL_LANE_M:g} m acceleration lane.",
                merge_motorway_edges() + [("ramp_in", "ramp_start", "meter", 1, 16.67, ramp_in, ""),
                                          ("ramp_out", "meter", "merge", 1, RAMP_MPS, ramp_out, "")])
    write_connections(name, "The acceleration lane (accel lane 0) ends: it has no connection onward.",
                      [("ramp_in", "ramp_out", 0, 0)] + merge_connections("ramp_out"))
    write_xml(name, ".tll.xml", "tlLogics", "tllogic_file",
              f"The ramp meter: red from t = 0 for {RAMP_METER_PHASES[0][0]} s, green {RAMP_METER_PHASES[1][0]} s, "
              f"yellow {RAMP_METER_PHASES[2][0]} s, and again.",
              ['    <tlLogic id="meter" type="static" programID="0" offset="0">'] +
              [f'        <phase duration="{d}" state="{state}"/>' for d, state in RAMP_METER_PHASES] +
              ["    </tlLogic>"])
    end_s = 130.0
    body = merge_routes(end_s, "ramp_in ramp_out accel motorway_out", 15.0)
    write_routes(name, f"The ego departs on the ramp at 15 m/s, {RAMP_METER_S_M - 5:g} m before the signal, "
                 "which is red until t = 30 s; motorway traffic as in motorway_merge.", body)
    write_run_files(name, end_s,
        f"Ramp meter: the ego's on-ramp has a signal {RAMP_METER_S_M:g} m from its start (red 30 s, green 7 s, "
        "yellow 3 s, from red at t = 0); the ego reaches it during red, stops, goes at green, and merges through "
        "a 250 m acceleration lane into a two-lane motorway carrying traffic as in motorway_merge.",
        {"description": "Target: a stop at the red signal (not passed before t = 30 s; no expect key checks "
                        "that yet), then one mandatory "
                        "lane change (the merge) before the acceleration lane ends, ending on motorway lane 0; "
                        "smooth geometry.",
         **ROUTE_CHECKS, "lane_changes": 1, "end_lane": 0, **SMOOTH_COMFORT, "min_ttc_s": 3})


# long_route: the left border of the carriageway as (length, curvature at
# start, at end): a left arc of R = 1000 m and one of R = 700 m joined directly
# to the straights (curvature steps), and a right arc of R = 400 m between
# 120 m clothoids (A = 219 m).
LONG_ROUTE_PIECES = [(700.0, 0.0, 0.0), (450.0, 1e-3, 1e-3), (550.0, 0.0, 0.0),
                     (120.0, 0.0, -1.0 / 400.0), (200.0, -1.0 / 400.0, -1.0 / 400.0), (120.0, -1.0 / 400.0, 0.0),
                     (560.0, 0.0, 0.0), (350.0, 1.0 / 700.0, 1.0 / 700.0), (750.0, 0.0, 0.0)]
# Edge boundaries (arc length) and each edge's lane count: 3 -> 2 at 1350 m
# (lane 0 ends), 2 -> 3 at 2650 m (a lane 0 begins); junctions lie in the
# R = 1000 m arc (900 m) and in the R = 400 m curve (1800 m); a side road joins at 3450 m.
LONG_ROUTE_BREAKS = [0.0, 450.0, 900.0, 1350.0, 1800.0, 2250.0, 2650.0, 3100.0, 3450.0, 3800.0]
LONG_ROUTE_LANES = [3, 3, 3, 2, 2, 2, 3, 3, 3]
LONG_ROUTE_SIDE_ROAD_AT = 8  # index of the node where the side road joins


def write_long_route():
    name = "long_route"
    road = Alignment(LONG_ROUTE_PIECES)
    shapes = road.polylines(LONG_ROUTE_BREAKS)
    ends = [shapes[0][0]] + [shape[-1] for shape in shapes]
    # The side road comes up from the right, square to the road, 200 m long,
    # meeting the right border of the three lanes.
    join_x, join_y = ends[LONG_ROUTE_SIDE_ROAD_AT]
    heading = road.heading_at(LONG_ROUTE_BREAKS[LONG_ROUTE_SIDE_ROAD_AT])
    side_x = join_x + math.sin(heading) * (200.0 + 3 * LANE_WIDTH_M)
    side_y = join_y - math.cos(heading) * (200.0 + 3 * LANE_WIDTH_M)
    nodes = [(f"n{i}", x, y, "priority") for i, (x, y) in enumerate(ends)] + [("side_start", side_x, side_y, "priority")]
    write_nodes(name, f"A {road.length():g} m road over {len(shapes)} edges with priority junctions, and a side road.",
                nodes)
    edges = [(f"e{i}", f"n{i}", f"n{i + 1}", lanes, RURAL_MPS, shape, ' priority="3"')
             for i, (lanes, shape) in enumerate(zip(LONG_ROUTE_LANES, shapes))]
    edges.append(("side", "side_start", f"n{LONG_ROUTE_SIDE_ROAD_AT}", 1, 13.89, None, ' priority="1"'))
    write_edges(name, "Lanes 3, 3, 3, 2, 2, 2, 3, 3, 3; curves: R = 1000 m left (no transition), R = 400 m right "
                "(120 m clothoids), R = 700 m left (no transition); the side road (priority 1) yields to the "
                "main road (priority 3).", edges)
    connections = []
    for i, (before, after) in enumerate(zip(LONG_ROUTE_LANES, LONG_ROUTE_LANES[1:])):
        # Lanes line up at the median: a lane that ends or begins is lane 0.
        shift = before - after
        connections += [(f"e{i}", f"e{i + 1}", lane, lane - shift) for lane in range(max(shift, 0), before)
                        if lane - shift >= 0]
    connections.append(("side", f"e{LONG_ROUTE_SIDE_ROAD_AT}", 0, 0))
    write_connections(name, "Straight on lane by lane; at 1350 m lane 0 ends, at 2650 m a new lane 0 begins "
                      "(no lane leads into it); the side road joins lane 0.", connections)
    end_s = 220.0
    route = " ".join(f"e{i}" for i in range(len(shapes)))
    truck_route = " ".join(f"e{i}" for i in range(3, len(shapes)))
    body = [EGO_VTYPE, vtype("truck", 20.0, vclass="truck", length=12.0, width=2.5), vtype("car", 27.0),
            f'    <route id="through" edges="{route}"/>',
            f'    <route id="from_two_lanes" edges="{truck_route}"/>',
            '    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" departPos="20" '
            'departSpeed="25"/>',
            '    <vehicle id="car_left" type="car" route="through" depart="0" departLane="2" departPos="400" '
            'departSpeed="27"/>',
            '    <vehicle id="truck" type="truck" route="from_two_lanes" depart="40" departLane="0" departPos="0" '
            'departSpeed="20"/>']
    write_routes(name, "The ego starts on lane 0 (which ends at 1350 m); a 20 m/s truck enters the two-lane "
                 "section at t = 40 s, some 200 m ahead of the ego, which catches it near 1600 m.", body)
    write_run_files(name, end_s,
        f"Long route: {road.length():g} m over {len(shapes)} edges and priority junctions (one in the R = 1000 m "
        "arc, one in the R = 400 m curve, one where a side road joins); curves of R = 1000 m and 700 m joined "
        "to the straights without transition and R = 400 m between 120 m clothoids; lanes 3 -> 2 -> 3 (the ego "
        "starts on lane 0, which ends at 1350 m); a 20 m/s truck to overtake in the two-lane section.",
        {"description": "Target: the whole route driven: the mandatory change off the ending lane before "
                        "1350 m, one overtake of the truck, no collision; jerk within 0.5 m/s^3 also where an arc "
                        "meets a straight without transition (a clothoid of L = sqrt(12 R) m shifts the line by "
                        "0.5 m and keeps v^3/(R L) <= 0.33 m/s^3 at 27.78 m/s). SUMO driving the ego itself: "
                        "2.2 m/s^3 at those corners.",
         **ROUTE_CHECKS, "overtakes": 1, **SMOOTH_COMFORT,
         "min_lane_change_s": 4, "max_lane_change_s": 9, "min_ttc_s": 3})


# osm_kinks: a smooth large-radius alignment (left border of a two-lane
# carriageway) digitised as OpenStreetMap motorways are: vertices every
# 10-50 m, displaced sideways so the polyline kinks by 1-5 degrees at each
# (plus the alignment's own turn between them), held within OSM_OFFSET_M of
# the alignment; edges split every 200-400 m. Seeded: the same net every run.
OSM_SEED = 11
OSM_PIECES = [(300.0, 0.0, 0.0), (800.0, 1.0 / 2500.0, 1.0 / 2500.0), (400.0, 0.0, 0.0),
              (900.0, -1.0 / 3000.0, -1.0 / 3000.0), (600.0, 0.0, 0.0)]
OSM_VERTEX_SPACING_M = (10.0, 50.0)
OSM_KINK_DEG = (1.0, 5.0)
# Within this of the alignment (lanes, offset with mitres, within 0.25 m of
# theirs) a smooth lane line exists that meets the corridor's 0.25 m tolerance.
OSM_OFFSET_M = 0.24
OSM_EDGE_M = (200.0, 400.0)
OSM_MERGE_AT_M = 1300.0  # the on-ramp joins here (a vertex at or after it)
OSM_PARALLEL_M = 300.0   # before it, its lane runs beside main lane 0 this long
OSM_ACCEL_LANE_M = 250.0


def kinked_steps(length, rng):
    """Vertex stations along the alignment and the vertices' sideways offsets.
    At each vertex the polyline turns (relative to the alignment) by a kink of
    random size in OSM_KINK_DEG and random side, drawn again until a step in
    OSM_VERTEX_SPACING_M keeps |offset| <= OSM_OFFSET_M; the step is then drawn
    from what is left. Big kinks come with short steps, as on digitised roads.
    (A kink that allows a step always exists, as |slope| <= 2 OSM_OFFSET_M /
    the shortest step = 2.75 degrees < the largest kink; 300 seeds checked.)"""
    low, high = (math.radians(a) for a in OSM_KINK_DEG)
    shortest, longest = OSM_VERTEX_SPACING_M
    stations, offsets, slope = [0.0], [0.0], 0.0
    while stations[-1] < length:
        e = offsets[-1]
        while True:
            new_slope = slope + rng.choice((-1.0, 1.0)) * rng.uniform(low, high)
            bound = math.copysign(OSM_OFFSET_M, new_slope)
            reach = (bound - e) / new_slope
            if reach >= shortest:
                break
        slope = new_slope
        step = rng.uniform(shortest, min(longest, reach))
        stations.append(stations[-1] + step)
        offsets.append(e + slope * step)
    # The last vertex on the alignment's end.
    stations[-1], offsets[-1] = length, 0.0
    if stations[-1] - stations[-2] < shortest:
        del stations[-2], offsets[-2]
    return stations, offsets


def offset_polyline(points, distance):
    """The polyline moved sideways by distance (left positive) with mitred
    vertices, so each segment stays parallel to its original."""
    out = []
    for i, (x, y) in enumerate(points):
        headings = []
        if i > 0:
            headings.append(math.atan2(y - points[i - 1][1], x - points[i - 1][0]))
        if i + 1 < len(points):
            headings.append(math.atan2(points[i + 1][1] - y, points[i + 1][0] - x))
        half_turn = 0.5 * (headings[-1] - headings[0])
        mean = headings[0] + half_turn
        scale = distance / math.cos(half_turn)
        out.append((x - math.sin(mean) * scale, y + math.cos(mean) * scale))
    return out


def kink_degrees(points):
    headings = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(points, points[1:])]
    return [abs(math.degrees(h1 - h0)) for h0, h1 in zip(headings, headings[1:])]


def write_osm_kinks():
    name = "osm_kinks"
    rng = random.Random(OSM_SEED)
    road = Alignment(OSM_PIECES)
    total = road.length()
    stations, offsets = kinked_steps(total, rng)
    smooth = [line[-1] for line in road.polylines(stations)]
    smooth.insert(0, (road.x, road.y))
    vertices = []
    for (x, y), s, e in zip(smooth, stations, offsets):
        heading = road.heading_at(s)
        vertices.append((x - math.sin(heading) * e, y + math.cos(heading) * e))
    # Edge boundaries: vertices 200-400 m apart, the merge and the end of its
    # acceleration lane among them.
    merge = next(i for i, s in enumerate(stations) if s >= OSM_MERGE_AT_M)
    accel_end = next(i for i, s in enumerate(stations) if s >= stations[merge] + OSM_ACCEL_LANE_M)
    splits = [0]
    for target in (merge, accel_end, len(stations) - 1):
        while stations[target] - stations[splits[-1]] > OSM_EDGE_M[1]:
            wanted = stations[splits[-1]] + rng.uniform(*OSM_EDGE_M)
            if stations[target] - wanted < OSM_EDGE_M[0]:
                wanted = 0.5 * (stations[splits[-1]] + stations[target])
            start = stations[splits[-1]]
            candidates = [i for i in range(splits[-1] + 1, target) if stations[i] - start <= OSM_EDGE_M[1]]
            splits.append(min(candidates, key=lambda i: abs(stations[i] - wanted)))
        splits.append(target)
    edge_ids = [f"main_{k}" for k in range(len(splits) - 1)]
    merge_edge = splits.index(merge)  # the edge that starts at the merge: three lanes
    # The ramp: its lane beside main lane 0 (a lane's width between their
    # centres) from OSM_PARALLEL_M before the merge, reached by a straight and a
    # R = 600 m right arc digitised as chords every 20-40 m.
    first = next(i for i, s in enumerate(stations) if s >= stations[merge] - OSM_PARALLEL_M)
    parallel = offset_polyline(vertices[first:merge + 1], -2 * LANE_WIDTH_M)
    join_heading = math.atan2(parallel[1][1] - parallel[0][1], parallel[1][0] - parallel[0][0])
    k = -1.0 / 600.0
    approach = ending_at([(150.0, 0.0, 0.0), (math.radians(12.0) / -k, k, k)], *parallel[0], join_heading)
    chords, s = [0.0], 0.0
    while s < approach.length() - 40.0:
        s += rng.uniform(20.0, 40.0)
        chords.append(s)
    chords.append(approach.length())
    ramp_points = [line[0] for line in approach.polylines(chords)] + parallel
    ramp_length = approach.length() + stations[merge] - stations[first]
    main_kinks = kink_degrees(vertices)
    steps = [b - a for a, b in zip(stations, stations[1:])]
    write_nodes(name, f"An OSM-like two-lane motorway (seed {OSM_SEED}): {len(vertices)} vertices "
                f"{min(steps):.0f}-{max(steps):.0f} m apart, kinks {min(main_kinks):.2f}-{max(main_kinks):.2f} degrees "
                f"(median {sorted(main_kinks)[len(main_kinks) // 2]:.2f}), at most {max(map(abs, offsets)):.2f} m off "
                "the smooth alignment (R = 2500 m left, R = 3000 m right).",
                [(f"n{k}", *vertices[i], "priority") for k, i in enumerate(splits)] +
                [("ramp_start", *ramp_points[0], "priority")])
    edges = []
    for k, (a, b) in enumerate(zip(splits, splits[1:])):
        lanes = 3 if k == merge_edge else 2
        edges.append((edge_ids[k], f"n{k}", f"n{k + 1}", lanes, RURAL_MPS, vertices[a:b + 1], ""))
    edges.append(("ramp", "ramp_start", f"n{merge_edge}", 1, RAMP_MPS, ramp_points, ""))
    write_edges(name, f"{len(edge_ids)} carriageway edges {min(stations[b] - stations[a] for a, b in zip(splits, splits[1:])):.0f}-"
                f"{max(stations[b] - stations[a] for a, b in zip(splits, splits[1:])):.0f} m long; '{edge_ids[merge_edge]}' has "
                f"three lanes, lane 0 the ramp's {stations[accel_end] - stations[merge]:.0f} m acceleration lane. The ramp "
                f"({ramp_length:.0f} m) runs with its lane {LANE_WIDTH_M:g} m right of main lane 0's centre, parallel "
                f"(same kinks), for its last {stations[merge] - stations[first]:.0f} m.", edges)
    before, accel, after = edge_ids[merge_edge - 1], edge_ids[merge_edge], edge_ids[merge_edge + 1]
    write_connections(name, "The ramp becomes the acceleration lane (lane 0), which ends without a connection.", [
        ("ramp", accel, 0, 0), (before, accel, 0, 1), (before, accel, 1, 2), (accel, after, 1, 0), (accel, after, 2, 1)])
    end_s = 150.0
    route = " ".join(edge_ids)
    ramp_route = "ramp " + " ".join(edge_ids[merge_edge:])
    body = [EGO_VTYPE, vtype("car", 27.5), vtype("ramp_car", 25.0),
            f'    <route id="through" edges="{route}"/>',
            f'    <route id="from_ramp" edges="{ramp_route}"/>',
            '    <vehicle id="ego" type="ego_car" route="through" depart="0" departLane="0" departPos="50" '
            'departSpeed="27"/>',
            '    <vehicle id="car_right" type="car" route="through" depart="0" departLane="0" departPos="150" '
            'departSpeed="27.5"/>',
            '    <vehicle id="car_left" type="car" route="through" depart="0" departLane="1" departPos="120" '
            'departSpeed="27.5"/>']
    # Ramp cars timed to drive beside the ego along the parallel stretch.
    for n, depart in enumerate((20.0, 24.0, 29.0)):
        body.append(f'    <vehicle id="ramp_car_{n}" type="ramp_car" route="from_ramp" depart="{depart:g}" '
                    'departLane="0" departPos="0" departSpeed="22"/>')
    write_routes(name, "The ego on main lane 0 passes the ramp's parallel stretch while three ramp cars drive "
                 "beside it there; two cars on the carriageway.", body)
    write_run_files(name, end_s,
        f"OSM-like motorway (for the corridor's smoothing and mapping tests): {total:.0f} m of two lanes over "
        f"{len(edge_ids)} edges, polylines kinking by 1-5 degrees every 10-50 m around a R = 2500 m / 3000 m "
        f"alignment; an on-ramp whose lane runs right beside main lane 0 (centres {LANE_WIDTH_M:g} m apart) for "
        f"{stations[merge] - stations[first]:.0f} m before it joins; the ego drives the carriageway through, past "
        "ramp cars.",
        {"description": "Target: never mapped onto the ramp's edge (or any lane off the route), the route "
                        "completed, no collision; vehicle-frame 0.5 s-average jerk within 1 m/s^3 over the "
                        "kinked polylines (SUMO driving the ego itself follows them literally: tens of m/s^3, "
                        "see README). A smooth line within 0.25 m of every lane exists: the vertices lie within "
                        f"{OSM_OFFSET_M:g} m of the alignment.",
         **ROUTE_CHECKS, "max_a_lat": 1.0, "max_avg_j_lat": 1.0, "min_ttc_s": 3})


# minor_junction: a side road joins a one-lane main road at a priority
# junction with no acceleration lane; the ego turns right onto the main road.
MINOR_JUNCTION_PLATOON = 12  # main-road cars 2.5 s apart, then a gap of 25 s


def write_minor_junction():
    name = "minor_junction"
    write_nodes(name, "A main road east along y = 0 through the priority junction 'j'; a side road from the south.",
                [("w", 0.0, 0.0, "priority"), ("j", 400.0, 0.0, "priority"), ("e", 900.0, 0.0, "priority"),
                 ("s", 400.0, -300.0, "priority")])
    write_edges(name, "The main road has priority 3, the side road 1: the side road's connections are minor.", [
        ("main_in", "w", "j", 1, RURAL_MPS, None, ' priority="3"'),
        ("main_out", "j", "e", 1, RURAL_MPS, None, ' priority="3"'),
        ("side", "s", "j", 1, RURAL_MPS, None, ' priority="1"')])
    write_connections(name, "Straight on along the main road; a right turn from the side road onto it.",
                      [("main_in", "main_out", 0, 0), ("side", "main_out", 0, 0)])
    end_s = 90.0
    body = [EGO_VTYPE, vtype("car", RURAL_MPS),
            '    <route id="main" edges="main_in main_out"/>',
            '    <route id="turn" edges="side main_out"/>',
            '    <vehicle id="ego" type="ego_car" route="turn" depart="0" departLane="0" departPos="150" '
            'departSpeed="10"/>']
    body += [f'    <vehicle id="main_{i}" type="car" route="main" depart="{2.5 * i:g}" departLane="0" '
             f'departPos="0" departSpeed="{RURAL_MPS:g}"/>' for i in range(MINOR_JUNCTION_PLATOON)]
    body += [f'    <vehicle id="late_{i}" type="car" route="main" depart="{2.5 * (MINOR_JUNCTION_PLATOON + i) + 25:g}" '
             f'departLane="0" departPos="0" departSpeed="{RURAL_MPS:g}"/>' for i in range(4)]
    write_routes(name, f"The ego on the side road reaches the junction while a platoon of {MINOR_JUNCTION_PLATOON} "
                 "cars 2.5 s apart passes on the main road; a gap of 25 s follows, then four more cars.", body)
    write_run_files(name, end_s,
        "Minor junction: the ego on a side road turns right onto a one-lane main road at a priority junction with "
        f"no acceleration lane, while a platoon of {MINOR_JUNCTION_PLATOON} cars 2.5 s apart passes at "
        f"{RURAL_MPS:g} m/s: it yields (stops at the junction's entry) until the gap after the platoon.",
        {"description": "Target: yields to the main road's traffic: no collision or overlap, the route completed "
                        "through the gap after the platoon, no lane change.",
         **ROUTE_CHECKS, "lane_changes": 0, "end_lane": 0})

# motorway_fleet (issue #12): many vehicles at once for fleet runs. 5 km of three
# lanes over two straight edges; cars with a spread of desired speeds and a few
# trucks enter as flows. Measured with plain sumo (docs/fleet.md): about 300
# vehicles on the road once the first have reached its end.
FLEET_EDGE_M = 2500.0
FLEET_CARS_PER_H = 5800
FLEET_TRUCKS_PER_H = 400
FLEET_END_S = 600.0


def write_motorway_fleet():
    name = "motorway_fleet"
    write_nodes(name, f"A straight three-lane motorway east along y = 0 (its left border), {2 * FLEET_EDGE_M:g} m.", [
        ("west", 0.0, 0.0, "priority"), ("middle", FLEET_EDGE_M, 0.0, "priority"),
        ("east", 2 * FLEET_EDGE_M, 0.0, "priority")])
    write_edges(name, f"Two {FLEET_EDGE_M:g} m edges of three {LANE_WIDTH_M:g} m lanes.", [
        ("motorway_west", "west", "middle", 3, MOTORWAY_MPS, None, ""),
        ("motorway_east", "middle", "east", 3, MOTORWAY_MPS, None, "")])
    body = [
        # Desired speeds: the limit times a factor ~ N(1, 0.1) cut to [0.8, 1.2] (cars), N(1, 0.05) (trucks).
        '    <vType id="car" vClass="passenger" length="4.6" width="1.8" maxSpeed="45" accel="2.6" decel="4.5" '
        'sigma="0.2" speedFactor="normc(1,0.1,0.8,1.2)"/>',
        '    <vType id="truck" vClass="truck" length="12" width="2.5" maxSpeed="25" accel="1.0" decel="4.0" '
        'sigma="0.2" speedFactor="normc(1,0.05,0.9,1.1)"/>',
        '    <route id="through" edges="motorway_west motorway_east"/>',
        f'    <flow id="cars" type="car" route="through" begin="0" end="{FLEET_END_S:g}" '
        f'vehsPerHour="{FLEET_CARS_PER_H}" departLane="free" departPos="base" departSpeed="max"/>',
        f'    <flow id="trucks" type="truck" route="through" begin="1" end="{FLEET_END_S:g}" '
        f'vehsPerHour="{FLEET_TRUCKS_PER_H}" departLane="0" departPos="base" departSpeed="max"/>']
    write_routes(name, f"Cars ({FLEET_CARS_PER_H} per hour, on the freest lane) and trucks ({FLEET_TRUCKS_PER_H} per "
                 "hour, on lane 0) from the west end, at the highest safe speed.", body)
    write_run_files(name, FLEET_END_S,
        f"Fleet motorway: {2 * FLEET_EDGE_M / 1000:g} km of three straight lanes over two edges; cars "
        f"({FLEET_CARS_PER_H}/h, desired speeds 0.8-1.2 x {MOTORWAY_MPS:g} m/s) and trucks "
        f"({FLEET_TRUCKS_PER_H}/h, 25 m/s) enter as flows and keep about 300 vehicles on the road after the "
        "warm-up. For runs where ccpilot drives many of them (--ego-share, --ego-type).",
        {"description": "Target at --ego-share 0.3, over the first 300 s (the road full from about 200 s on): "
                        "no collision or footprint overlap in the whole fleet, every controlled vehicle's peak "
                        "0.5 s-average lateral jerk within 0.5 m/s^3 on the straight road.",
         "ego_share": 0.3, "end": 300, "fleet_min_controlled": 100, "fleet_collisions": 0,
         "fleet_footprint_overlaps": 0, "fleet_max_avg_j_lat": 0.5},
        ego="cars.0")


def netconvert(scenario, extra_inputs=()):
    """Builds <scenario>.net.xml. netconvert stamps the time into the file's
    header comment: a net that differs from the one on disk only there is left
    as it was, so regenerating leaves every unchanged file byte-identical."""
    directory = HERE / scenario
    net = directory / f"{scenario}.net.xml"
    before = net.read_bytes() if net.exists() else None
    inputs = []
    for option, suffix in extra_inputs:
        inputs += [option, f"{scenario}{suffix}"]
    subprocess.run(
        ["netconvert",
         "--node-files", f"{scenario}.nod.xml",
         "--edge-files", f"{scenario}.edg.xml",
         *inputs,
         "--output-file", f"{scenario}.net.xml",
         # Keep the coordinates of the node files: x east, y north as written.
         "--offset.disable-normalization", "true",
         "--no-turnarounds", "true",
         # Lane shapes feed curvature estimates: keep sub-millimetre vertices.
         "--precision", "6",
         "--output.street-names", "false"],
        cwd=directory, check=True,
        # Without SUMO_HOME netconvert validates against the web schemas (no network here).
        env={**os.environ, "SUMO_HOME": os.environ.get("SUMO_HOME", "/usr/share/sumo")})
    if before is not None and without_timestamp(net.read_bytes()) == without_timestamp(before):
        net.write_bytes(before)


def without_timestamp(net_bytes):
    return re.sub(rb"<!-- generated on [^\n]* by Eclipse SUMO", b"", net_bytes, count=1)


CONNECTIONS = ("--connection-files", ".con.xml")
TRAFFIC_LIGHTS = ("--tllogic-files", ".tll.xml")


def build_networks():
    for scenario in ("highway_overtake", "lane_change", "curved_highway", "dense_traffic", "motorway_fleet"):
        netconvert(scenario)
    for scenario in ("motorway_merge", "motorway_exit", "lane_drop", "long_route", "osm_kinks"):
        netconvert(scenario, [CONNECTIONS])
    netconvert("single_lane")
    netconvert("minor_junction", [CONNECTIONS])
    netconvert("ramp_meter", [CONNECTIONS, TRAFFIC_LIGHTS])


if __name__ == "__main__":
    write_curved_edges()
    write_dense_routes()
    write_motorway_merge()
    write_motorway_exit()
    write_lane_drop()
    write_single_lane()
    write_ramp_meter()
    write_long_route()
    write_osm_kinks()
    write_minor_junction()
    write_motorway_fleet()
    build_networks()
