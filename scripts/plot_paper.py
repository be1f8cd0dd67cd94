#!/usr/bin/python3
"""Draw the figures of `ccpilot paper` from the files its runs wrote.

Called by the tool with one argument, a JSON manifest {"figures": [...]}; each
figure is one of
  {"kind": "run", "dir": D}: D/path.png, D/kappa.png, D/sigma.png of one run
      (D holds trajectory.csv, reference.csv and summary.json);
  {"kind": "overview", "output": F, "title": T, "runs": [{"dir", "label"}]}:
      paths, κ(s) and σ(s) of several runs in one figure;
  {"kind": "paths", "output": F, "title": T, "groups": [{"title", "runs"}]}:
      one column per group (DCC, pure pursuit): paths over the reference, κ(s);
  {"kind": "sweep", "output": F, "title": T, "series": [{"label", "x",
      "overshoot", "settling"}]}: overshoot and settling distance against LA;
  {"kind": "bounds", "output": F, "title": T, "kappa_max": [..], "sigma_max":
      [..], "extent": [[D]], "claims": [{"title", "holds": [[bool]]}],
      "chosen": [κ, σ]}: one holds/fails map per claim over κmax × σmax (rows
      κmax, columns σmax), each cell labelled with 2D;
  {"kind": "extent", "output": F, "title": T, "panels": [{"title", "points":
      [{"two_d", "la", "holds"}]}]}: per panel, holds/fails at each (2D, LA).
Arc length s is the distance driven, v·t.
"""
import csv
import json
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

DPI = 90      # the case figures embedded in REPORT.md
RUN_DPI = 72  # every run's own three plots


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in rows[0]} if rows else {}


def load_run(directory):
    trajectory = read_csv(f"{directory}/trajectory.csv")
    reference = read_csv(f"{directory}/reference.csv")
    with open(f"{directory}/summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    trajectory["s"] = [v * t for v, t in zip(trajectory["v"], trajectory["t"])]
    return trajectory, reference, summary


def finite_difference_sharpness(trajectory):
    """Δκ/Δs between period starts: equals σ where κ is continuous, spikes at jumps."""
    s, kappa = trajectory["s"], trajectory["kappa"]
    mids = [(a + b) / 2 for a, b in zip(s, s[1:])]
    slopes = [(k1 - k0) / (s1 - s0) for k0, k1, s0, s1 in zip(kappa, kappa[1:], s, s[1:])]
    return mids, slopes


def draw_reference(ax, reference):
    ax.plot(reference["x"], reference["y"], "-", color="0.6", lw=3, alpha=0.5, label="reference")


def draw_path(ax, trajectory, label, **style):
    ax.plot(trajectory["x"], trajectory["y"], "-", lw=1.3, label=label, **style)


def finish_path_axes(ax, title):
    # True shape where it fits; a long, flat run (the line case) is stretched instead.
    limits = ax.dataLim
    if limits.width <= 4 * max(limits.height, 1e-9):
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def draw_kappa(ax, trajectory, label, **style):
    # κ is commanded at each period start and changes linearly or not at all inside it.
    ax.step(trajectory["s"], trajectory["kappa"], where="post", lw=1.1, label=label, **style)


def save(fig, path, dpi=DPI):
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)


