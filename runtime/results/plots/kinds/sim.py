"""Figures of the boat study (`culture sim --trials`), after the paper's section 6:
global-results      per-boat metrics per strategy (box plots) with paired t-test stars;
compare-trajec      one boat's Nominal, Subjective and Objective paths in one trial;
privacy-efficiency  the ECDF of the privacy cost of unrestricted dialogues, per strategy.
"""
import os

import matplotlib.pyplot as plt
from matplotlib.patches import Polygon

from common import by, read_csv, save, style

PANELS = [
    ("lat_accel", "|lateral acceleration| area (m/s)"),
    ("yaw_rate", "|yaw rate| area (rad)"),
    ("lat_jerk", "|lateral jerk| area (m/s²)"),
    ("objective_unfairness", "objective unfairness (m)"),
    ("subjective_unfairness", "subjective unfairness (m)"),
    ("subjectivity_gap", "subjectivity gap (m)"),
]


def title(data_dir, column="title"):
    """The culture's and the scenario's names ("boat: head-on parade"), or the culture's
    (column "culture"), from data/study.csv."""
    path = os.path.join(data_dir, "study.csv")
    rows = read_csv(path) if os.path.exists(path) else []
    return str(rows[0][column]) if rows else "Boat study"


def stars(p):
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else None


def global_results(data_dir, out_dir):
    rows = read_csv(os.path.join(data_dir, "boat_metrics.csv"))
    welch = read_csv(os.path.join(data_dir, "paired_tests.csv"))
    strategies = list(by(rows, "strategy").keys())
    values = {}
    for r in rows:
        values.setdefault(r["metric"], {}).setdefault(r["strategy"], []).append(r["value"])
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
    for ax, (metric, label) in zip(axes.flat, PANELS):
        data = [values.get(metric, {}).get(s, [0.0]) for s in strategies]
        box = ax.boxplot(data, patch_artist=True, showfliers=True, widths=0.6,
                         flierprops={"markersize": 2, "alpha": 0.4})
        for k, patch in enumerate(box["boxes"]):
            patch.set_facecolor(style(strategies[k], k)[0])
            patch.set_alpha(0.6)
        ax.set_xticks(range(1, len(strategies) + 1))
        ax.set_xticklabels(strategies, fontsize=8)
        ax.set_title(label, fontsize=10)
        # Paired t-test stars between significantly different pairs, as brackets above the boxes.
        top = max(max(d) for d in data)
        span = top - min(min(d) for d in data) or 1.0
        level = 0
        for w in welch:
            if w["metric"] != metric:
                continue
            mark = stars(w["p"])
            if not mark:
                continue
            a, b = strategies.index(w["a"]) + 1, strategies.index(w["b"]) + 1
            y = top + span * (0.06 + 0.08 * level)
            ax.plot([a, a, b, b], [y - span * 0.02, y, y, y - span * 0.02], color="black",
                    linewidth=0.8)
            ax.text((a + b) / 2, y, mark, ha="center", va="bottom", fontsize=8)
            level += 1
        # Every metric is a non-negative area or distance: no negative axis below the boxes,
        # and a panel that is zero throughout says so instead of showing a lone line.
        ax.set_ylim(bottom=-span * 0.03, top=top + span * (0.12 + 0.08 * level))
        if top == 0:
            ax.text(0.5, 0.5, "0 for every boat", transform=ax.transAxes, ha="center",
                    va="center", fontsize=9, color="#555555")
    fig.suptitle(f"{title(data_dir)}: per-boat ride quality (top) and trajectory disagreement "
                 "(bottom); paired t-test * p<0.05, ** p<0.01, *** p<0.001", fontsize=11)
    save(fig, out_dir, "global-results")


def water_shapes(data_dir):
    """The scenario's water and obstacles from data/water.csv, by (shape, index); none for a
    store written before the study recorded them."""
    path = os.path.join(data_dir, "water.csv")
    shapes = {}
    for r in read_csv(path) if os.path.exists(path) else []:
        shapes.setdefault((r["shape"], r["index"]), []).append(r)
    return shapes


