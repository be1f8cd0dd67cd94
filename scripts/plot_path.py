#!/usr/bin/python3
"""Plot paths printed by `ccpilot plan ... --sample STEP` into a PNG.

Each input (a file, or - for stdin) holds one JSON object (the pretty-printed
single-query output) or JSON lines (`--batch` output). Every plan becomes one
row: the path in the x-y plane with start and goal arrows, and its curvature
profile κ(s). Usage:

    build/ccpilot plan --start 0,0,0,0 --goal 10,2,0,0 --sample 0.05 > lane.json
    /usr/bin/python3 scripts/plot_path.py lane.json --label "lane change" -o lane.png
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402


def read_plans(source):
    """All plan objects in one input: a single JSON document or JSON lines."""
    text = sys.stdin.read() if source == "-" else open(source, encoding="utf-8").read()
    try:
        document = json.loads(text)
        return document if isinstance(document, list) else [document]
    except json.JSONDecodeError:
        return [json.loads(line) for line in text.splitlines() if line.strip()]


def curvature_profile(plan):
    """Exact κ(s) corners from the segments: κ is linear on each one."""
    s, kappa = [0.0], [plan["start"]["kappa"]]
    for segment in plan["segments"]:
        s.append(s[-1] + segment["length"])
        kappa.append(segment["kappa"] + segment["sigma"] * segment["length"])
    return s, kappa


def pose_text(q):
    return f"({q['x']:g}, {q['y']:g}, {q['theta']:.3g} rad, {q['kappa']:g} 1/m)"


def draw_arrow(ax, q, size, colour, label):
    """A heading arrow from q; its invisible tip keeps the arrow inside the axes."""
    tip = (q["x"] + size * math.cos(q["theta"]), q["y"] + size * math.sin(q["theta"]))
    ax.annotate("", xy=tip, xytext=(q["x"], q["y"]), annotation_clip=False,
                arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 2, "mutation_scale": 18})
    ax.plot([tip[0]], [tip[1]], alpha=0.0)
    ax.plot([q["x"]], [q["y"]], "o", color=colour, label=label)


def draw_plan(ax_path, ax_kappa, plan, label):
    points = plan["points"]
    xs = [p["x"] for p in points]
    ys = [p["y"] for p in points]
    extent = max(max(xs) - min(xs), max(ys) - min(ys), 1e-9)
    ax_path.plot(xs, ys, "-", color="tab:blue", lw=2, label="path")
    draw_arrow(ax_path, plan["start"], 0.12 * extent, "tab:green", "start")
    draw_arrow(ax_path, plan["goal"], 0.12 * extent, "tab:red", "goal")
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.set_xlabel("x [m]")
    ax_path.set_ylabel("y [m]")
    ax_path.grid(True, alpha=0.3)
    ax_path.legend(loc="best", fontsize="small")
    ax_path.set_title(f"{label}: L = {plan['length']:.4g} m, {len(plan['segments'])} segments", fontsize="medium")

    s, kappa = curvature_profile(plan)
    ax_kappa.plot(s, kappa, "-", color="tab:purple", lw=2)
    for joint in s[1:-1]:
        ax_kappa.axvline(joint, color="grey", lw=0.6, ls=":")
    ax_kappa.axhline(0.0, color="black", lw=0.6)
    ax_kappa.set_xlabel("s [m]")
    ax_kappa.set_ylabel("κ [1/m]")
    ax_kappa.grid(True, alpha=0.3)
    ax_kappa.set_title(f"{pose_text(plan['start'])} → {pose_text(plan['goal'])}", fontsize="small")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("inputs", nargs="*", default=["-"], help="JSON files, or - for stdin (default)")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--label", action="append", default=[],
                        help="name of each plan, in order (repeat the option)")
    args = parser.parse_args()

    plans = [plan for source in args.inputs for plan in read_plans(source)]
    drawable = []
    for number, plan in enumerate(plans, start=1):
        if plan.get("status") != "ok":
            print(f"plot_path.py: plan {number} is {plan.get('status')}: {plan.get('message')}; skipped",
                  file=sys.stderr)
        elif not plan.get("points"):
            print(f"plot_path.py: plan {number} has no points (run ccpilot plan with --sample STEP); skipped",
                  file=sys.stderr)
        else:
            label = args.label[number - 1] if number <= len(args.label) else f"plan {number}"
            drawable.append((plan, label))
    if not drawable:
        sys.exit("plot_path.py: nothing to plot")

    figure, axes = plt.subplots(len(drawable), 2, figsize=(12, 4.2 * len(drawable)), squeeze=False,
                                gridspec_kw={"width_ratios": [1.3, 1]})
    for row, (plan, label) in zip(axes, drawable):
        draw_plan(row[0], row[1], plan, label)
    figure.tight_layout()
    figure.savefig(args.output, dpi=110)


if __name__ == "__main__":
    main()
