#!/usr/bin/python3
"""Plots of one `ccpilot run` output directory, from what SUMO executed.

    /usr/bin/python3 scripts/plot_run.py RUN_DIR

reads RUN_DIR/series.csv (the ego's comfort series from SUMO's fcd, written by
the run), lanes.json and summary.json, and writes
  RUN_DIR/path.png     the ego's path over the drivable lanes' lines,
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


def lane_lines(lane):
    """Centre and the two edges of a lane from its sampled centre (x, y) points."""
    centre = np.array(lane["centre"], dtype=float)
    tangent = np.gradient(centre, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])  # to the left
    half = 0.5 * lane["width"]
    return centre, centre + half * normal, centre - half * normal


def plot_path(series, lanes, summary, out):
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
    ax.plot(x, y, color="C0", lw=1.6, label=f"ego ({summary.get('controller', '?')}), SUMO's fcd")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{summary.get('scenario', '')}: ego path over the drivable lanes (front bumper)")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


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
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_run.py: {e}")
    plot_path(series, lanes, summary, os.path.join(run_dir, "path.png"))
    plot_lateral(series, lanes, summary, os.path.join(run_dir, "lateral.png"))
    for name in ("path.png", "lateral.png"):
        print(os.path.join(run_dir, name))


if __name__ == "__main__":
    main()
