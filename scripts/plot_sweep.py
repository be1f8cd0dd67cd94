#!/usr/bin/python3
"""Each figure of a `ccpilot sweep` against each swept parameter.

    /usr/bin/python3 scripts/plot_sweep.py DIR/sweep.csv --params j_lat_max,a_lat_max [-o DIR]

writes sweep_<parameter>.png (next to the CSV unless -o): one panel per figure,
the parameter on the x axis and one line per combination of the other
parameters. Runs whose status is not "ok" are left out (and counted in the title).
A sweep of fleet runs (its CSV has the fleet columns: `controlled`, ...) plots the
fleet's figures instead: vehicles controlled, the controlled vehicles' peak 0.5 s
average |j_lat| (95th percentile and max) and peak |a_lat|, and the mean speed and
lane-change rate of the controlled and the uncontrolled vehicles.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SINGLE_EGO_FIGURES = [
    ("peak_abs_a_lat", "peak |a_lat| [m/s²]"),
    ("peak_abs_j_lat", "peak |j_lat| [m/s³]"),
    ("peak_avg_j_lat_0_5s", "peak 0.5 s avg |j_lat| [m/s³]"),
    ("rms_j_lat", "RMS j_lat [m/s³]"),
    ("mean_lane_change_s", "mean lane change [s]"),
    ("overtake_s", "overtake [s]"),
    ("min_gap_m", "min gap [m]"),
    ("min_ttc_s", "min TTC [s]"),
]
FLEET_FIGURES = [
    ("controlled", "vehicles controlled"),
    ("controlled_peak_avg_j_lat_p95", "controlled: p95 of peak 0.5 s avg |j_lat| [m/s³]"),
    ("controlled_peak_avg_j_lat_max", "controlled: max peak 0.5 s avg |j_lat| [m/s³]"),
    ("controlled_peak_abs_a_lat_max", "controlled: max peak |a_lat| [m/s²]"),
    ("controlled_mean_speed_mps", "controlled: mean speed [m/s]"),
    ("uncontrolled_mean_speed_mps", "uncontrolled: mean speed [m/s]"),
    ("controlled_lane_changes_per_km_h", "controlled: lane changes [1/(km·h)]"),
    ("uncontrolled_lane_changes_per_km_h", "uncontrolled: lane changes [1/(km·h)]"),
]


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--params", required=True, help="comma-separated swept parameter columns")
    parser.add_argument("-o", "--out-dir")
    args = parser.parse_args()
    params = [p for p in args.params.split(",") if p]
    out_dir = args.out_dir or os.path.dirname(os.path.abspath(args.csv))
    try:
        with open(args.csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_sweep.py: {e}")
    missing = [p for p in params if rows and p not in rows[0]]
    if missing:
        sys.exit(f"plot_sweep.py: {args.csv} has no column {', '.join(missing)}")
    fleet = bool(rows) and "controlled" in rows[0]
    figures = FLEET_FIGURES if fleet else SINGLE_EGO_FIGURES
    ok = [r for r in rows if r["status"] == "ok"]
    left_out = len(rows) - len(ok)

    for param in params:
        values = list(dict.fromkeys(r[param] for r in rows))  # order of first appearance
        numeric = all(as_number(v) is not None for v in values)
        position = {v: (as_number(v) if numeric else i) for i, v in enumerate(values)}
        others = [p for p in params if p != param]
        groups = {}
        for r in ok:
            key = ", ".join(f"{p}={r[p]}" for p in others)
            groups.setdefault(key, []).append(r)
        fig, axes = plt.subplots(2, 4, figsize=(16, 7))
        for ax, (column, label) in zip(axes.flat, figures):
            for i, (key, group) in enumerate(groups.items()):
                points = sorted((position[r[param]], float(r[column])) for r in group if r[column] != "")
                if points:
                    xs, ys = zip(*points)
                    ax.plot(xs, ys, marker="o", color=f"C{i % 10}", label=key or None)
            ax.set_title(label, fontsize=10)
            ax.set_xlabel(param)
            if not numeric:
                ax.set_xticks(range(len(values)), values, rotation=30)
            ax.grid(True, alpha=0.3)
            ax.ticklabel_format(axis="y", useOffset=False, style="plain")
        if others:
            axes.flat[0].legend(fontsize=7)
        note = f" ({left_out} runs not ok, left out)" if left_out else ""
        kind = "fleet figures" if fleet else "figures"
        fig.suptitle(f"sweep: {kind} against {param}{note}")
        fig.tight_layout()
        out = os.path.join(out_dir, f"sweep_{param}.png")
        fig.savefig(out, dpi=100)
        plt.close(fig)
        print(out)


if __name__ == "__main__":
    main()