def draw_water(ax, shapes, y_unit):
    """The water's edges and its obstacles in sand, as the SVG and the replay draw them."""
    for (shape, _), group in shapes.items():
        xy = [(r["x"] / 1000, r["y"] / y_unit) for r in group]
        if shape == "water":
            ax.add_patch(Polygon(xy, closed=True, fill=False, edgecolor="#7fa9c6", linewidth=1.5,
                                 zorder=1))
        else:
            ax.add_patch(Polygon(xy, closed=True, facecolor="#c8b48a", edgecolor="#7a6a48",
                                 linewidth=1.0, zorder=1))
            ax.annotate(str(group[0]["name"]), (sum(x for x, _ in xy) / len(xy),
                                           sum(y for _, y in xy) / len(xy)),
                        ha="center", va="center", fontsize=8, color="#5a4a30", zorder=2,
                        annotation_clip=True)


def compare_trajec(data_dir, out_dir):
    rows = read_csv(os.path.join(data_dir, "compare_path.csv"))
    meta = read_csv(os.path.join(data_dir, "compare_meta.csv"))[0]
    xs = [r["x"] for r in rows] or [0.0]
    ys = [r["y"] for r in rows] or [0.0]
    # A long narrow water (the parade's) is drawn around the paths with y in metres,
    # exaggerated; any other at one scale, both axes in km, with all of the water. (Without the
    # water, by the paths' own shape.)
    shapes = water_shapes(data_dir)
    edges = shapes.get(("water", 0), [])
    if edges:
        xs, ys = [r["x"] for r in edges], [r["y"] for r in edges]
    narrow = (max(xs) - min(xs)) > 4 * (max(ys) - min(ys))
    fig, ax = plt.subplots(figsize=(11, 3.6) if narrow else (7.5, 6.5))
    looks = {"nominal": ("-", 2.0, "Nominal"), "subjective": ("--", 1.5, "Subjective (hypothetical)"),
             "objective": (":", 2.0, "Objective (hypothetical)")}
    for run, group in by(rows, "run").items():
        line, width, label = looks[run]
        ax.plot([r["x"] / 1000 for r in group], [r["y"] / (1 if narrow else 1000) for r in group],
                line, linewidth=width, label=label, zorder=3)
    if narrow:  # the view stays on the paths; the water's edges and obstacles are cut to it
        ax.autoscale_view()
        ax.set_xlim(ax.get_xlim())
        ax.set_ylim(ax.get_ylim())
    draw_water(ax, shapes, 1 if narrow else 1000)
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (m)" if narrow else "y (km)")
    if not narrow:
        ax.autoscale_view()
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"{title(data_dir)}: boat {meta['boat']}, trial {meta['trial']}, strategy "
                 f"{meta['strategy']}: the three runs' paths", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out_dir, "compare-trajec")


def privacy_efficiency(data_dir, out_dir):
    rows = read_csv(os.path.join(data_dir, "privacy.csv"))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for k, (strategy, group) in enumerate(by(rows, "strategy").items()):
        group.sort(key=lambda r: r["cost"])
        total = sum(r["dialogues"] for r in group)
        xs, ys, seen = [0], [0.0], 0
        for r in group:
            xs.append(r["cost"])
            ys.append(seen / total)
            seen += r["dialogues"]
            xs.append(r["cost"])
            ys.append(seen / total)
        colour, _ = style(strategy, k)
        ax.plot(xs, ys, color=colour, label=strategy, linewidth=1.6)
    ax.set_xlabel("privacy cost z of the dialogue (both agents)")
    ax.set_ylabel("share of dialogues with cost <= z")
    ax.set_title(f"{title(data_dir, 'culture')}: unrestricted dialogues", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out_dir, "privacy-efficiency")


def plot(data_dir, out_dir):
    global_results(data_dir, out_dir)
    compare_trajec(data_dir, out_dir)
    if os.path.exists(os.path.join(data_dir, "privacy.csv")) and \
            len(read_csv(os.path.join(data_dir, "privacy.csv"))) > 0:
        privacy_efficiency(data_dir, out_dir)