def run_figures(directory):
    trajectory, reference, summary = load_run(directory)
    title = summary["label"]

    fig, ax = plt.subplots(figsize=(6, 5))
    draw_reference(ax, reference)
    draw_path(ax, trajectory, "vehicle", color="tab:blue")
    ax.plot(trajectory["x"][:1], trajectory["y"][:1], "o", color="tab:blue")
    finish_path_axes(ax, f"{title}: overshoot {summary['overshoot_m']:.3f} m")
    save(fig, f"{directory}/path.png", RUN_DPI)

    fig, ax = plt.subplots(figsize=(7, 3.2))
    draw_kappa(ax, trajectory, "κ", color="tab:blue")
    ax.set_xlabel("s [m]")
    ax.set_ylabel("κ [1/m]")
    ax.set_title(f"{title}: max κ jump {summary['max_kappa_jump']:.3g} 1/m", fontsize=10)
    ax.grid(True, alpha=0.3)
    save(fig, f"{directory}/kappa.png", RUN_DPI)

    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.step(trajectory["s"], trajectory["sigma"], where="post", lw=1.1, color="tab:blue",
            label="σ commanded at each period start")
    mids, slopes = finite_difference_sharpness(trajectory)
    ax.plot(mids, slopes, ".", ms=2, color="tab:red", label="Δκ/Δs between period starts")
    ax.set_xlabel("s [m]")
    ax.set_ylabel("σ [1/m²]")
    ax.set_title(f"{title}: max |σ| {summary['max_abs_sigma']:.3g} 1/m²", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    save(fig, f"{directory}/sigma.png", RUN_DPI)


def overview_figure(spec):
    runs = [(entry["label"],) + load_run(entry["dir"]) for entry in spec["runs"]]
    fig, (ax_path, ax_kappa, ax_sigma) = plt.subplots(3, 1, figsize=(7, 10),
                                                      gridspec_kw={"height_ratios": [2.2, 1, 1]})
    draw_reference(ax_path, runs[0][2])
    for label, trajectory, _, _ in runs:
        draw_path(ax_path, trajectory, label)
        draw_kappa(ax_kappa, trajectory, label)
        ax_sigma.step(trajectory["s"], trajectory["sigma"], where="post", lw=1.1, label=label)
    finish_path_axes(ax_path, spec["title"])
    for ax, name in ((ax_kappa, "κ [1/m]"), (ax_sigma, "σ [1/m²] (commanded)")):
        ax.set_xlabel("s [m]")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    save(fig, spec["output"])


def paths_figure(spec):
    groups = spec["groups"]
    fig, axes = plt.subplots(2, len(groups), figsize=(6 * len(groups), 9), squeeze=False,
                             gridspec_kw={"height_ratios": [2, 1]})
    for column, group in enumerate(groups):
        ax_path, ax_kappa = axes[0][column], axes[1][column]
        runs = [(entry["label"],) + load_run(entry["dir"]) for entry in group["runs"]]
        if runs:
            draw_reference(ax_path, runs[0][2])
        for label, trajectory, _, summary in runs:
            draw_path(ax_path, trajectory, f"{label} ({summary['overshoot_m']:.2f} m)")
            draw_kappa(ax_kappa, trajectory, label)
        finish_path_axes(ax_path, f"{spec['title']}: {group['title']} (overshoot)")
        ax_kappa.set_xlabel("s [m]")
        ax_kappa.set_ylabel("κ [1/m]")
        ax_kappa.grid(True, alpha=0.3)
    save(fig, spec["output"])


def sweep_figure(spec):
    fig, (ax_over, ax_settle) = plt.subplots(1, 2, figsize=(11, 4))
    for series in spec["series"]:
        ax_over.plot(series["x"], series["overshoot"], "o-", label=series["label"])
        settled = [(x, d) for x, d in zip(series["x"], series["settling"]) if d is not None]
        ax_settle.plot([x for x, _ in settled], [d for _, d in settled], "o-", label=series["label"])
        unsettled = [x for x, d in zip(series["x"], series["settling"]) if d is None]
        if unsettled:
            ax_settle.plot(unsettled, [0.0] * len(unsettled), "x", ms=9,
                           label=f"{series['label']}: not settled")
    ax_over.set_ylabel("overshoot [m]")
    ax_settle.set_ylabel("settling distance, worst window [m]")
    for ax in (ax_over, ax_settle):
        ax.set_xlabel("LA [m]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(spec["title"], fontsize=11)
    save(fig, spec["output"])


HOLDS, FAILS = "#4caf50", "#e57373"


def wrapped(text, width=48):
    return "\n".join(textwrap.wrap(text, width))


def bounds_figure(spec):
    from matplotlib.colors import ListedColormap
    kappas, sigmas, claims = spec["kappa_max"], spec["sigma_max"], spec["claims"]
    columns = 3
    rows = (len(claims) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(5.2 * columns, 4.4 * rows), squeeze=False)
    colours = ListedColormap([FAILS, HOLDS])
    chosen = (kappas.index(spec["chosen"][0]), sigmas.index(spec["chosen"][1]))
    for index, ax in enumerate(axes.flat):
        if index >= len(claims):
            ax.axis("off")
            continue
        claim = claims[index]
        ax.imshow([[1 if h else 0 for h in row] for row in claim["holds"]], cmap=colours, vmin=0, vmax=1,
                  origin="lower", aspect="auto")
        for k, row in enumerate(spec["extent"]):
            for j, extent in enumerate(row):
                ax.text(j, k, f"{2 * extent:.2f}", ha="center", va="center", fontsize=7)
        ax.add_patch(plt.Rectangle((chosen[1] - 0.5, chosen[0] - 0.5), 1, 1, fill=False, lw=2, ec="black"))
        ax.set_xticks(range(len(sigmas)), [f"{s:g}" for s in sigmas])
        ax.set_yticks(range(len(kappas)), [f"{k:g}" for k in kappas])
        ax.set_xlabel("σmax [1/m²]")
        ax.set_ylabel("κmax [1/m]")
        ax.set_title(wrapped(claim["title"]), fontsize=8)
    fig.suptitle(spec["title"] + " (green: holds, red: fails; box: figures 7 and 8 redrawn there)", fontsize=10)
    save(fig, spec["output"])


def extent_figure(spec):
    panels = spec["panels"]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.6), squeeze=False)
    for ax, panel in zip(axes[0], panels):
        for holds, colour, label in ((True, HOLDS, "holds"), (False, FAILS, "fails")):
            points = [p for p in panel["points"] if p["holds"] == holds]
            ax.scatter([p["two_d"] for p in points], [p["la"] for p in points], c=colour, s=22,
                       edgecolors="0.3", linewidths=0.4, label=label)
        two_d = sorted({p["two_d"] for p in panel["points"]})
        top = max(p["la"] for p in panel["points"])
        ax.plot([x for x in two_d if x <= 1.1 * top], [x for x in two_d if x <= 1.1 * top], "--", color="0.4",
                lw=1, label="LA = 2D")
        ax.set_xscale("log")
        ticks = [0.2, 0.3, 0.5, 1, 2, 3, 5]
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.set_ylim(0, 1.15 * top)
        ax.set_xlabel("2D(κmax, σmax) [m]")
        ax.set_ylabel("LA [m]")
        ax.set_title(wrapped(panel["title"]), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    fig.suptitle(spec["title"], fontsize=10)
    save(fig, spec["output"])


DRAW = {"run": lambda spec: run_figures(spec["dir"]), "overview": overview_figure,
        "paths": paths_figure, "sweep": sweep_figure, "bounds": bounds_figure, "extent": extent_figure}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_paper.py MANIFEST.json")
    with open(sys.argv[1], encoding="utf-8") as f:
        manifest = json.load(f)
    for spec in manifest["figures"]:
        DRAW[spec["kind"]](spec)


if __name__ == "__main__":
    main()
