#!/usr/bin/python3
"""Plots of one `ccpilot run` output directory, from what SUMO executed.

    /usr/bin/python3 scripts/plot_run.py RUN_DIR

reads RUN_DIR/series.csv (the ego's comfort series from SUMO's fcd, written by
the run), lanes.json, summary.json and fcd.xml, and writes
  RUN_DIR/path.png     the ego's path over the drivable lanes' lines, with the
                       vehicles it interacted with (those it overtook, and those
                       on the lanes of a lane change within 150 m of it while
                       the change ran) while within 150 m of it, time marks
                       every 5 s on each trace,
  RUN_DIR/lateral.png  lateral offset, a_lat and j_lat against time, lane changes shaded.
Lateral figures are road-frame (derivatives of the offset from the reference
lane centre); the 0.5 s average of |j_lat| is the vehicle-frame one the series
holds. Nothing is recomputed here.
"""
import argparse
import csv
import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path} has no samples")
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


# A vehicle this close to the ego on a lane change's lanes while it runs is one
# whose gap the change was judged against (the controller checks gaps over tens of metres).
INTERACTION_RANGE_M = 150.0
TIME_MARK_S = 5.0


def read_fcd(path):
    """{vehicle id: {"t", "x", "y", "lane"}} as numpy arrays / lists, from SUMO's fcd.xml."""
    traces = {}
    for _, node in ET.iterparse(path, events=("end",)):
        if node.tag != "timestep":
            continue
        t = float(node.get("time"))
        for v in node.iter("vehicle"):
            trace = traces.setdefault(v.get("id"), {"t": [], "x": [], "y": [], "lane": []})
            trace["t"].append(t)
            trace["x"].append(float(v.get("x")))
            trace["y"].append(float(v.get("y")))
            trace["lane"].append(v.get("lane", ""))
        node.clear()
    for trace in traces.values():
        for key in ("t", "x", "y"):
            trace[key] = np.array(trace[key])
    return traces


def lane_index(lane_id):
    """SUMO lane ids are <edge>_<index>."""
    tail = lane_id.rsplit("_", 1)[-1]
    return int(tail) if tail.isdigit() else None


def interacting_vehicles(traces, summary):
    """Ids of the vehicles the ego overtook or changed lanes next to (see INTERACTION_RANGE_M)."""
    ego_id = summary.get("ego", "")
    ids = {v for o in summary.get("fcd", {}).get("overtakes", []) for v in o.get("vehicles", [])}
    ego = traces.get(ego_id)
    if ego is None:
        return sorted(ids)
    for change in summary.get("lane_changes", []):
        lanes = {change.get("from_lane"), change.get("to_lane")}
        during = (ego["t"] >= change["start_t"]) & (ego["t"] <= change["end_t"])
        ego_at = dict(zip(np.round(ego["t"][during], 3), zip(ego["x"][during], ego["y"][during])))
        for vid, trace in traces.items():
            if vid == ego_id or vid in ids:
                continue
            for t, x, y, lane in zip(trace["t"], trace["x"], trace["y"], trace["lane"]):
                at = ego_at.get(round(t, 3))
                if at and lane_index(lane) in lanes and np.hypot(x - at[0], y - at[1]) <= INTERACTION_RANGE_M:
                    ids.add(vid)
                    break
    return sorted(ids)


def mark_times(ax, t, x, y, color, keep, above):
    """A dot and its time every TIME_MARK_S on a trace; the ego's times above it, others' below."""
    marks = np.arange(np.ceil(t.min() / TIME_MARK_S) * TIME_MARK_S, t.max() + 1e-9, TIME_MARK_S)
    for mark in marks:
        i = int(np.argmin(np.abs(t - mark)))
        if abs(t[i] - mark) > 1e-6 or not keep[i]:
            continue
        ax.plot(x[i], y[i], "o", color=color, ms=4)
        ax.annotate(f"{mark:g} s", (x[i], y[i]), textcoords="offset points", xytext=(0, 6 if above else -12),
                    ha="center", fontsize=7, color=color)


def lane_lines(lane):
    """Centre and the two edges of a lane from its sampled centre (x, y) points."""
    centre = np.array(lane["centre"], dtype=float)
    tangent = np.gradient(centre, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])  # to the left
    half = 0.5 * lane["width"]
    return centre, centre + half * normal, centre - half * normal


