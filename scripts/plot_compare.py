#!/usr/bin/python3
"""Overlay plots of a `ccpilot compare` directory, one line per controller.

    /usr/bin/python3 scripts/plot_compare.py DIR --controllers dcc,pp,... [--title T]

reads DIR/<controller>/series.csv and summary.json (SUMO's fcd through the
metrics module, written by each run) and writes
  DIR/compare_lateral.png  lateral offset, a_lat and j_lat against time (road frame;
                           a_lat and j_lat on a symmetric log scale: they span 4 decades),
  DIR/compare_peaks.png    peak |a_lat|, peak |j_lat| and peak 0.5 s average |j_lat| (log scale).
Fleet runs (summary.json has "fleet"; no series.csv) give instead
  DIR/compare_fleet.png    the controlled vehicles' peak 0.5 s average |j_lat| (95th percentile
                           and max) and max peak |a_lat| (log scale), and the mean speed and
                           lane-change rate of the controlled and the uncontrolled vehicles.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_run import read_series  # noqa: E402  (same directory)


def bar_text(value):
    if value != value:  # nan: no vehicle to take it over
        return "—"
    return f"{value:.0f}" if value >= 1000 else f"{value:.3g}"


def plot_fleet(directory, title, summaries):
    """Bars per controller of what the fleet's vehicles executed (summary "fleet")."""
    names = list(summaries)
    nan = float("nan")

    def number(value):
        return nan if value is None else float(value)

    def statistic(summary, figure, which):
        return number(summary["fleet"]["statistics"]["controlled"][figure][which])

    def traffic(summary, group, figure):
        figures = (summary["fleet"]["traffic"] or {}).get(group, {})
        if not figures.get("vehicle_steps"):  # rates of no vehicle
            return nan
        return number(figures.get(figure))

    colours = [f"C{i}" for i in range(len(names))]
    fig, axes = plt.subplots(1, 5, figsize=(20, 4.5))
    per_vehicle = [("peak_avg_abs_j_lat", "p95", "controlled: p95 of peak 0.5 s avg |j_lat| [m/s³]"),
                   ("peak_avg_abs_j_lat", "max", "controlled: max peak 0.5 s avg |j_lat| [m/s³]"),
                   ("peak_abs_a_lat", "max", "controlled: max peak |a_lat| [m/s²]")]
    for ax, (figure, which, label) in zip(axes, per_vehicle):
        values = [statistic(summaries[c], figure, which) for c in names]
        bars = ax.bar(names, values, color=colours)
        ax.bar_label(bars, labels=[bar_text(v) for v in values], fontsize=8)
        if any(v > 0 for v in values):
            ax.set_yscale("log")
        ax.set_title(label, fontsize=9)
        ax.tick_params(axis="x", rotation=30)
    width = 0.4
    positions = range(len(names))
    for ax, (figure, label) in zip(axes[3:], [("mean_speed_mps", "mean speed [m/s]"),
                                                ("lane_changes_per_km_h", "lane changes [1/(km·h)]")]):
        for k, group in enumerate(("controlled", "uncontrolled")):
            values = [traffic(summaries[c], group, figure) for c in names]
            bars = ax.bar([p + (k - 0.5) * width for p in positions], values, width, label=group,
                          color="C0" if group == "controlled" else "C7")
            ax.bar_label(bars, labels=[bar_text(v) for v in values], fontsize=7)
        ax.set_xticks(list(positions), names, rotation=30)
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=7, loc="lower right")
    counts = ", ".join(f"{c} {len(summaries[c]['fleet']['controlled'])}" for c in names)
    fig.suptitle(f"{title}: fleet by controller (vehicles controlled: {counts})")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "compare_fleet.png"), dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--controllers", required=True, help="comma-separated subdirectories of DIR")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    controllers = [c for c in args.controllers.split(",") if c]
    summaries = {}
    try:
        for c in controllers:
            with open(os.path.join(args.dir, c, "summary.json")) as f:
                summaries[c] = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_compare.py: {e}")
    fleet = ["fleet" in s for s in summaries.values()]
    if any(fleet) and not all(fleet):
        sys.exit("plot_compare.py: fleet runs and single-ego runs mix: " + ", ".join(summaries))
    if all(fleet):
        plot_fleet(args.dir, args.title, summaries)
        print(os.path.join(args.dir, "compare_fleet.png"))
        return
    runs = {}
    try:
        for c in controllers:
            runs[c] = (read_series(os.path.join(args.dir, c, "series.csv")), summaries[c])
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_compare.py: {e}")

    fig, (offset, accel, jerk) = plt.subplots(3, 1, figsize=(11, 9), sharex=True)
    for i, (c, (series, _)) in enumerate(runs.items()):
        style = dict(color=f"C{i}", lw=1.8 if c == "dcc" else 1.1, label=c)
        offset.plot(series["t"], series["road_offset"], **style)
        accel.plot(series["t"], series["road_a_lat"], **style)
        jerk.plot(series["t"], series["road_j_lat"], **style)
    offset.set_ylabel("lateral offset [m]")
    accel.set_ylabel("a_lat [m/s²]")
    jerk.set_ylabel("j_lat [m/s³]")
    accel.set_yscale("symlog", linthresh=1.0)
    jerk.set_yscale("symlog", linthresh=1.0)
    jerk.set_xlabel("t [s]")
    # Show the manoeuvres, not a long quiet tail.
    ends = [c["end_t"] for _, summary in runs.values() for c in summary.get("lane_changes", [])]
    if ends:
        jerk.set_xlim(0.0, min(max(s["t"][-1] for s, _ in runs.values()), max(ends) + 8.0))
    offset.legend(loc="best", ncol=len(runs))
    for ax in (offset, accel, jerk):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"{args.title}: executed lateral motion by controller (SUMO's fcd, road frame)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "compare_lateral.png"), dpi=110)
    plt.close(fig)

    figures = [("peak_abs_a_lat", "peak |a_lat| [m/s²]"), ("peak_abs_j_lat", "peak |j_lat| [m/s³]"),
               ("peak_avg_j_lat_0_5s", "peak 0.5 s avg |j_lat| [m/s³]")]
    fig, axes = plt.subplots(1, len(figures), figsize=(13, 4))
    names = list(runs)
    for ax, (key, label) in zip(axes, figures):
        values = [runs[c][1]["road_frame"][key] for c in names]
        bars = ax.bar(names, values, color=[f"C{i}" for i in range(len(names))])
        ax.bar_label(bars, labels=[f"{v:.0f}" if v >= 1000 else f"{v:.3g}" for v in values], fontsize=8)
        ax.set_yscale("log")
        ax.set_title(label)
        ax.tick_params(axis="x", rotation=30)
    fig.suptitle(f"{args.title}: peak lateral figures (road frame, log scale)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.dir, "compare_peaks.png"), dpi=110)
    plt.close(fig)
    for name in ("compare_lateral.png", "compare_peaks.png"):
        print(os.path.join(args.dir, name))


if __name__ == "__main__":
    main()