def plot_path(series, lanes, summary, traces, out):
    x, y = series["x"], series["y"]
    margin = 50.0
    inside = lambda p: (p[:, 0] > x.min() - margin) & (p[:, 0] < x.max() + margin) & \
        (p[:, 1] > y.min() - margin) & (p[:, 1] < y.max() + margin)
    fig, ax = plt.subplots(figsize=(11, 4))
    for lane in lanes:
        centre, left, right = lane_lines(lane)
        keep = inside(centre)
        ax.plot(centre[keep, 0], centre[keep, 1], color="0.7", lw=0.8, ls="--")
        for edge in (left, right):
            ax.plot(edge[keep, 0], edge[keep, 1], color="0.3", lw=1.0)
    drawn = []
    for n, vid in enumerate(interacting_vehicles(traces, summary)):
        trace = traces[vid]
        # Drawn while it is within INTERACTION_RANGE_M of the ego: who was where around it.
        near = np.hypot(trace["x"] - np.interp(trace["t"], series["t"], x),
                        trace["y"] - np.interp(trace["t"], series["t"], y)) <= INTERACTION_RANGE_M
        keep = near & (trace["t"] >= series["t"].min()) & (trace["t"] <= series["t"].max())
        if not keep.any():
            continue
        color = f"C{n + 1}"
        drawn.append(vid)
        ax.plot(np.where(keep, trace["x"], np.nan), np.where(keep, trace["y"], np.nan), color=color, lw=1.2,
                label=vid)
        mark_times(ax, trace["t"], trace["x"], trace["y"], color, keep, above=False)
    ax.plot(x, y, color="C0", lw=1.6, label=f"ego ({summary.get('controller', '?')}), SUMO's fcd")
    mark_times(ax, series["t"], x, y, "C0", np.ones(len(x), dtype=bool), above=True)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{summary.get('scenario', '')}: ego path and the vehicles it interacted with over the drivable "
                 f"lanes (front bumpers, dots every {TIME_MARK_S:g} s)")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return drawn


def plot_lateral(series, lanes, summary, out):
    t = series["t"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    offset, accel, jerk = axes
    offset.plot(t, series["road_offset"], color="C0")
    for lane in lanes:
        offset.axhline(lane["offset"], color="0.6", lw=0.8, ls="--")
    offset.set_ylabel("lateral offset [m]")
    accel.plot(t, series["road_a_lat"], color="C1", label="road frame")
    accel.plot(t, series["a_lat"], color="C2", lw=0.8, ls=":", label="vehicle frame")
    accel.set_ylabel("a_lat [m/s²]")
    accel.legend(loc="upper right")
    jerk.plot(t, series["road_j_lat"], color="C3", label="j_lat, road frame")
    jerk.plot(t, series["j_lat_avg_0_5s"], color="C4", lw=0.9, label="0.5 s average of |j_lat|, vehicle frame")
    jerk.set_ylabel("j_lat [m/s³]")
    jerk.set_xlabel("t [s]")
    jerk.legend(loc="upper right")
    for change in summary.get("lane_changes", []):
        for ax in axes:
            ax.axvspan(change["start_t"], change["end_t"], color="0.85", zorder=0)
    road = summary.get("road_frame", {})
    fig.suptitle(f"{summary.get('scenario', '')} ({summary.get('controller', '?')}): peak |a_lat| "
                 f"{road.get('peak_abs_a_lat', float('nan')):.3g} m/s², peak 0.5 s avg |j_lat| "
                 f"{road.get('peak_avg_j_lat_0_5s', float('nan')):.3g} m/s³ (road frame; lane changes shaded)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    run_dir = parser.parse_args().run_dir
    try:
        series = read_series(os.path.join(run_dir, "series.csv"))
        with open(os.path.join(run_dir, "lanes.json")) as f:
            lanes = json.load(f)
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
        traces = read_fcd(os.path.join(run_dir, "fcd.xml"))
    except (OSError, ValueError, KeyError, ET.ParseError) as e:
        sys.exit(f"plot_run.py: {e}")
    drawn = plot_path(series, lanes, summary, traces, os.path.join(run_dir, "path.png"))
    plot_lateral(series, lanes, summary, os.path.join(run_dir, "lateral.png"))
    for name in ("path.png", "lateral.png"):
        print(os.path.join(run_dir, name))
    print("other vehicles on path.png: " + (", ".join(drawn) if drawn else "none"))


if __name__ == "__main__":
    main()
